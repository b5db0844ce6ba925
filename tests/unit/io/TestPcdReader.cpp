#include "IoTestSupport.h"
#include "io/ScanReader.h"
#include <cstring>
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;

namespace {

std::string header(const std::string& data, size_t points) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z intensity normal_x normal_y normal_z\n"
         "SIZE 4 8 4 1 4 4 4\nTYPE F F F U F F F\nCOUNT 1 1 1 1 1 1 1\nWIDTH " + std::to_string(points) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

std::string binaryRecords(const std::vector<Vec3>& points) {
  std::string out;
  for (size_t i = 0; i < points.size(); ++i) {
    char record[33];
    float x = points[i].x(), z = points[i].z(), n[3] = {0, 0, 1};
    double y = points[i].y();
    auto intensity = static_cast<uint8_t>(i % 200);
    std::memcpy(record, &x, 4);
    std::memcpy(record + 4, &y, 8);
    std::memcpy(record + 12, &z, 4);
    record[16] = static_cast<char>(intensity);
    std::memcpy(record + 17, n, 12);
    out.append(record, 29);
  }
  return out;
}
}  // namespace

TEST(PcdReader, BinaryWithMixedSizesNormalsAndTypedExtra) {
  TempDir dir;
  std::vector<Vec3> points = bodyPoints(400);
  writeBytes(dir.file("b.pcd"), header("binary", points.size()) + binaryRecords(points));
  PointCloud cloud = io::readScan(dir.file("b.pcd"));
  ASSERT_EQ(cloud.size(), 400u);
  EXPECT_EQ(cloud.points[7], points[7]);
  ASSERT_EQ(cloud.normals.size(), 400u);
  EXPECT_EQ(cloud.normals[3], Vec3(0, 0, 1));
  EXPECT_EQ(cloud.extra.at("intensity")[5], 5.0f);
  EXPECT_EQ(cloud.extraTypes.at("intensity"), "uchar");
}

TEST(PcdReader, AsciiWithoutPointsLineUsesWidthTimesHeight) {
  TempDir dir;
  writeBytes(dir.file("a.pcd"),
             "VERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"
             "DATA ascii\n1 2 3 4.2e6\n4 5 6 0\n7 8 9.5 0\n");
  PointCloud cloud = io::readScan(dir.file("a.pcd"), smallMm());
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.points[2], Vec3(7, 8, 9.5f));
}

TEST(PcdReader, MalformedFilesAreBadInput) {
  TempDir dir;
  std::vector<Vec3> points = bodyPoints(10);
  std::string records = binaryRecords(points);
  struct Case { const char* name; std::string content; const char* fragment; };
  const std::vector<Case> cases = {
      {"comp.pcd", header("binary_compressed", 10) + records, "binary_compressed is not supported"},
      {"trunc.pcd", header("binary", 10) + records.substr(0, records.size() - 3), "truncated"},
      {"extra.pcd", header("binary", 9) + records, "unexpected data"},
      {"asciitrunc.pcd", header("ascii", 3) + "1 2 3 4 0 0 1\n", "truncated"},
      {"notpcd.pcd", "ply\nformat ascii 1.0\n", "not a PCD file"},
      {"noz.pcd", "FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n1 2\n", "no field 'z'"},
      {"badsize.pcd", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n", "SIZE has 2 entries"},
      {"huge.pcd", header("binary", 90000000) + records, "would need"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    writeBytes(dir.file(c.name), c.content);
    expectError([&] { io::readScan(dir.file(c.name), smallMm()); }, dir.file(c.name), c.fragment);
  }
}
