#include "core/Error.h"
#include "landmarks/LandmarkDetector.h"
#include "phantom/PhantomScan.h"
#include "segment/Segmenter.h"
#include <gtest/gtest.h>

TEST(Segmenter, PhantomPartsMatchTheTruth) {
  sf::ScanOptions o;
  o.seed = 5;
  const sf::PhantomScan s = sf::makePhantomScan(sf::PhantomSizes{}, o);
  const sf::Landmarks lm = sf::detectLandmarks(s.truth.bodyPoints, 1650);
  const sf::PartLabels labels = sf::segmentBody(s.truth.bodyPoints, lm);
  ASSERT_EQ(labels.labels.size(), s.truth.labels.labels.size());
  std::array<size_t, sf::kPartCount> same{}, total{};
  for (size_t i = 0; i < labels.labels.size(); ++i) {
    const uint8_t t = s.truth.labels.labels[i];
    ++total[t];
    same[t] += labels.labels[i] == t;
  }
  for (int p = 0; p < sf::kPartCount; ++p) {
    ASSERT_GT(total[size_t(p)], 0u);
    EXPECT_GT(double(same[size_t(p)]) / double(total[size_t(p)]), 0.85) << sf::kPartNames[size_t(p)];
  }
  // The hands are arms, the feet legs, whatever the plane slopes.
  size_t lowestLeft = 0;
  for (size_t i = 0; i < s.truth.bodyPoints.size(); ++i)
    if (s.truth.bodyPoints[i].x() > s.truth.bodyPoints[lowestLeft].x()) lowestLeft = i;
  EXPECT_EQ(labels.labels[lowestLeft], uint8_t(sf::Part::LeftArm)) << "the outermost left point";
}

TEST(Segmenter, NeedsLandmarks) {
  EXPECT_THROW(sf::segmentBody({sf::Vec3::Zero()}, sf::Landmarks{}), sf::Error);
}

TEST(Segmenter, RefusesLandmarksThatLeaveAPartEmpty) {
  sf::ScanOptions o;
  o.points = 40000;
  const sf::PhantomScan s = sf::makePhantomScan(sf::PhantomSizes{}, o);
  sf::Landmarks lm = s.truth.landmarksBody;
  lm.valid = true;
  // An armpit placed beyond the hand: nothing is left of that arm.
  lm.leftArmpit.position.x() += 900.f;
  try {
    sf::segmentBody(s.truth.bodyPoints, lm);
    FAIL() << "an empty left arm was accepted";
  } catch (const sf::Error& e) {
    EXPECT_EQ(e.kind(), sf::ErrorKind::BadInput);
    EXPECT_NE(e.message().find("left_arm has only"), std::string::npos) << e.message();
  }
}
