// Known answers for the pieces of the limb and volume measures: closed
// solids' volumes, the plateau search on analytic curves, limb girths of
// tubes with a known radius profile.
#include "SyntheticBodies.h"
#include "measure/AxisSections.h"
#include "measure/BodyVolume.h"
#include "measure/MeshMeasurer.h"
#include "measure/MeshSections.h"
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

namespace {

// A closed axis-aligned box as 12 outward faces, appended with `part`.
void addBox(test::PartMesh& m, const Vec3& lo, const Vec3& hi, Part part) {
  const int32_t b = int32_t(m.vertices.size());
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  m.part.resize(m.vertices.size(), uint8_t(part));
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.faces.push_back({b + f[0], b + f[1], b + f[2]});
    m.faces.push_back({b + f[0], b + f[2], b + f[3]});
  }
}

// A closed 72-gon prism of radius r from z0 to z1 on the z axis (fans at both ends).
void addPrism(test::PartMesh& m, double r, double z0, double z1, Part part) {
  const int n = 72;
  const int32_t b = int32_t(m.vertices.size());
  for (double z : {z0, z1})
    for (int k = 0; k < n; ++k)
      m.vertices.emplace_back(float(r * std::cos(2 * M_PI * k / n)), float(r * std::sin(2 * M_PI * k / n)), float(z));
  m.vertices.emplace_back(0.f, 0.f, float(z0));
  m.vertices.emplace_back(0.f, 0.f, float(z1));
  m.part.resize(m.vertices.size(), uint8_t(part));
  for (int k = 0; k < n; ++k) {
    const int32_t a = b + k, c = b + (k + 1) % n;
    m.faces.push_back({a, c, c + n});
    m.faces.push_back({a, c + n, a + n});
    m.faces.push_back({b + 2 * n, c, a});
    m.faces.push_back({b + 2 * n + 1, a + n, c + n});
  }
}

}  // namespace

TEST(BodyVolume, OverlappingClosedPartsCountTheirCommonSpaceOnce) {
  test::PartMesh m;
  addBox(m, {0, 0, 0}, {10, 10, 10}, Part::Torso);
  addBox(m, {5, 0, 0}, {15, 10, 10}, Part::LeftArm);
  EXPECT_NEAR(enclosedVolume(m.vertices, m.faces), 2000.0, 1e-9);  // the overlap twice
  EXPECT_NEAR(unionVolume(m.vertices, m.faces, m.part), 1500.0, 1e-6);
  // The body mesh's joins: a leg's tube running 50 mm into the torso's.
  test::PartMesh tubes;
  addPrism(tubes, 50, 0, 200, Part::LeftLeg);
  addPrism(tubes, 50, 150, 350, Part::Torso);
  const double area = 0.5 * 72 * 50 * 50 * std::sin(2 * M_PI / 72);
  EXPECT_NEAR(unionVolume(tubes.vertices, tubes.faces, tubes.part), area * 350, 1e-3 * area * 350);
  // Apart: the plain sum.
  test::PartMesh apart;
  addBox(apart, {0, 0, 0}, {10, 10, 10}, Part::Torso);
  addBox(apart, {20, 0, 0}, {30, 10, 10}, Part::LeftArm);
  EXPECT_NEAR(unionVolume(apart.vertices, apart.faces, apart.part), 2000.0, 1e-9);
}

