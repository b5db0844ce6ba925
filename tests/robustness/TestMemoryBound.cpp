// Memory bound: a 5-million-point scan is processed within 2 GB peak RSS, a
// configured max_points refuses it, and a huge declared count is refused
// before anything is allocated.
#include "BadCorpus.h"
#include "CliRunner.h"
#include <gtest/gtest.h>
#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <csignal>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>

namespace fs = std::filesystem;
using sf::test::contains;

extern char** environ;

namespace {

const fs::path kRoot = fs::path(SF_BINARY_DIR) / "tests" / "robustness";
constexpr long kTwoGigabytesKb = 2L * 1024 * 1024;
// "Refused before reading the points": far below what reading them costs.
// Under AddressSanitizer (the sanitize preset) the RSS also holds the shadow
// memory and the freed-memory quarantine, hundreds of MB that say nothing
// about our allocations, so the small bound is wider there.
#ifdef __SANITIZE_ADDRESS__
constexpr long kRefusedEarlyKb = 600L * 1024;
#else
constexpr long kRefusedEarlyKb = 200L * 1024;
#endif

struct Measured {
  int exitCode = -1;
  bool finished = false;
  long peakRssKb = 0;
  std::string err;
};

// Runs the CLI with stderr to a file, and the child's own peak RSS from wait4().
Measured runMeasured(const std::vector<std::string>& args, int timeoutSeconds) {
  const fs::path errFile = kRoot / ("stderr-" + std::to_string(::getpid()) + ".txt");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all{SF_CLI_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  Measured m;
  if (posix_spawn(&pid, SF_CLI_PATH, &actions, nullptr, argv.data(), environ) != 0) return m;
  posix_spawn_file_actions_destroy(&actions);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeoutSeconds);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, WNOHANG, &usage) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  m.finished = WIFEXITED(status);
  m.exitCode = m.finished ? WEXITSTATUS(status) : -1;
  m.peakRssKb = usage.ru_maxrss;
  std::ifstream in(errFile);
  m.err.assign(std::istreambuf_iterator<char>(in), {});
  fs::remove(errFile);
  return m;
}

class MemoryBound : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = kRoot / ("memory-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    sf::robust::writeHugePhantomPly(dir_ / "dense.ply", 5'000'000);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path MemoryBound::dir_;

}  // namespace

TEST_F(MemoryBound, FiveMillionPointsAreProcessedUnderTwoGigabytes) {
  // The scan repeats one body with 1 mm of jitter, so its noise (about 1 mm) starts the clean
  // step's noise reduction on all 5M points, hundreds of neighbours each within the clamped 4 mm
  // radius: it thins them (docs/cleaning.md "Speed"), 38 s in release instead of 153 s. Under
  // AddressSanitizer (about 10x slower: some 6-7 minutes against this test's 800 s, not measured)
  // it stays off; memory is what this test holds, and test_clean runs the reduction there.
  std::vector<std::string> args = {"process", (dir_ / "dense.ply").string(), "--out", (dir_ / "out").string()};
#ifdef __SANITIZE_ADDRESS__
  args.push_back("--clean.target_noise_mm=0");
#endif
  const Measured m = runMeasured(args, 800);
  std::cout << "[memory] 5M points: exit " << m.exitCode << ", peak RSS " << m.peakRssKb / 1024 << " MB\n"
            << m.err;
  ASSERT_TRUE(m.finished) << "killed or crashed\n" << m.err;
  EXPECT_EQ(m.exitCode, 0) << m.err;
  EXPECT_LT(m.peakRssKb, kTwoGigabytesKb);
}

TEST_F(MemoryBound, ConfiguredMaxPointsRefusesTheScanEarly) {
  const Measured m = runMeasured({"process", (dir_ / "dense.ply").string(), "--out", (dir_ / "limited").string(),
                                  "--load.max_points=1000000"}, 120);
  std::cout << "[memory] max_points 1M: exit " << m.exitCode << ", peak RSS " << m.peakRssKb / 1024
            << " MB\n" << m.err;
  ASSERT_TRUE(m.finished) << m.err;
  EXPECT_EQ(m.exitCode, 3) << m.err;
  EXPECT_TRUE(contains(m.err, "dense.ply")) << m.err;
  EXPECT_TRUE(contains(m.err, "5000000")) << "the line says how many points: " << m.err;
  EXPECT_TRUE(contains(m.err, "--load.max_points")) << "and how to raise the limit: " << m.err;
  EXPECT_LT(m.peakRssKb, kRefusedEarlyKb) << "refused before reading the points";
}

TEST_F(MemoryBound, HugeDeclaredCountIsRefusedBeforeAllocation) {
  const fs::path file = dir_ / "huge-count.ply";
  std::ofstream(file) << "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                         "property float x\nproperty float y\nproperty float z\nend_header\n"
                      << std::string(1200, '\0');
  const Measured m = runMeasured({"process", file.string(), "--out", (dir_ / "huge").string()}, 60);
  std::cout << "[memory] declared 4e9: exit " << m.exitCode << ", peak RSS " << m.peakRssKb / 1024
            << " MB\n" << m.err;
  ASSERT_TRUE(m.finished) << m.err;
  EXPECT_EQ(m.exitCode, 3) << m.err;
  EXPECT_TRUE(contains(m.err, "huge-count.ply")) << m.err;
  EXPECT_LT(m.peakRssKb, kRefusedEarlyKb);
}
