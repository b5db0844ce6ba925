#include "IoTestSupport.h"
#include "io/ScanReader.h"
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;


TEST(XyzReader, SeparatorsCommentsHeaderAndExtraColumns) {
  TempDir dir;
  writeBytes(dir.file("p.csv"),
             "# exported\nX;Y;Z;intensity\n1;2;3;0.5\n4,5,6\n\n7\t8\t9.5 # trailing comment\r\n  10 11 12 255 0 0\n");
  PointCloud cloud = io::readScan(dir.file("p.csv"), smallMm());
  ASSERT_EQ(cloud.size(), 4u);
  EXPECT_EQ(cloud.points[0], Vec3(1, 2, 3));
  EXPECT_EQ(cloud.points[2], Vec3(7, 8, 9.5f));
  EXPECT_EQ(cloud.points[3], Vec3(10, 11, 12));
}

TEST(XyzReader, MetresAreDetectedAndScaledToMillimetres) {
  TempDir dir;
  std::string text;
  for (const Vec3& p : bodyPoints(400, 0.001f))
    text += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  writeBytes(dir.file("m.xyz"), text);
  PointCloud cloud = io::readScan(dir.file("m.xyz"));
  EXPECT_EQ(cloud.sourceUnits, Units::Metres);
  EXPECT_NEAR(cloud.points[1].z(), 1700.0f, 0.01f);
  EXPECT_NEAR(cloud.points[0].x(), -200.0f, 0.01f);
}

TEST(XyzReader, MalformedFilesAreBadInput) {
  TempDir dir;
  struct Case { const char* name; std::string content; const char* fragment; };
  const std::vector<Case> cases = {
      {"two.txt", "x y z\n1 2 3\n4 5\n6 7 8\n", "line 3: expected three numbers"},
      {"twohead.txt", "name\nx y z\n1 2 3\n", "line 2"},
      {"late.txt", "1 2 3\nx y z\n", "line 2"},
      {"bin.xyz", std::string("\x01\x02\x00\x00", 4), "binary content"},
      {"nan.xyz", "1 2 3\n4 5 6\n7 8 9\nNaN 1 1\n", "1 points have NaN or infinite coordinates (first: point 3)"},
      {"empty.xyz", "", "file is empty"},
      {"comments.xyz", "# only\n# comments\n", "only 0 points"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    writeBytes(dir.file(c.name), c.content);
    expectError([&] { io::readScan(dir.file(c.name), smallMm()); }, dir.file(c.name), c.fragment);
  }
}