TEST(BodyVolume, PiecesOfOneSkinAreMeasuredTogether) {
  // One closed box whose faces carry two parts (as the truth meshes' and the
  // phantom's): neither part is closed, so the volume is what all enclose.
  test::PartMesh m;
  addBox(m, {0, 0, 0}, {10, 10, 20}, Part::Torso);
  for (size_t v = 0; v < m.vertices.size(); ++v)
    if (m.vertices[v].z() > 10) m.part[v] = uint8_t(Part::Head);
  EXPECT_NEAR(unionVolume(m.vertices, m.faces, m.part), 2000.0, 1e-9);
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

// One number per size: a body file read back is its mesh 1e-4 mm off (float
// round-off of the frame change). The plateau's centre must move that little
// too, when a sample crosses the band's edge or the search range gains a sample.
TEST(PlateauSearch, TheCentreMovesContinuouslyWithTheCurveAndTheRange) {
  // A flat maximum of 10 from 40 to 60 with sloping sides; tolerance 1 puts
  // the run's ends where the slopes are 1 below, a sample just inside or outside.
  auto profile = [](double offset) {
    return [offset](double t) { return 10 - std::max(0.0, 39.0 + offset - t) - std::max(0.0, t - 61.0); };
  };
  const double in = plateauExtreme(profile(-1e-6), 0, 100, 2.0, 1.0, false).t;
  const double out = plateauExtreme(profile(+1e-6), 0, 100, 2.0, 1.0, false).t;
  EXPECT_NEAR(in, out, 1e-4);
  EXPECT_NEAR(in, 50.0, 0.01);
  // The range's last grid sample coming and going (100 - 1e-6 vs 100 + 1e-6
  // on a 2 mm grid from 0) at a maximum at the range's end.
  auto rising = [](double t) { return t; };
  const double shorter = plateauExtreme(rising, 0, 100 - 1e-6, 2.0, 3.0, false).t;
  const double longer = plateauExtreme(rising, 0, 100 + 1e-6, 2.0, 3.0, false).t;
  EXPECT_NEAR(shorter, longer, 1e-4);
  EXPECT_NEAR(shorter, 98.5, 1e-4);
  EXPECT_EQ(plateauExtreme(rising, 10, 5, 2.0, 3.0, false).value, 0.0) << "an empty range finds nothing";
}

TEST(AxisSections, ASectionsCentreIsItsAreaCentroid) {
  // An elliptic tube's sections, then with one side flattened: the mean of
  // the hull's corners would run 9 mm off as 16 corners merge into 2.
  test::PartMesh tube;
  test::addEllipticTube(tube, Vec3(0, 0, 0), 40, 20, 0, 100, 11, 72, Part::LeftArm);
  const AxisSections s(tube.vertices, tube.faces, Vec3d::UnitZ());
  const Vec3d c = s.centre(50);
  EXPECT_NEAR(c.x(), 0.0, 1e-3);
  EXPECT_NEAR(c.y(), 0.0, 1e-3);
  // The centre of the area moves by the area's change only.
  for (Vec3& p : tube.vertices)
    if (p.x() > 30) p.x() = 30;
  const Vec3d squashed = AxisSections(tube.vertices, tube.faces, Vec3d::UnitZ()).centre(50);
  EXPECT_LT(squashed.x(), 0.0);  // the area lost on +x
  EXPECT_GT(squashed.x(), -3.0);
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

// Limb girths and levels with a known answer: one leg and one arm as vertical
// tubes whose radius profile has a flat ankle, calf, knee, thigh, upper arm and
// wrist in the bands docs/measurements.md gives (stature 1600 mm, floor z = 0,
// crotch at 750 mm, armpit at 1250 mm). Each girth must be its ring's
// perimeter, taken at the centre of its flat stretch.
TEST(MeshMeasurer, LimbGirthsOfTubesWithAKnownProfile) {
  constexpr int kRays = 72;
  test::PartMesh body;
  // Leg (z, radius): ankle 33 at 100-160 (band 64-320), calf 55 at 250-300,
  // knee 45 at 390-420 (band 0.48-0.6 x 750), thigh 75 at 690-710 (25-80 below the crotch).
  test::addProfiledTube(body, 100, 0,
                        {{0, 45}, {60, 40}, {100, 33}, {160, 33}, {200, 40}, {250, 55}, {300, 55}, {350, 50},
                         {390, 45}, {420, 45}, {460, 50}, {600, 65}, {690, 75}, {710, 75}, {750, 73}},
                        2.0, kRays, Part::LeftLeg);
  // Arm, hand tip at 550: wrist 24 at 740-770 (band 0.08-0.2 x stature above
  // the tip), upper arm 48 at 1110-1140 (band 0.06-0.12 x stature below the armpit).
  test::addProfiledTube(body, 300, 0,
                        {{550, 20}, {640, 34}, {710, 30}, {740, 24}, {770, 24}, {800, 30}, {900, 36},
                         {1070, 44}, {1110, 48}, {1140, 48}, {1180, 44}, {1250, 42}},
                        2.0, kRays, Part::LeftArm);
  const MeasureOptions options;
  const MeshMeasurer mesh(body.vertices, body.faces, body.part, 0.0, 1600.0, options);
  const LegSizes leg = mesh.leg(Part::LeftLeg, 750.0);
  const ArmSizes arm = mesh.arm(Part::LeftArm, Vec3(260, 0, 1250));
  struct Expected { const char* name; const LimbGirth& found; double radius, level; };
  for (const Expected& e : {Expected{"ankle", leg.ankle, 33, 130}, Expected{"calf", leg.calf, 55, 275},
                            Expected{"knee", leg.knee, 45, 405}, Expected{"thigh", leg.thigh, 75, 700},
                            Expected{"upper_arm", arm.upperArm, 48, 1125}, Expected{"wrist", arm.wrist, 24, 755}}) {
    EXPECT_NEAR(e.found.girth, test::polygonPerimeter(e.radius, kRays), 0.05) << e.name;
    EXPECT_NEAR(e.found.level, e.level, 2.0) << e.name;
  }
}

// The neck base and the back waist length with a known answer: a round trunk
// (radius 150 mm up to 1250) narrowing linearly into a neck of radius 50 from
// 1350 up. The neck base is where the girth has grown 10 % over the neck's
// (radius 55: z = 1345); the back of a straight trunk is a straight tape.
TEST(MeshMeasurer, NeckBaseBackWaistLengthAndShoulderWidthOfAKnownTrunk) {
  constexpr int kRays = 72;
  test::PartMesh body;
  test::addProfiledTube(body, 0, 0, {{800, 150}, {1250, 150}, {1350, 50}, {1500, 50}}, 1.0, kRays, Part::Torso);
  const MeasureOptions options;
  const MeshSections trunk(body.vertices, body.faces, body.part, options.armRule);
  const MeshMeasurer mesh(body.vertices, body.faces, body.part, 0.0, 1600.0, options);
  const LimbGirth neck = mesh.neckBase(trunk, 1250.0);
  EXPECT_NEAR(neck.level, 1345.0, 0.1);
  // The level is bisected to 0.05 mm on a ramp of 2 pi mm of girth per mm.
  EXPECT_NEAR(neck.girth, test::polygonPerimeter(55.0, kRays), 0.35);
  EXPECT_NEAR(mesh.backWaistLength(trunk, Vec3(0, 150, 1240), 1000.0), 240.0, 0.01);
  // Acromions at the sides and the cervicale at the back of one level: the
  // tape over the back is half the ring.
  const double z = 1100.5;
  EXPECT_NEAR(mesh.shoulderWidth(Vec3(150, 0, z), Vec3(-150, 0, z), Vec3(0, 150, z), mesh.upperBodyFaces(1000)),
              0.5 * test::polygonPerimeter(150.0, kRays), 0.05);
}
