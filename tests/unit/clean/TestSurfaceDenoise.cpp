// Bringing a noisy scan to the reference noise: on a sphere of a torso's
// curvature the noise across the surface drops to the target, the surface
// stays where it is, and a scan already at the target is left alone.
#include "clean/NoiseEstimate.h"
#include "clean/SurfaceDenoise.h"
#include <gtest/gtest.h>
#include <cmath>
#include <random>

namespace {

constexpr double kRadius = 150.0;  // mm, a torso's roundness

// A sphere sampled about every 2 mm, each point moved along the radius by N(0, sigma).
std::vector<sf::Vec3> noisySphere(double sigma) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<sf::Vec3> points;
  const int rings = int(M_PI * kRadius / 2.0);
  for (int i = 1; i < rings; ++i) {
    const double theta = M_PI * i / rings;
    const int n = int(2 * M_PI * kRadius * std::sin(theta) / 2.0);
    for (int k = 0; k < n; ++k) {
      const double phi = 2 * M_PI * (k + 0.5 * (i % 2)) / n;
      const sf::Vec3d dir(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      points.push_back(((kRadius + noise(rng)) * dir).cast<float>());
    }
  }
  return points;
}

struct RadialError {
  double mean = 0, sd = 0;
};
RadialError radialError(const std::vector<sf::Vec3>& points) {
  double sum = 0, sum2 = 0;
  for (const sf::Vec3& p : points) {
    const double e = double(p.norm()) - kRadius;
    sum += e;
    sum2 += e * e;
  }
  const double n = double(points.size());
  return {sum / n, std::sqrt(sum2 / n - (sum / n) * (sum / n))};
}

}  // namespace

TEST(SurfaceDenoise, BringsTheNoiseAcrossTheSurfaceToTheTarget) {
  for (double sigma : {1.2, 2.0}) {
    const std::vector<sf::Vec3> points = noisySphere(sigma);
    const sf::PointGrid grid(points, 8.f);
    const double estimated = sf::estimateNoise(points, grid, 8.f);
    const std::vector<sf::Vec3> moved = sf::bringNoiseTo(points, grid, 8.f, estimated, {});
    const RadialError before = radialError(points), after = radialError(moved);
    std::printf("sigma %.1f: estimated %.2f, radial sd %.2f -> %.2f mm, mean %+.2f -> %+.2f mm\n", sigma,
                estimated, before.sd, after.sd, before.mean, after.mean);
    EXPECT_NEAR(after.sd, 0.8, 0.2) << sigma;
    EXPECT_LT(std::abs(after.mean), 0.15) << sigma;  // a girth 1 mm at most off
  }
}

TEST(SurfaceDenoise, LeavesAScanAtTheTargetAlone) {
  const std::vector<sf::Vec3> points = noisySphere(0.7);
  const sf::PointGrid grid(points, 8.f);
  const std::vector<sf::Vec3> moved = sf::bringNoiseTo(points, grid, 8.f, 0.7, {});
  ASSERT_EQ(moved.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) ASSERT_EQ(moved[i], points[i]);
}

// A cloud of hundreds of neighbours per point (the sphere sampled four times
// over, 240 within the radius): each fit uses a thinned share of them, so its
// cost stays that of a normal scan, and the noise still comes down to the
// target with the surface in place.
TEST(SurfaceDenoise, AVeryDenseCloudIsBroughtToTheTargetToo) {
  std::vector<sf::Vec3> points;
  for (int copy = 0; copy < 4; ++copy) {
    std::vector<sf::Vec3> one = noisySphere(1.2);
    std::mt19937 rng(copy);
    std::uniform_real_distribution<float> shift(-1.f, 1.f);
    for (sf::Vec3& p : one) points.push_back(p + sf::Vec3(shift(rng), shift(rng), shift(rng)) * 0.5f);
  }
  const sf::PointGrid grid(points, 8.f);
  const double estimated = sf::estimateNoise(points, grid, 8.f);
  const std::vector<sf::Vec3> moved = sf::bringNoiseTo(points, grid, 8.f, estimated, {});
  const RadialError before = radialError(points), after = radialError(moved);
  std::printf("%zu points: estimated %.2f, radial sd %.2f -> %.2f mm, mean %+.2f -> %+.2f mm\n", points.size(),
              estimated, before.sd, after.sd, before.mean, after.mean);
  EXPECT_NEAR(after.sd, 0.8, 0.2);
  EXPECT_LT(std::abs(after.mean), 0.15);
}
