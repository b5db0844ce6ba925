#include "shapefactor/SizeCalibration.h"
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <cmath>

namespace sf::shapefactor {
namespace {

// A known measured-size map of raw input changes d (mm): c + J d + d^T Q_k d.
struct KnownMap {
  Eigen::Vector3d c{1.5, -2.0, 0.3};
  Eigen::Matrix3d j = (Eigen::Matrix3d() << 1.1, 0.2, 0.0, -0.1, 0.9, 0.05, 0.0, 0.1, 1.02).finished();
  Eigen::Matrix3d q[3] = {Eigen::Matrix3d::Identity() * 2e-3, Eigen::Matrix3d::Zero(),
                          (Eigen::Matrix3d() << 0, 1e-3, 0, 1e-3, 0, 0, 0, 0, -5e-4).finished()};
  Eigen::Vector3d operator()(const Eigen::Vector3d& d) const {
    Eigen::Vector3d out = c + j * d;
    for (int k = 0; k < 3; ++k) out(k) += d.dot(q[k] * d);
    return out;
  }
};

SizeCalibration fitKnown(const KnownMap& known, std::vector<double>& jacobian) {
  std::vector<std::vector<double>> raw, measured;
  for (const std::vector<double>& unit : calibrationDesign(3, 20)) {
    const Eigen::Vector3d d = 40.0 * Eigen::Vector3d(unit[0], unit[1], unit[2]);
    const Eigen::Vector3d a = known(d);
    raw.push_back({d(0), d(1), d(2)});
    measured.push_back({a(0), a(1), a(2)});
  }
  return fitSizeCalibration(raw, measured, jacobian);
}

TEST(SizeCalibration, DesignSpreadsOverTheCube) {
  const auto design = calibrationDesign(4, 30);
  ASSERT_EQ(design.size(), 30u);
  for (size_t k = 0; k < 4; ++k) {
    double low = 1, high = -1;
    for (const auto& point : design) low = std::min(low, point[k]), high = std::max(high, point[k]);
    EXPECT_LT(low, -0.8) << k;
    EXPECT_GT(high, 0.8) << k;
  }
}

TEST(SizeCalibration, RecoversAKnownQuadraticMap) {
  const KnownMap known;
  std::vector<double> jacobian;
  const SizeCalibration c = fitKnown(known, jacobian);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(c.offset[size_t(a)], known.c(a), 1e-8);
    for (int b = 0; b < 3; ++b) {
      EXPECT_NEAR(jacobian[size_t(a * 3 + b)], known.j(a, b), 1e-9);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.quadratic[size_t(k * 9 + a * 3 + b)], known.q[k](a, b), 1e-10);
    }
  }
}

// With the factors folded (u = g_ref + J d), achieved(u) is the measured map
// at d, and inputsFor finds the u whose morph measures the target.
TEST(SizeCalibration, InputsForMeetsTheTargetOfTheFoldedModel) {
  const KnownMap known;
  std::vector<double> jacobian;
  const SizeCalibration c = fitKnown(known, jacobian);
  const std::vector<double> gRef{900, 700, 1000};
  const Eigen::Vector3d ref(gRef[0], gRef[1], gRef[2]);
  const std::vector<double> target{930, 690, 1025};
  const std::vector<double> u = c.inputsFor(target, gRef);
  const Eigen::Vector3d d = known.j.inverse() * (Eigen::Vector3d(u[0], u[1], u[2]) - ref);
  const Eigen::Vector3d measured = ref + known(d);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(measured(k), target[size_t(k)], 1e-6);
  EXPECT_NE(u, target);  // the offset and the quadratic moved the inputs
}

TEST(SizeCalibration, EmptyCalibrationKeepsTheRequest) {
  const SizeCalibration none;
  const std::vector<double> target{1, 2, 3};
  EXPECT_EQ(none.inputsFor(target, {0, 0, 0}), target);
}

}  // namespace
}  // namespace sf::shapefactor
