// Body files keep everything measuring them needs through every format: the
// mesh in its layout's vertex order, the frame, landmarks, levels and the sizes
// taken on the scan; a scan is not a body file; damaged metadata is refused
// with the file named.
#include "IoTestSupport.h"
#include "bodyfile/BodyFile.h"
#include "io/PlyWriter.h"
#include "mesh/BuildMesh.h"
#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <random>

namespace sf {
namespace {

// A small body of the consistent layout (8 rays) with distinct vertices.
BodyMesh smallBody() {
  BodyMesh mesh;
  mesh.rays = 8;
  mesh.ringsPerPart = {3, 4, 2, 2, 3, 3};
  size_t count = 0;
  for (int p = 0; p < kPartCount; ++p) {
    mesh.partOffset[size_t(p)] = int(count);
    count += size_t(mesh.ringsPerPart[size_t(p)] * mesh.rays + 2);
    mesh.part.resize(count, uint8_t(p));
  }
  mesh.faces = ringMeshFaces(mesh.ringsPerPart, mesh.rays);
  std::mt19937 random(3);
  std::uniform_real_distribution<float> u(-500.f, 500.f);
  for (size_t v = 0; v < count; ++v) mesh.vertices.emplace_back(u(random), u(random), 800.f + u(random));
  return mesh;
}

BodyFileMeta someMeta() {
  BodyFileMeta meta;
  Eigen::Affine3d frame = Eigen::Translation3d(10, -20, 30) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitX());
  meta.fileToBody = frame.matrix();
  meta.landmarks = {{"crotch", Vec3(1, 2, 780)}, {"left_armpit", Vec3(150, 0, 1250)}};
  meta.levels = {{"bust", 1201.25}, {"waist", 1040.5}};
  meta.fromScan = {{"stature", 1642.7}, {"bust", 931.4}};
  meta.density = 1.07;
  meta.floorZ = -0.25;
  meta.bustRingDeficit = 2.5;
  return meta;
}

class BodyFileFormats : public ::testing::TestWithParam<const char*> {};

TEST_P(BodyFileFormats, RoundTripKeepsTheBodyAndItsMetadata) {
  const test::TempDir dir;
  const std::string path = dir.file(std::string("body.") + GetParam());
  const BodyMesh body = smallBody();
  const BodyFileMeta meta = someMeta();
  writeBodyFile(path, body, meta);
  ASSERT_TRUE(isBodyFile(path));
  const std::optional<BodyFile> read = readBodyFile(path);
  ASSERT_TRUE(read);
  ASSERT_EQ(read->mesh.vertices.size(), body.vertices.size());
  float worst = 0;
  for (size_t v = 0; v < body.vertices.size(); ++v)
    worst = std::max(worst, (read->mesh.vertices[v] - body.vertices[v]).norm());
  EXPECT_LT(worst, 1e-3f);  // float in the file frame, back to the body frame
  EXPECT_EQ(read->mesh.faces, body.faces);
  EXPECT_EQ(read->mesh.part, body.part);
  EXPECT_EQ(read->mesh.partOffset, body.partOffset);
  EXPECT_TRUE(read->meta.fileToBody.isApprox(meta.fileToBody, 1e-12));
  EXPECT_EQ(read->meta.levels, meta.levels);
  EXPECT_EQ(read->meta.fromScan, meta.fromScan);
  EXPECT_EQ(read->meta.density, 1.07);
  EXPECT_EQ(read->meta.floorZ, std::optional<double>(-0.25));
  EXPECT_EQ(read->meta.bustRingDeficit, std::optional<double>(2.5));
  ASSERT_EQ(read->meta.landmarks.size(), 2u);
  EXPECT_TRUE(read->meta.landmarks.at("crotch").isApprox(Vec3(1, 2, 780)));
}

INSTANTIATE_TEST_SUITE_P(AllFormats, BodyFileFormats, ::testing::Values("ply", "obj", "stl", "PLY"));

TEST(BodyFile, AScanIsNotABodyFile) {
  const test::TempDir dir;
  const std::string path = dir.file("scan.ply");
  PointCloud scan;
  scan.points = test::bodyPoints(500);
  io::writePly(path, scan);
  EXPECT_FALSE(isBodyFile(path));
  EXPECT_FALSE(readBodyFile(path));
}

TEST(BodyFile, AnotherExtensionIsRefused) {
  const test::TempDir dir;
  test::expectError([&] { writeBodyFile(dir.file("body.xyz"), smallBody(), someMeta()); }, "body.xyz",
                    ".ply, .obj or .stl", ErrorKind::BadUsage);
}

TEST(BodyFile, AMeshEditedAfterWritingIsRefused) {
  const test::TempDir dir;
  const std::string path = dir.file("edited.ply");
  BodyMesh body = smallBody();
  writeBodyFile(path, body, someMeta());
  PointCloud edited;
  edited.points = body.vertices;
  edited.points.pop_back();  // re-meshed: one vertex fewer, same metadata
  edited.faces = {{0, 1, 2}};
  edited.comments = {encodeBodyMeta(someMeta())};
  io::writePly(path, edited);
  test::expectError([&] { readBodyFile(path); }, "edited.ply", "layout");
}

TEST(BodyFile, DamagedMetadataIsRefusedNamingTheFile) {
  const test::TempDir dir;
  const std::string path = dir.file("damaged.obj");
  writeBodyFile(path, smallBody(), someMeta());
  std::string text = test::readBytes(path);
  const std::string damaged[] = {"\"from_scan\":{", "\"rays\":8", "\"file_to_body\":[", "\"crotch\":[1,2",
                                 "\"bust_ring_deficit_mm\":2.5"};
  const std::string replacement[] = {"\"from_scan\":{{", "\"rays\":1", "\"file_to_body\":[2,", "\"crotch\":[1e308,2",
                                     "\"bust_ring_deficit_mm\":-1"};
  const std::string fragments[] = {"JSON", "layout", "file_to_body", "landmark crotch", "bust_ring_deficit_mm"};
  for (int i = 0; i < 5; ++i) {
    std::string bad = text;
    const size_t at = bad.find(damaged[i]);
    ASSERT_NE(at, std::string::npos) << damaged[i];
    bad.replace(at, damaged[i].size(), replacement[i]);
    test::writeBytes(path, bad);
    test::expectError([&] { readBodyFile(path); }, "damaged.obj", fragments[i]);
  }
}

TEST(BodyFile, AnStlWithoutItsSidecarIsAMesh) {
  const test::TempDir dir;
  const std::string path = dir.file("body.stl");
  writeBodyFile(path, smallBody(), someMeta());
  std::remove(bodySidecarPath(path).c_str());
  EXPECT_FALSE(isBodyFile(path));
}

}  // namespace
}  // namespace sf
