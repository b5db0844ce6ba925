#include "ScanBatch.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "report/BodyReport.h"
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <unordered_map>
#include <sys/stat.h>

namespace sf::cli {
namespace {

std::string summary(const BodyState& s) {
  std::ostringstream text;
  text.precision(4);
  if (s.measurements)
    for (const char* name : {"stature", "bust", "waist", "hip"})
      if (auto v = s.measurements->get(name)) text << name << ' ' << *v << "  ";
  for (const std::string& w : s.warnings) text << "\n    warning: " << w;
  return text.str();
}

// The batch's scans by file identity (device, inode: hard links and symlinks
// included), so an output path is checked against every scan in O(log n).
class ScanIdentities {
public:
  explicit ScanIdentities(const std::vector<std::string>& scans) {
    for (const std::string& scan : scans)
      if (const auto id = identity(scan)) ids_.emplace(*id, scan);
  }
  // An output may not land on any scan of the batch (e.g. a.ply's a.body.ply
  // given as a scan too, with --out next to the inputs): refused before running.
  void ensureNotAScan(const BodyOutputs& outputs) const {
    for (const std::string* path : {&outputs.mesh, &outputs.report, &outputs.parts}) {
      if (path->empty()) continue;
      const auto id = identity(*path);
      const auto hit = id ? ids_.find(*id) : ids_.end();
      if (hit != ids_.end())
        throwBadUsage("the output '" + *path + "' is the input file '" + hit->second + "'",
                      "choose another output path; the input would be overwritten");
    }
  }

private:
  using Id = std::pair<dev_t, ino_t>;
  static std::optional<Id> identity(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) return std::nullopt;
    return Id{info.st_dev, info.st_ino};
  }
  std::map<Id, std::string> ids_;
};

// Two scans with one stem (a/x.ply, b/x.ply) would share out/x.*: every later
// one is refused rather than skipped as "done" or written over the first.
// Returns, per scan, the index of the first scan with its stem.
std::vector<size_t> firstScanWithStem(const std::vector<std::string>& scans) {
  std::unordered_map<std::string, size_t> first;
  std::vector<size_t> out(scans.size());
  for (size_t i = 0; i < scans.size(); ++i) out[i] = first.emplace(scanStem(scans[i]), i).first->second;
  return out;
}

ScanOutcome stemClash(const std::vector<std::string>& scans, size_t i, size_t first) {
  return {scans[i], ScanOutcome::Status::Failed,
          scans[i] + ": same output name '" + scanStem(scans[i]) + "' as " + scans[first] +
              " (process them into different --out folders)", 2};
}

ScanOutcome processOne(const std::string& scan, const Pipeline& pipeline,
                       const ScanBatchOptions& opt, const ScanIdentities& inputs) {
  ScanOutcome outcome{scan};
  const auto start = std::chrono::steady_clock::now();
  const BodyOutputs outputs = bodyOutputPaths(opt.outDir, scanStem(scan), opt.labels);
  const bool finished = std::filesystem::exists(outputs.report) &&
                        std::filesystem::exists(outputs.mesh) &&
                        (outputs.parts.empty() || std::filesystem::exists(outputs.parts));
  if (finished && !opt.force) {
    outcome.status = ScanOutcome::Status::Skipped;
    outcome.message = "outputs exist (use --force to redo)";
    return outcome;
  }
  try {
    inputs.ensureNotAScan(outputs);
    BodyState state;
    state.name = scanStem(scan);
    state.scan.sourcePath = scan;
    pipeline.run(state);
    writeBodyOutputs(state, outputs);
    outcome.message = summary(state);
  } catch (const Error& e) {
    outcome.status = ScanOutcome::Status::Failed;
    outcome.message = e.file().empty() ? e.withFile(scan).message() : e.message();
    outcome.exitCode = e.exitCode();
  } catch (const std::exception& e) {
    outcome.status = ScanOutcome::Status::Failed;
    outcome.message = scan + ": " + e.what();
    outcome.exitCode = 1;
  }
  outcome.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace

std::string scanStem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

std::vector<ScanOutcome> processScans(
    const std::vector<std::string>& scans, const Pipeline& pipeline, const ScanBatchOptions& opt,
    const std::function<void(const ScanOutcome&, int, int)>& report) {
  std::vector<ScanOutcome> outcomes(scans.size());
  const ScanIdentities inputs(scans);
  const std::vector<size_t> firstWithStem = firstScanWithStem(scans);
  std::atomic<size_t> next{0};
  std::mutex reportMutex;
  int done = 0;
  auto worker = [&] {
    for (size_t i = next++; i < scans.size(); i = next++) {
      outcomes[i] = firstWithStem[i] == i ? processOne(scans[i], pipeline, opt, inputs)
                                          : stemClash(scans, i, firstWithStem[i]);
      std::lock_guard<std::mutex> lock(reportMutex);
      report(outcomes[i], ++done, int(scans.size()));
    }
  };
  const int threads = std::max(1, std::min<int>(opt.jobs, int(scans.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return outcomes;
}

}  // namespace sf::cli
