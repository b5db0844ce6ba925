#include "align/Align.h"
#include "core/Error.h"
#include "phantom/PhantomScan.h"
#include <gtest/gtest.h>
#include <cmath>
#include <random>

namespace {

sf::PhantomScan phantom(double yawDeg, bool yUp, bool metres) {
  sf::ScanOptions o;
  o.points = 60000;
  o.yawDeg = yawDeg;
  o.yUp = yUp;
  o.metres = metres;
  o.translation = sf::Vec3d(metres ? 0.3 : 300, metres ? -0.2 : -200, metres ? 0.5 : 500);
  o.seed = uint64_t(7 + yawDeg);
  return sf::makePhantomScan(sf::PhantomSizes{}, o);
}

// The scan as the loader would give it: millimetres.
std::vector<sf::Vec3> inMillimetres(const sf::PhantomScan& s) {
  std::vector<sf::Vec3> pts = s.cloud.points;
  if (s.cloud.sourceUnits == sf::Units::Metres)
    for (sf::Vec3& p : pts) p *= 1000.f;
  return pts;
}

template <class Shape>
std::vector<sf::Vec3> cloud(size_t n, Shape shape) {
  std::mt19937 rng(3);
  std::vector<sf::Vec3> pts;
  for (size_t i = 0; i < n; ++i) pts.push_back(shape(rng));
  return pts;
}

}  // namespace

class AlignOnPhantom : public ::testing::TestWithParam<std::tuple<double, bool, bool>> {};

TEST_P(AlignOnPhantom, FindsUpFacingLeftFloorAndStature) {
  const auto [yaw, yUp, metres] = GetParam();
  const sf::PhantomScan s = phantom(yaw, yUp, metres);
  const std::vector<sf::Vec3> pts = inMillimetres(s);
  const sf::BodyFrame frame = sf::alignBody(pts);
  // Every point lands where the truth's own frame puts it, up to a horizontal
  // shift (the body frame's origin is the centroid, the truth's the midline).
  const std::vector<sf::Vec3> body = sf::toBodyFrame(frame, pts);
  Eigen::Vector2f shift = Eigen::Vector2f::Zero();
  for (size_t i = 0; i < body.size(); ++i) shift += (body[i] - s.truth.bodyPoints[i]).head<2>();
  shift /= float(body.size());
  double worst = 0;
  for (size_t i = 0; i < body.size(); i += 97) {
    sf::Vec3 d = body[i] - s.truth.bodyPoints[i];
    d.head<2>() -= shift;
    worst = std::max(worst, double(d.norm()));
  }
  EXPECT_LT(worst, 12.0) << "rotation off: head top moves most";
  // Left armpit at +X, floor at 0, stature within 3 mm.
  EXPECT_GT(frame.toBody(s.truth.landmarksScan.leftArmpit.position * (metres ? 1000.f : 1.f)).x(), 0);
  EXPECT_NEAR(frame.stature, s.truth.measurements.get("stature").value(), 3.0);
}

INSTANTIATE_TEST_SUITE_P(YawUpUnits, AlignOnPhantom,
                         ::testing::Values(std::make_tuple(0.0, false, false),
                                           std::make_tuple(135.0, false, false),
                                           std::make_tuple(-70.0, true, false),
                                           std::make_tuple(200.0, true, true),
                                           std::make_tuple(33.0, false, true)));

TEST(Align, RefusesCloudsThatAreNotStandingHumans) {
  // "-> sf::Vec3": without it the lambda returns an Eigen expression that
  // refers to the dead normalized() temporary (ASan: stack-use-after-scope).
  const auto sphere = cloud(5000, [](std::mt19937& r) -> sf::Vec3 {
    std::normal_distribution<float> n;
    return sf::Vec3(n(r), n(r), n(r)).normalized() * 400.f;
  });
  const auto box = cloud(5000, [](std::mt19937& r) {
    std::uniform_real_distribution<float> u(-1, 1);
    return sf::Vec3(600 * u(r), 500 * u(r), 900 * u(r));
  });
  const auto plane = cloud(5000, [](std::mt19937& r) {
    std::uniform_real_distribution<float> u(-1, 1);
    return sf::Vec3(800 * u(r), 0.f, 900 * u(r));
  });
  for (const auto* pts : {&sphere, &box, &plane}) {
    try {
      sf::alignBody(*pts);
      ADD_FAILURE() << "a non-human cloud was aligned";
    } catch (const sf::Error& e) {
      EXPECT_EQ(e.kind(), sf::ErrorKind::BadInput);
      EXPECT_NE(e.message().find("not"), std::string::npos) << e.message();
    }
  }
  EXPECT_THROW(sf::alignBody(std::vector<sf::Vec3>(10, sf::Vec3::Zero())), sf::Error);
}
