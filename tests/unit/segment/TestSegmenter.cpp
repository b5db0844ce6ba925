#include "core/Error.h"
#include "landmarks/LandmarkDetector.h"
#include "phantom/PhantomScan.h"
#include "phantom/PopulationSampler.h"
#include "segment/ArmGaps.h"
#include "segment/Segmenter.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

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

// A heavy torso beside close arms: below the armpits the gap narrows to about
// 7 mm (the demo's phantom07).
static const sf::PhantomScan& closeArmsScan() {
  static const sf::PhantomScan scan = [] {
    const std::vector<sf::PhantomSizes> population = sf::samplePopulation(8, 2009);
    sf::ScanOptions o;
    o.seed = 7;
    return sf::makePhantomScan(population[6], o);
  }();
  return scan;
}

// The arm's inner side is arm beside the narrow gap, not torso: on the torso
// it widens the bust by 12 mm.
TEST(Segmenter, NarrowArmGapKeepsTheArmOffTheTorso) {
  const sf::PhantomScan& s = closeArmsScan();
  const sf::Landmarks lm = sf::detectLandmarks(s.truth.bodyPoints, 1670);
  const sf::PartLabels labels = sf::segmentBody(s.truth.bodyPoints, lm);
  const double armpitZ = s.truth.landmarksBody.leftArmpit.position.z();
  size_t armPoints = 0, armOnTorso = 0, torsoPoints = 0, torsoOnArm = 0;
  for (size_t i = 0; i < labels.labels.size(); ++i) {
    const double z = s.truth.bodyPoints[i].z();
    if (z > armpitZ - 20 || z < armpitZ - 150) continue;  // the chest beside the arms
    const auto truth = sf::Part(s.truth.labels.labels[i]), found = sf::Part(labels.labels[i]);
    const bool truthArm = truth == sf::Part::LeftArm || truth == sf::Part::RightArm;
    const bool foundArm = found == sf::Part::LeftArm || found == sf::Part::RightArm;
    if (truthArm) ++armPoints, armOnTorso += found == sf::Part::Torso;
    if (truth == sf::Part::Torso) ++torsoPoints, torsoOnArm += foundArm;
  }
  std::printf("chest beside the arms: %zu of %zu arm points on the torso, %zu of %zu torso points on an arm\n",
              armOnTorso, armPoints, torsoOnArm, torsoPoints);
  ASSERT_GT(armPoints, 1000u);
  // The border planes alone left 52 (0.8 %) there.
  EXPECT_LE(double(armOnTorso), 0.002 * double(armPoints));
  EXPECT_LE(double(torsoOnArm), 0.002 * double(torsoPoints));
}

// segmentBody cuts the points outside ArmGaps::band before the gaps are
// found: no gap may be open there, while gaps are open inside it. (Below the
// crotch the constructor also states it; above the armpits it is the tracks'
// own start that keeps them closed.)
TEST(ArmGaps, NoGapIsOpenOutsideTheBand) {
  const sf::PhantomScan& s = closeArmsScan();
  const sf::Landmarks lm = sf::detectLandmarks(s.truth.bodyPoints, 1670);
  const sf::ArmGaps gaps(s.truth.bodyPoints, lm);
  const sf::ArmGaps::Band band = sf::ArmGaps::band(lm);
  size_t openInside = 0, openOutside = 0;
  for (double z = band.low - 200; z < band.high + 200; z += 0.05)
    for (int side : {+1, -1}) {
      const bool open = !std::isnan(gaps.centreAt(side, z));
      (band.contains(z) ? openInside : openOutside) += open;
    }
  EXPECT_GT(openInside, 1000u);  // gaps over most of the armpit-crotch span on both sides
  EXPECT_EQ(openOutside, 0u);
  EXPECT_TRUE(std::isnan(sf::ArmGaps().centreAt(+1, band.low + 10)));  // none: closed everywhere
}
