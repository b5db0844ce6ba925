#include "core/BodyFrame.h"
#include <gtest/gtest.h>

TEST(BodyFrame, ToScanInvertsToBody) {
  sf::BodyFrame f;
  Eigen::Affine3d t = Eigen::Translation3d(10, -20, 30) *
                      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1, 0.3).normalized());
  f.scanToBody = t.matrix();
  const sf::Vec3 p(123.f, -45.f, 1600.f);
  const sf::Vec3 back = f.toScan(f.toBody(p));
  EXPECT_LT((back - p).norm(), 1e-3f);
  EXPECT_GT((f.toBody(p) - p).norm(), 1.f);
}
