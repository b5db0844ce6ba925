#include "IoTestSupport.h"
#include "io/ObjWriter.h"
#include "io/ScanReader.h"
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;


TEST(ObjFormat, RoundTripKeepsPointsAndFaces) {
  TempDir dir;
  PointCloud cloud;
  cloud.points = bodyPoints(500);
  for (int32_t i = 0; i + 2 < 500; i += 2) cloud.faces.push_back({i, i + 1, i + 2});
  io::writeObj(dir.file("m.obj"), cloud);
  PointCloud back = io::readScan(dir.file("m.obj"));
  EXPECT_EQ(back.points, cloud.points) << "shortest round-trip text must be exact";
  EXPECT_EQ(back.faces, cloud.faces);
}

TEST(ObjFormat, SlashFormsNegativeIndicesAndPolygons) {
  TempDir dir;
  writeBytes(dir.file("f.OBJ"),
             "# comment\nmtllib x.mtl\no body\nv 0 0 0\nv 1 0 0\nv 1 1 0 1.0\nv 0 1 0 0.5 0.5 0.5\n"
             "vt 0 0\nvn 0 0 1\ns off\nf 1/1/1 2/1/1 3/1/1\nf 1//1 3//1 4//1\nf -4/1 -3/1 -2/1 -1/1\n");
  PointCloud cloud = io::readScan(dir.file("f.OBJ"), smallMm());
  ASSERT_EQ(cloud.size(), 4u);
  EXPECT_EQ(cloud.points[3], Vec3(0, 1, 0));
  ASSERT_EQ(cloud.faces.size(), 4u);
  EXPECT_EQ(cloud.faces[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(cloud.faces[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(cloud.faces[2], (Triangle{0, 1, 2}));
  EXPECT_EQ(cloud.faces[3], (Triangle{0, 2, 3}));
}

TEST(ObjFormat, MalformedFilesAreBadInput) {
  TempDir dir;
  struct Case { const char* name; std::string content; const char* fragment; };
  const std::vector<Case> cases = {
      {"novert.obj", "# nothing\ng x\n", "no 'v' vertex lines"},
      {"binary.obj", std::string("\x00\x01\x02\x03 v 1 2 3", 12), "binary content"},
      {"shortv.obj", "v 1 2\n", "line 1"},
      {"wordv.obj", "v 1 2 3\nv 1 x 3\n", "line 2: not a number"},
      {"range.obj", "v 1 2 3\nv 1 2 3\nv 1 2 3\nf 1 2 4\n", "face index out of range"},
      {"neg.obj", "v 1 2 3\nv 1 2 3\nv 1 2 3\nf -1 -2 -4\n", "face index out of range"},
      {"zero.obj", "v 1 2 3\nv 1 2 3\nv 1 2 3\nf 0 1 2\n", "bad face vertex"},
      {"two.obj", "v 1 2 3\nv 1 2 3\nv 1 2 3\nf 1 2\n", "at least 3"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    writeBytes(dir.file(c.name), c.content);
    expectError([&] { io::readScan(dir.file(c.name), smallMm()); }, dir.file(c.name), c.fragment);
  }
}
