// Known answers for the pieces of the limb and volume measures: closed
// solids' volumes, the plateau search on analytic curves, limb girths of
// tubes with a known radius profile.
#include "SyntheticBodies.h"
#include "measure/AxisSections.h"
#include "measure/BodyVolume.h"
#include "measure/PlateauSearch.h"
#include <gtest/gtest.h>
#include <cmath>

using namespace sf;

TEST(BodyVolume, ClosedCubeAndOrientation) {
  const std::vector<Vec3> v = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0},
                               {0, 0, 10}, {10, 0, 10}, {10, 10, 10}, {0, 10, 10}};
  std::vector<Triangle> f = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                             {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  EXPECT_NEAR(enclosedVolume(v, f), 1000.0, 1e-9);
  for (Triangle& t : f) std::swap(t[1], t[2]);  // inward faces: the same volume
  EXPECT_NEAR(enclosedVolume(v, f), 1000.0, 1e-9);
}

TEST(BodyVolume, CappedPrismIsAreaTimesHeight) {
  // A closed 72-gon prism, radius 50, height 200: the body mesh's parts are such tubes.
  const int n = 72;
  std::vector<Vec3> v;
  for (int z : {0, 200})
    for (int k = 0; k < n; ++k)
      v.emplace_back(float(50 * std::cos(2 * M_PI * k / n)), float(50 * std::sin(2 * M_PI * k / n)), float(z));
  v.emplace_back(0.f, 0.f, 0.f);
  v.emplace_back(0.f, 0.f, 200.f);
  std::vector<Triangle> f;
  for (int k = 0; k < n; ++k) {
    const int a = k, b = (k + 1) % n;
    f.push_back({a, b, b + n});
    f.push_back({a, b + n, a + n});
    f.push_back({2 * n, b, a});
    f.push_back({2 * n + 1, a + n, b + n});
  }
  const double area = 0.5 * n * 50 * 50 * std::sin(2 * M_PI / n);
  EXPECT_NEAR(enclosedVolume(v, f), area * 200, 1e-5 * area * 200);  // float vertices
}

TEST(PlateauSearch, FlatExtremeIsTakenAtThePlateauCentre) {
  // Minimum flat (within 0.5) from 100 to 140, its lowest sample at 103.
  auto f = [](double t) {
    return 200 + std::max(0.0, 100 - t) + std::max(0.0, t - 140) - (std::abs(t - 103) < 0.5 ? 0.4 : 0.0);
  };
  const PlateauLevel p = plateauExtreme(f, 50, 200, 1.0, 1.0, true);
  EXPECT_NEAR(p.t, 120.0, 1.0);
  EXPECT_NEAR(p.extreme, 199.6, 1e-9);
  // A sharp maximum is its own plateau.
  const PlateauLevel q = plateauExtreme([](double t) { return 100 - std::abs(t - 77); }, 0, 200, 1.0, 0.5, false);
  EXPECT_NEAR(q.t, 77.0, 1e-9);
  EXPECT_NEAR(q.value, 100.0, 1e-9);
}

TEST(AxisSections, TiltedTubeSectionsPerpendicularToItsAxisAreItsRings) {
  // A circular tube of radius 30 along a 45-degree axis (an abducted arm):
  // sections perpendicular to the axis are its circles, horizontal ones ellipses.
  test::PartMesh tube;
  test::addEllipticTube(tube, Vec3(0, 0, 0), 30, 30, 0, 400, 201, 72, Part::LeftArm);
  const Eigen::AngleAxisf tilt(float(M_PI / 4), Vec3::UnitY());
  for (Vec3& p : tube.vertices) p = tilt * p;
  const Vec3d axis = (tilt * Vec3::UnitZ()).cast<double>();
  const AxisSections along(tube.vertices, tube.faces, axis);
  const double ring = 72 * 2 * 30 * std::sin(M_PI / 72);  // the 72-gon's perimeter
  EXPECT_NEAR(along.girth(200), ring, 0.05);
  const AxisSections horizontal(tube.vertices, tube.faces, Vec3d::UnitZ());
  const double z = along.centre(200).z();
  EXPECT_NEAR(horizontal.girth(z), test::ellipsePerimeter(30 * std::sqrt(2.0), 30), 1.0);
}
