// Nothing lost: a batch killed mid-way leaves no half-written file under a
// final name, finished outputs are not redone without --force, and an output
// never lands on an input.
#include "BadCorpus.h"
#include "CliRunner.h"
#include "io/ScanReader.h"
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <gtest/gtest.h>
#include <chrono>
#include <fstream>
#include <thread>

namespace fs = std::filesystem;
using sf::test::contains;

namespace {

const fs::path kRoot = fs::path(SF_BINARY_DIR) / "tests" / "robustness";

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

bool isTemporary(const fs::path& file) { return contains(file.filename().string(), ".tmp-"); }

// Copies of one usable corpus scan under new names in a fresh directory.
std::vector<QString> copiesOfGoodScan(const fs::path& dir, const std::vector<std::string>& names) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string good;
  for (const auto& e : sf::robust::sharedBadCorpus(kRoot))
    if (e.name == "metres") good = e.file;
  std::vector<QString> paths;
  for (const std::string& name : names) {
    fs::copy_file(good, dir / name);
    paths.push_back(QString::fromStdString((dir / name).string()));
  }
  return paths;
}

void expectCompleteOutput(const fs::path& file) {
  const std::string name = file.filename().string();
  if (contains(name, ".report.json")) {
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(bytesOf(file)), &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << name << ": " << error.errorString().toStdString();
    EXPECT_TRUE(doc.object().contains("measurements")) << name;
  } else if (contains(name, ".body.ply")) {
    sf::io::ReadOptions mm;
    mm.units = sf::io::UnitsChoice::Millimetres;
    EXPECT_NO_THROW(sf::io::readScan(file.string(), mm)) << name << " is not a complete PLY";
  }
}

}  // namespace

TEST(InterruptedBatch, KilledBatchLeavesOnlyCompleteFilesUnderFinalNames) {
  const fs::path dir = kRoot / ("kill-" + std::to_string(::getpid()));
  const auto scans = copiesOfGoodScan(dir / "in", {"a.ply", "b.ply", "c.ply", "d.ply", "e.ply", "f.ply", "g.ply", "h.ply"});
  const fs::path out = dir / "out";
  QStringList args{"process"};
  for (const QString& s : scans) args << s;
  args << "--out" << QString::fromStdString(out.string()) << "--jobs" << "1";  // one at a time: a wide window for the kill
  QProcess process;
  process.start(SF_CLI_PATH, args);
  ASSERT_TRUE(process.waitForStarted());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  auto firstReportExists = [&] {
    if (!fs::is_directory(out)) return false;
    for (const auto& f : fs::directory_iterator(out))
      if (!isTemporary(f.path()) && contains(f.path().filename().string(), ".report.json")) return true;
    return false;
  };
  while (!firstReportExists() && std::chrono::steady_clock::now() < deadline &&
         process.state() != QProcess::NotRunning)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(firstReportExists()) << process.readAllStandardError().toStdString();
  const bool killedMidway = process.state() != QProcess::NotRunning;
  process.kill();  // SIGKILL: no handler, no cleanup
  process.waitForFinished();
  EXPECT_TRUE(killedMidway) << "the batch ended before the kill: nothing was tested";

  int finalFiles = 0;
  for (const auto& f : fs::directory_iterator(out)) {
    if (isTemporary(f.path())) continue;
    ++finalFiles;
    expectCompleteOutput(f.path());
  }
  EXPECT_GE(finalFiles, 1);
  EXPECT_LT(finalFiles, 2 * int(scans.size())) << "the kill came after the batch finished";

  // Rerun: what is finished is skipped (not replaced), the rest is done.
  const std::string firstReport = bytesOf(out / "a.report.json");
  const auto rerun = sf::test::runCli(args);
  EXPECT_EQ(rerun.exitCode, 0) << rerun.err;
  EXPECT_TRUE(contains(rerun.err, "skipped")) << rerun.err;
  if (!firstReport.empty()) {
    EXPECT_EQ(bytesOf(out / "a.report.json"), firstReport);
  }
  for (const char* stem : {"a", "b", "c", "d", "e", "f", "g", "h"}) {
    expectCompleteOutput(out / (std::string(stem) + ".report.json"));
    expectCompleteOutput(out / (std::string(stem) + ".body.ply"));
  }
  fs::remove_all(dir);
}

TEST(InterruptedBatch, ExistingOutputIsNotReplacedWithoutForce) {
  const fs::path dir = kRoot / ("noforce-" + std::to_string(::getpid()));
  const auto scans = copiesOfGoodScan(dir, {"s.ply"});
  const QStringList args{"process", scans[0], "--out", QString::fromStdString((dir / "out").string())};
  ASSERT_EQ(sf::test::runCli(args).exitCode, 0);
  std::ofstream(dir / "out" / "s.report.json") << "{\"kept\": true}";  // a user's edited copy
  const auto again = sf::test::runCli(args);
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_TRUE(contains(again.err, "skipped")) << again.err;
  EXPECT_EQ(bytesOf(dir / "out" / "s.report.json"), "{\"kept\": true}");
  const auto forced = sf::test::runCli(QStringList(args) << "--force");
  EXPECT_EQ(forced.exitCode, 0) << forced.err;
  expectCompleteOutput(dir / "out" / "s.report.json");
  fs::remove_all(dir);
}

TEST(InterruptedBatch, OutputNeverOverwritesAnInput) {
  // s.ply's body output is s.body.ply, which is also a scan of the batch.
  const fs::path dir = kRoot / ("clash-" + std::to_string(::getpid()));
  const auto scans = copiesOfGoodScan(dir, {"s.ply", "s.body.ply"});
  const std::string input = bytesOf(dir / "s.body.ply");
  const auto r = sf::test::runCli({"process", scans[0], scans[1], "--out", QString::fromStdString(dir.string())});
  ASSERT_FALSE(r.crashed) << r.err;
  EXPECT_EQ(bytesOf(dir / "s.body.ply"), input) << "an input was overwritten\n" << r.err;
  EXPECT_NE(r.exitCode, 0) << "the clash must be reported\n" << r.err;
  EXPECT_TRUE(contains(r.err, "s.body.ply")) << r.err;
  fs::remove_all(dir);
}

TEST(InterruptedBatch, TwoScansWithOneStemAreNotMerged) {
  // a/x.ply and b/x.ply both map to out/x.*: the second is refused, not "skipped".
  const fs::path dir = kRoot / ("stem-" + std::to_string(::getpid()));
  const auto first = copiesOfGoodScan(dir / "a", {"x.ply"});
  fs::create_directories(dir / "b");
  fs::copy_file(dir / "a" / "x.ply", dir / "b" / "x.ply");
  const QString second = QString::fromStdString((dir / "b" / "x.ply").string());
  const auto r = sf::test::runCli({"process", first[0], second, "--out",
                                   QString::fromStdString((dir / "out").string()), "--jobs", "1"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(contains(r.err, second.toStdString() + ": same output name 'x'")) << r.err;
  expectCompleteOutput(dir / "out" / "x.report.json");
  fs::remove_all(dir);
}
