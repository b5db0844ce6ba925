#include "grading/SurfaceCheck.h"
#include <gtest/gtest.h>

namespace sf::grading {
namespace {

// A 100 mm cube (1 litre), faces wound outwards.
BodyMesh cube() {
  BodyMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.push_back(Vec3(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)) * 100.f);
  mesh.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  mesh.part.assign(8, 0);
  return mesh;
}

TEST(SurfaceCheck, VolumeOfAClosedMeshByTheDivergenceTheorem) {
  const BodyMesh mesh = cube();
  EXPECT_NEAR(enclosedLitres(mesh.vertices, mesh.faces), 1.0, 1e-9);
  std::vector<Vec3> moved = mesh.vertices;
  for (Vec3& v : moved) v = v * 2.f + Vec3(500, -300, 20);  // translation does not matter
  const SurfaceReport report = SurfaceCheck(mesh).check(moved);
  EXPECT_NEAR(report.volumeLitres, 8.0, 1e-6);
  EXPECT_EQ(report.flippedTriangles, 0);
  EXPECT_TRUE(report.plausible());
}

TEST(SurfaceCheck, AVertexPushedThroughTheOppositeFaceFoldsItsTriangles) {
  const BodyMesh mesh = cube();
  std::vector<Vec3> folded = mesh.vertices;
  folded[7] = Vec3(50, 50, -50);  // the top corner pushed below the floor
  const SurfaceReport report = SurfaceCheck(mesh).check(folded);
  EXPECT_GT(report.flippedTriangles, 0);
  EXPECT_FALSE(report.plausible());
  // A small move that only tilts the triangles is no fold.
  std::vector<Vec3> tilted = mesh.vertices;
  tilted[7] += Vec3(20, -10, 15);
  EXPECT_EQ(SurfaceCheck(mesh).check(tilted).flippedTriangles, 0);
}

TEST(SurfaceCheck, AnInsideOutBodyHasNoPositiveVolume) {
  const BodyMesh mesh = cube();
  std::vector<Vec3> mirrored = mesh.vertices;
  for (Vec3& v : mirrored) v.x() = -v.x();
  const SurfaceReport report = SurfaceCheck(mesh).check(mirrored);
  EXPECT_LT(report.volumeLitres, 0);
  EXPECT_FALSE(report.plausible());
}

}  // namespace
}  // namespace sf::grading
