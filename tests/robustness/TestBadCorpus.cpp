// Every bad-corpus entry through the real `shapefactor process`: a bad scan
// gives exit 3 and one line naming the file and the reason, leaves no outputs,
// and never crashes or hangs; a usable one (odd pose or units) gives a body.
#include "BadCorpus.h"
#include "CliRunner.h"
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using sf::robust::CorpusEntry;
using sf::robust::Expect;
using sf::test::contains;

namespace {

const fs::path kRoot = fs::path(SF_BINARY_DIR) / "tests" / "robustness";

const CorpusEntry& entry(const std::string& name) {
  for (const CorpusEntry& e : sf::robust::sharedBadCorpus(kRoot))
    if (e.name == name) return e;
  throw std::runtime_error("no corpus entry " + name);
}

std::vector<std::string> linesWith(const std::string& text, const std::string& part) {
  std::vector<std::string> found;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (contains(line, part)) found.push_back(line);
  return found;
}

std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  if (fs::is_directory(dir))
    for (const auto& f : fs::directory_iterator(dir)) names.push_back(f.path().filename().string());
  return names;
}

double reportedStature(const fs::path& report) {
  std::ifstream in(report);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
  return root["measurements"].toObject()["stature"].toDouble();
}

void expectOutcome(const std::string& name) {
  const CorpusEntry& e = entry(name);
  const fs::path out = kRoot / "out" / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = sf::test::runCli({"process", QString::fromStdString(e.file), "--out",
                                   QString::fromStdString(out.string())}, {}, 180000);
  ASSERT_FALSE(r.crashed) << "crash or hang (3 min) on " << e.file << "\n" << r.err;
  EXPECT_FALSE(contains(r.err, "Sanitizer") || contains(r.err, "terminate")) << r.err;
  const auto failures = linesWith(r.err, "FAILED");
  std::cout << "[corpus] " << name << ": exit " << r.exitCode << ": "
            << (failures.empty() ? r.err : failures.front()) << "\n";
  if (e.expect == Expect::Usable) {
    ASSERT_EQ(r.exitCode, 0) << e.note << "\n" << r.err;
    const std::string stem = fs::u8path(e.file).stem().u8string();
    EXPECT_NEAR(reportedStature(out / (stem + ".report.json")), e.statureMm, 30.0) << e.note;
    EXPECT_TRUE(fs::exists(out / (stem + ".body.ply")));
    EXPECT_TRUE(contains(r.out + r.err, e.reason)) << "the run says what it assumed: '" << e.reason << "'\n"
                                                   << r.out << r.err;
  } else {
    EXPECT_EQ(r.exitCode, e.expect == Expect::BadData ? 3 : 2) << r.err;
    ASSERT_EQ(failures.size(), 1u) << "one line per failure\n" << r.err;
    EXPECT_TRUE(contains(failures.front(), e.file)) << "the line names the file: " << failures.front();
    EXPECT_TRUE(contains(failures.front(), e.reason)) << "reason '" << e.reason << "': " << failures.front();
    EXPECT_TRUE(filesIn(out).empty()) << "no outputs for a failed scan, found " << filesIn(out).front();
  }
  fs::remove_all(out);
}

}  // namespace

#define CORPUS_TEST(id, name) \
  TEST(BadCorpus, id) { expectOutcome(name); }

CORPUS_TEST(EmptyFile, "empty")
CORPUS_TEST(ZeroPoints, "zero-points")
CORPUS_TEST(TruncatedBinaryPly, "truncated-binary")
CORPUS_TEST(HeaderCountLargerThanData, "count-larger")
CORPUS_TEST(HeaderCountSmallerThanData, "count-smaller")
CORPUS_TEST(WrongEndianness, "wrong-endianness")
CORPUS_TEST(NanCoordinate, "nan")
CORPUS_TEST(InfCoordinate, "inf")
CORPUS_TEST(DuplicatedPointsOnly, "duplicates-only")
CORPUS_TEST(TenPoints, "ten-points")
CORPUS_TEST(ObjWithOnlyFaces, "obj-faces-only")
CORPUS_TEST(GarbagePly, "garbage-ply")
CORPUS_TEST(GarbageStl, "garbage-stl")
CORPUS_TEST(GarbageObj, "garbage-obj")
CORPUS_TEST(GarbagePcd, "garbage-pcd")
CORPUS_TEST(GarbageXyz, "garbage-xyz")
CORPUS_TEST(HugeDeclaredCountPly, "huge-declared-count")
CORPUS_TEST(HugeDeclaredCountStl, "huge-stl-count")
CORPUS_TEST(Plane, "plane")
CORPUS_TEST(Sphere, "sphere")
CORPUS_TEST(Box, "box")
CORPUS_TEST(TwoBodiesSideBySide, "two-bodies")
CORPUS_TEST(LyingDown, "lying-down")
CORPUS_TEST(UpsideDown, "upside-down")
CORPUS_TEST(Metres, "metres")
CORPUS_TEST(Centimetres, "centimetres")
CORPUS_TEST(OneArmMissing, "one-arm-missing")
CORPUS_TEST(CutAtTheKnees, "cut-at-knees")
CORPUS_TEST(ArmsPressedToTorso, "arms-pressed")
CORPUS_TEST(PathWithSpacesAndNonAscii, "spaces-and-non-ascii")
CORPUS_TEST(DirectoryGivenAsScan, "directory-as-scan")
CORPUS_TEST(FifoGivenAsScan, "fifo-as-scan")
CORPUS_TEST(MissingFile, "missing-file")
CORPUS_TEST(UnknownExtension, "unknown-extension")

TEST(BadCorpus, OutputDirectoryThatCannotBeCreated) {
  // As root nothing is unwritable by permission: a parent that is a regular file is.
  const fs::path blocker = kRoot / ("not-a-dir-" + std::to_string(::getpid()));
  std::ofstream(blocker) << "x";
  const auto& good = entry("metres");
  const auto r = sf::test::runCli({"process", QString::fromStdString(good.file), "--out",
                                   QString::fromStdString((blocker / "out").string())});
  fs::remove(blocker);
  ASSERT_FALSE(r.crashed);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(contains(r.err, (blocker / "out").string())) << r.err;
  std::cout << "[corpus] unwritable-out: exit " << r.exitCode << ": " << r.err;
}
