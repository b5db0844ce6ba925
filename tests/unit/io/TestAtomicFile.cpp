#include "IoTestSupport.h"
#include "io/AtomicFile.h"
#include "io/PlyWriter.h"
#include <filesystem>
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;
namespace fs = std::filesystem;

namespace {
size_t filesIn(const std::string& folder) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}
}  // namespace

TEST(AtomicFile, ReplacesTheTargetOnlyOnCommit) {
  TempDir dir;
  writeBytes(dir.file("r.json"), "old");
  {
    io::AtomicFile file(dir.file("r.json"));
    file.write("new");
    EXPECT_EQ(readBytes(dir.file("r.json")), "old") << "target must not change before commit";
    EXPECT_NE(file.tempPath().find("r.json.tmp-"), std::string::npos);
    EXPECT_EQ(fs::path(file.tempPath()).parent_path(), fs::path(dir.path()));
    file.commit();
  }
  EXPECT_EQ(readBytes(dir.file("r.json")), "new");
  EXPECT_EQ(filesIn(dir.path()), 1u) << "no temporary file may remain";
}

TEST(AtomicFile, AbandonedWriteLeavesOldFileAndNoTemp) {
  TempDir dir;
  writeBytes(dir.file("r.json"), "old");
  try {
    io::AtomicFile file(dir.file("r.json"));
    file.write("half");
    throw std::runtime_error("caller failed mid-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(readBytes(dir.file("r.json")), "old");
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(AtomicFile, SyncedFileReplacesTheTargetOnlyOnCommit) {
  TempDir dir;
  writeBytes(dir.file("b.ply"), "old");
  // Small and large writes mixed: a large block bypasses the buffer, so the
  // order of the bytes must still be the order of the writes.
  const std::string large(3 << 20, 'x');
  {
    io::AtomicFile file(dir.file("b.ply"));
    file.write("head|");
    file.write(large);
    file.write("|tail");
    file.sync();
    EXPECT_EQ(readBytes(dir.file("b.ply")), "old") << "sync must not publish the file";
    EXPECT_EQ(readBytes(file.tempPath()), "head|" + large + "|tail");
    EXPECT_THROW(file.write("late"), Error);
    file.commit();
  }
  EXPECT_EQ(readBytes(dir.file("b.ply")), "head|" + large + "|tail");
  EXPECT_EQ(filesIn(dir.path()), 1u) << "no temporary file may remain";
}

TEST(AtomicFile, SyncedButUncommittedFileLeavesOldTargetAndNoTemp) {
  TempDir dir;
  writeBytes(dir.file("r.json"), "old");
  {
    io::AtomicFile file(dir.file("r.json"));
    file.write("new");
    file.sync();
  }
  EXPECT_EQ(readBytes(dir.file("r.json")), "old");
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(AtomicFile, UnwritableTargetsThrowNamingTheTarget) {
  TempDir dir;
  writeBytes(dir.file("plain"), "a regular file");
  // A parent that is a regular file or missing fails even as root.
  for (const std::string& target : {dir.file("plain/out.ply"), dir.file("missing/out.ply")}) {
    SCOPED_TRACE(target);
    expectError([&] { io::writeTextAtomically(target, "{}"); }, target, "out.ply", ErrorKind::BadUsage);
  }
  EXPECT_EQ(readBytes(dir.file("plain")), "a regular file");
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(AtomicFile, FailedRenameKeepsOldTargetAndRemovesTemp) {
  TempDir dir;
  fs::create_directories(dir.file("target.ply/inside"));  // a non-empty folder cannot be replaced by a file
  PointCloud cloud;
  cloud.points = bodyPoints(10);
  expectError([&] { io::writePly(dir.file("target.ply"), cloud); }, dir.file("target.ply"), "cannot replace",
              ErrorKind::Internal);
  EXPECT_TRUE(fs::is_directory(dir.file("target.ply/inside")));
  EXPECT_EQ(filesIn(dir.path()), 1u) << "the temporary file must be removed";
}

TEST(AtomicFile, EnsureNotSameFileCatchesAliases) {
  TempDir dir;
  writeBytes(dir.file("scan.ply"), "x");
  fs::create_symlink(dir.file("scan.ply"), dir.file("link.ply"));
  expectError([&] { io::ensureNotSameFile(dir.file("scan.ply"), dir.path() + "/./scan.ply"); }, dir.file("scan.ply"),
              "is the input", ErrorKind::BadUsage);
  expectError([&] { io::ensureNotSameFile(dir.file("scan.ply"), dir.file("link.ply")); }, dir.file("link.ply"),
              "is the input", ErrorKind::BadUsage);
  EXPECT_NO_THROW(io::ensureNotSameFile(dir.file("scan.ply"), dir.file("other.ply")));
}
