#include "IoTestSupport.h"
#include "io/PlyWriter.h"
#include "io/ScanReader.h"
#include <filesystem>
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;

TEST(ScanReader, DispatchIsCaseInsensitive) {
  TempDir dir;
  PointCloud cloud;
  cloud.points = bodyPoints(400);
  io::writePly(dir.file("UPPER.PLY"), cloud);
  PointCloud back = io::readScan(dir.file("UPPER.PLY"));
  EXPECT_EQ(back.points, cloud.points);
  EXPECT_EQ(back.sourcePath, dir.file("UPPER.PLY"));
  EXPECT_TRUE(io::isSupportedScanFile("a.Pcd"));
  EXPECT_FALSE(io::isSupportedScanFile("a.vtk"));
}

TEST(ScanReader, FileProblemsAreBadInputNamingTheFile) {
  TempDir dir;
  expectError([&] { io::readScan(dir.file("missing.ply")); }, dir.file("missing.ply"), "does not exist");
  writeBytes(dir.file("empty.ply"), "");
  expectError([&] { io::readScan(dir.file("empty.ply")); }, dir.file("empty.ply"), "file is empty");
  std::filesystem::create_directories(dir.file("folder.ply"));
  expectError([&] { io::readScan(dir.file("folder.ply")); }, dir.file("folder.ply"), "not a regular file");
  writeBytes(dir.file("scan.vtk"), "x");
  expectError([&] { io::readScan(dir.file("scan.vtk")); }, dir.file("scan.vtk"), "unsupported file extension");
}

TEST(ScanReader, NanCoordinatesAreCountedWithTheFirstIndex) {
  TempDir dir;
  PointCloud cloud;
  cloud.points = bodyPoints(400);
  cloud.points[17].y() = std::numeric_limits<float>::quiet_NaN();
  cloud.points[30].z() = std::numeric_limits<float>::infinity();
  io::writePly(dir.file("nan.ply"), cloud);
  expectError([&] { io::readScan(dir.file("nan.ply")); }, dir.file("nan.ply"),
              "2 points have NaN or infinite coordinates (first: point 17)");
}
