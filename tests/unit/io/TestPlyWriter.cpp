#include "IoTestSupport.h"
#include "io/PlyWriter.h"
#include "io/ScanReader.h"
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;

namespace {

PointCloud richCloud() {
  PointCloud cloud;
  cloud.points = bodyPoints(400);
  for (size_t i = 0; i < cloud.size(); ++i) {
    cloud.normals.push_back(Vec3(0, 0, 1));
    cloud.extra["part"].push_back(static_cast<float>(i % 6));
    cloud.extra["quality"].push_back(0.25f * static_cast<float>(i));
    cloud.extra["label"].push_back(-static_cast<float>(i));
  }
  cloud.extraTypes["part"] = "uchar";
  cloud.extraTypes["label"] = "int";  // "quality" has no entry: written as float
  for (int32_t i = 0; i + 2 < 400; i += 3) cloud.faces.push_back({i, i + 1, i + 2});
  return cloud;
}

void expectSameCloud(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(a.points[i].isApprox(b.points[i], 1e-6f)) << i;
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.extra, b.extra);
}

class PlyRoundTrip : public ::testing::TestWithParam<io::PlyEncoding> {};

}  // namespace

TEST_P(PlyRoundTrip, PointsNormalsFacesAndTypedExtrasSurvive) {
  TempDir dir;
  PointCloud original = richCloud();
  io::writePly(dir.file("r.ply"), original, GetParam());
  PointCloud back = io::readScan(dir.file("r.ply"));
  expectSameCloud(original, back);
  EXPECT_EQ(back.extraTypes.at("part"), "uchar");
  EXPECT_EQ(back.extraTypes.at("label"), "int");
  EXPECT_EQ(back.extraTypes.at("quality"), "float");
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PlyRoundTrip,
                         ::testing::Values(io::PlyEncoding::Ascii, io::PlyEncoding::BinaryLittleEndian,
                                           io::PlyEncoding::BinaryBigEndian));

TEST(PlyWriter, UcharPartOfThePopulationMeshIsWrittenBackAsUchar) {
  TempDir dir;
  PointCloud mesh = io::readScan(std::string(SF_SHARED_DATA_DIR) + "/population/f001.mesh.ply");
  io::writePly(dir.file("m.ply"), mesh);
  std::string bytes = readBytes(dir.file("m.ply"));
  EXPECT_NE(bytes.find("property uchar part\n"), std::string::npos);
  PointCloud back = io::readScan(dir.file("m.ply"));
  expectSameCloud(mesh, back);
}

TEST(PlyWriter, RefusesInconsistentClouds) {
  TempDir dir;
  PointCloud cloud = richCloud();
  cloud.extra["part"].pop_back();
  expectError([&] { io::writePly(dir.file("bad.ply"), cloud); }, dir.file("bad.ply"), "extra property 'part'",
              ErrorKind::BadUsage);
  cloud = richCloud();
  cloud.faces.push_back({0, 1, 400});
  expectError([&] { io::writePly(dir.file("bad.ply"), cloud); }, dir.file("bad.ply"), "references vertex 400",
              ErrorKind::BadUsage);
}
