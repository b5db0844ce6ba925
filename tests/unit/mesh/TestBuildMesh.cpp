#include "mesh/BuildMesh.h"

#include "core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace sf;

namespace {

constexpr float kPi = 3.14159265f;

// Every part a vertical cylinder (radius r, z from z0 to z0 + height) with rays
// in the resample convention: ray 0 at -Y, angles towards +X, axis +Z.
RingStack cylinders(float height, float r, int rays = 72) {
  RingStack s;
  s.rays = rays;
  for (int p = 0; p < kPartCount; ++p) {
    PartRings& pr = s.parts[p];
    pr.part = Part(p);
    const Vec3 c(300.f * float(p), 0.f, 0.f);
    for (float z = 0.f; z <= height + 1e-3f; z += 2.f) {
      Ring ring;
      ring.level = z;
      ring.centre = c + Vec3(0, 0, z);
      for (int k = 0; k < rays; ++k) {
        const float a = 2.f * kPi * float(k) / float(rays);
        ring.samples.push_back(ring.centre + r * Vec3(std::sin(a), -std::cos(a), 0.f));
      }
      ring.filled.assign(rays, 0);
      pr.rings.push_back(ring);
    }
    pr.extentLo = 0.f;
    pr.extentHi = height;
  }
  return s;
}

MeshOptions smallOptions() {
  MeshOptions o;
  o.ringsPerPart = {20, 30, 25, 25, 40, 40};
  return o;
}

}  // namespace

TEST(BuildMesh, TwoBodiesOfDifferentHeightShareTheTopology) {
  const BodyMesh a = buildMesh(cylinders(300.f, 80.f), Landmarks{}, smallOptions());
  const BodyMesh b = buildMesh(cylinders(520.f, 60.f), Landmarks{}, smallOptions());
  EXPECT_TRUE(a.sameTopology(b));
  EXPECT_EQ(a.vertices.size(), size_t((20 + 30 + 25 + 25 + 40 + 40) * 72 + 2 * kPartCount));
  EXPECT_EQ(a.part.size(), a.vertices.size());
  // Vertex (part, ring, ray) sits at the same normalised height on both bodies.
  const int top = a.vertexIndex(Part::Torso, 29, 5), mid = a.vertexIndex(Part::Torso, 15, 0);
  EXPECT_NEAR(a.vertices[top].z(), 300.f, 1e-3f);
  EXPECT_NEAR(b.vertices[top].z(), 520.f, 1e-3f);
  EXPECT_NEAR(a.vertices[mid].z() / 300.f, b.vertices[mid].z() / 520.f, 1e-5f);
  EXPECT_EQ(a.part[a.vertexIndex(Part::RightLeg, 3, 3)], uint8_t(Part::RightLeg));
  EXPECT_EQ(a.partOffset[int(Part::Torso)], 20 * 72 + 2);
}

TEST(BuildMesh, IsAClosedConsistentlyOrientedManifold) {
  const BodyMesh m = buildMesh(cylinders(200.f, 50.f), Landmarks{}, smallOptions());
  std::map<std::pair<int, int>, int> directed;
  for (const Triangle& t : m.faces)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge used twice in one direction";
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "edge with one face";
  }
}

TEST(BuildMesh, NormalsPointOutwardAndTheVolumeIsPositive) {
  const float r = 50.f, h = 200.f;
  const BodyMesh m = buildMesh(cylinders(h, r), Landmarks{}, smallOptions());
  double volume = 0;
  for (const Triangle& t : m.faces)
    volume += m.vertices[t[0]].cast<double>().dot(m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) / 6.0;
  const double polygonArea = 0.5 * 72 * r * r * std::sin(2 * kPi / 72);
  EXPECT_NEAR(volume, kPartCount * polygonArea * h, 1e-3 * volume);
  const std::vector<Vec3> n = ringVertexNormals(m);
  const int v = m.vertexIndex(Part::Head, 10, 18);  // ray 18 faces +X
  EXPECT_GT(n[v].dot(Vec3::UnitX()), 0.99f);
  const int capTop = m.partOffset[0] + 20 * 72 + 1;
  EXPECT_GT(n[capTop].dot(Vec3::UnitZ()), 0.99f);
}

TEST(BuildMesh, CapsReachTheDataExtent) {
  RingStack s = cylinders(200.f, 50.f);
  s.parts[int(Part::Head)].extentHi = 230.f;  // the top of a head above its last ring
  const BodyMesh m = buildMesh(s, Landmarks{}, smallOptions());
  EXPECT_NEAR(m.vertices[m.partOffset[0] + 20 * 72 + 1].z(), 230.f, 1e-3f);
  EXPECT_NEAR(m.vertices[m.partOffset[0] + 20 * 72].z(), 0.f, 1e-3f);
}

TEST(BuildMesh, LandmarkEndsPlaceTheTorsoBetweenCrotchAndNeck) {
  Landmarks lm;
  lm.crotch.position = Vec3(0, 0, 40.f);
  lm.neck.position = Vec3(0, 0, 180.f);
  lm.valid = true;
  MeshOptions o = smallOptions();
  o.ends = PartEnds::Landmarks;
  const BodyMesh m = buildMesh(cylinders(200.f, 50.f), lm, o);
  EXPECT_NEAR(m.vertices[m.vertexIndex(Part::Torso, 0, 0)].z(), 40.f, 1e-3f);
  EXPECT_NEAR(m.vertices[m.vertexIndex(Part::Torso, 29, 0)].z(), 180.f, 1e-3f);
  EXPECT_NEAR(m.vertices[m.vertexIndex(Part::LeftLeg, 39, 0)].z(), 40.f, 1e-3f);
}

TEST(BuildMesh, APartWithoutRingsIsBadInput) {
  RingStack s = cylinders(100.f, 50.f);
  s.parts[int(Part::LeftArm)].rings.clear();
  try {
    buildMesh(s, Landmarks{}, smallOptions());
    FAIL() << "no error for a part without rings";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("left_arm"), std::string::npos);
  }
}
