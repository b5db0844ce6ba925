#include "mesh/MeshDistance.h"

#include "core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace sf;

namespace {

// A UV sphere of radius r: the exact distance of p is | |p| - r | up to facets.
void sphere(float r, int n, std::vector<Vec3>& v, std::vector<Triangle>& f) {
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const float th = 3.14159265f * float(i) / float(n), ph = 3.14159265f * float(j) / float(n);
      v.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  auto at = [n](int i, int j) { return i * 2 * n + (j % (2 * n)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      f.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      f.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
}

}  // namespace

TEST(MeshDistance, TriangleRegions) {
  const Vec3 a(0, 0, 0), b(10, 0, 0), c(0, 10, 0);
  EXPECT_TRUE(closestPointOnTriangle(Vec3(2, 2, 5), a, b, c).isApprox(Vec3(2, 2, 0)));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(-3, -4, 0), a, b, c).isApprox(a));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(5, -3, 1), a, b, c).isApprox(Vec3(5, 0, 0)));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(10, 10, 0), a, b, c).isApprox(Vec3(5, 5, 0)));
}

TEST(MeshDistance, MatchesBruteForceOnASphere) {
  std::vector<Vec3> v;
  std::vector<Triangle> f;
  sphere(100.f, 30, v, f);
  const MeshDistance md(v, f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-250.f, 250.f);
  for (int i = 0; i < 300; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    float brute = std::numeric_limits<float>::max();
    for (const Triangle& t : f) brute = std::min(brute, (closestPointOnTriangle(p, v[t[0]], v[t[1]], v[t[2]]) - p).norm());
    int bruteVertex = 0;
    for (size_t k = 0; k < v.size(); ++k)
      if ((v[k] - p).squaredNorm() < (v[bruteVertex] - p).squaredNorm()) bruteVertex = int(k);
    EXPECT_NEAR(md.distance(p), brute, 1e-3f);
    EXPECT_NEAR((v[md.nearestVertex(p)] - p).norm(), (v[bruteVertex] - p).norm(), 1e-3f);
    EXPECT_NEAR(md.distance(p), std::fabs(p.norm() - 100.f), 1.0f);
  }
}

TEST(MeshDistance, RejectsEmptyAndBrokenMeshes) {
  EXPECT_THROW(MeshDistance({}, {}), Error);
  EXPECT_THROW(MeshDistance({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()}, {Triangle{0, 1, 7}}), Error);
}
