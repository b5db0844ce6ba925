#include "core/Error.h"
#include "io/SurfaceSampler.h"
#include <gtest/gtest.h>

namespace {

// A 100 x 100 mm square: the left half one triangle pair, the right half a
// fan of 200 thin triangles (vertices crowd the right half).
sf::PointCloud unevenSquare() {
  sf::PointCloud m;
  m.points = {{0, 0, 0}, {50, 0, 0}, {50, 100, 0}, {0, 100, 0}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  m.extra["part"] = {1, 1, 1, 1};
  for (int i = 0; i < 100; ++i) {
    const int32_t base = int32_t(m.points.size());
    const float y0 = float(i), y1 = float(i + 1);
    for (const sf::Vec3& p : {sf::Vec3(50, y0, 0), sf::Vec3(100, y0, 0), sf::Vec3(100, y1, 0), sf::Vec3(50, y1, 0)}) {
      m.points.push_back(p);
      m.extra["part"].push_back(2);
    }
    m.faces.push_back({base, base + 1, base + 2});
    m.faces.push_back({base, base + 2, base + 3});
  }
  m.points.push_back({500, 500, 500});  // on no triangle
  m.extra["part"].push_back(3);
  return m;
}

}  // namespace

TEST(SurfaceSampler, SamplesEvenlyByAreaNotByVertices) {
  const sf::PointCloud mesh = unevenSquare();
  const sf::io::SurfaceSampling s = sf::io::sampleSurface(mesh, 10.0, 1000000);  // 1 per 10 mm2
  size_t left = 0, right = 0;
  for (const sf::Vec3& p : s.cloud.points) {
    if (p.z() > 1) continue;
    (p.x() < 50 ? left : right)++;
  }
  EXPECT_NEAR(double(left), 500.0, 1.0);  // systematic: each half its share within one sample
  EXPECT_NEAR(double(right), 500.0, 1.0);
  EXPECT_TRUE(s.cloud.faces.empty());
  // The lone vertex is kept; properties come from the nearest corner.
  ASSERT_EQ(s.cloud.size(), 1001u);
  EXPECT_EQ(s.cloud.points.back(), sf::Vec3(500, 500, 500));
  ASSERT_EQ(s.cloud.extra.at("part").size(), s.cloud.size());
  for (size_t i = 0; i + 1 < s.cloud.size(); ++i)
    EXPECT_EQ(s.cloud.extra.at("part")[i], s.cloud.points[i].x() < 50 ? 1.f : 2.f) << i;
}

TEST(SurfaceSampler, EveryVertexHasANearbySample) {
  const sf::PointCloud mesh = unevenSquare();
  const sf::io::SurfaceSampling s = sf::io::sampleSurface(mesh, 10.0, 1000000);
  ASSERT_EQ(s.sampleOfVertex.size(), mesh.size());
  for (size_t v = 0; v < mesh.size(); ++v) {
    ASSERT_LT(s.sampleOfVertex[v], s.cloud.size());
    // Samples are ~3 mm apart, so one lies within a few mm of every vertex.
    EXPECT_LT((s.cloud.points[s.sampleOfVertex[v]] - mesh.points[v]).norm(), 8.f) << v;
  }
  EXPECT_EQ(s.sampleOfVertex.back(), s.cloud.size() - 1);  // the lone vertex stands for itself
}

TEST(SurfaceSampler, SameMeshSameSamplesAndTooManyIsRefused) {
  const sf::PointCloud mesh = unevenSquare();
  EXPECT_EQ(sf::io::sampleSurface(mesh, 10.0, 1000000).cloud.points,
            sf::io::sampleSurface(mesh, 10.0, 1000000).cloud.points);
  sf::PointCloud named = mesh;
  named.sourcePath = "big.ply";
  try {
    sf::io::sampleSurface(named, 10.0, 100);
    FAIL() << "no error";
  } catch (const sf::Error& e) {
    EXPECT_EQ(e.kind(), sf::ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("big.ply"), std::string::npos);
  }
}
