// Steps 1-3 on all ground-truth scans: frame, landmarks, parts (issue figures).
#include "GroundTruth.h"
#include "align/Align.h"
#include "landmarks/LandmarkDetector.h"
#include "segment/Segmenter.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace {

struct BodyResult {
  std::string id;
  bool upCorrect = false, leftCorrect = false;
  double crotch = 0, left = 0, right = 0;  // landmark errors, mm
  double partsAgreement = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

BodyResult evaluate(const std::string& id) {
  const sf::test::GroundTruth gt = sf::test::loadGroundTruth(id);
  BodyResult r{id};
  const sf::BodyFrame frame = sf::alignBody(gt.scan.points);
  const std::vector<sf::Vec3> body = sf::toBodyFrame(frame, gt.scan.points);
  // Up: the body frame's Z in scan coordinates must be the true up.
  const sf::Vec3 upInScan = frame.scanToBody.topLeftCorner<3, 3>().row(2).transpose().cast<float>();
  r.upCorrect = upInScan.dot(gt.upInScan) > 0.99f;
  // Left: the true left armpit must be at +X in the body frame.
  r.leftCorrect = frame.toBody(gt.landmarksScanMm.at("armpit_left")).x() > 0 &&
                  frame.toBody(gt.landmarksScanMm.at("armpit_right")).x() < 0;

  const sf::Landmarks lm = sf::detectLandmarks(body, frame.stature);
  auto err = [&](const sf::Landmark& l, const char* name) {
    return double((frame.toScan(l.position) - gt.landmarksScanMm.at(name)).norm());
  };
  if (std::getenv("SF_DEBUG_LANDMARKS")) {
    for (auto [l, name] : {std::pair{&lm.crotch, "crotch"}, {&lm.leftArmpit, "armpit_left"}, {&lm.rightArmpit, "armpit_right"}}) {
      const sf::Vec3 d = l->position - frame.toBody(gt.landmarksScanMm.at(name));
      std::printf("  %s d %.1f %.1f %.1f conf %.2f\n", name, d.x(), d.y(), d.z(), l->confidence);
    }
  }
  r.crotch = err(lm.crotch, "crotch");
  r.left = err(lm.leftArmpit, "armpit_left");
  r.right = err(lm.rightArmpit, "armpit_right");

  const sf::PartLabels labels = sf::segmentBody(body, lm);
  size_t same = 0;
  for (size_t i = 0; i < labels.labels.size(); ++i) same += labels.labels[i] == gt.parts[i];
  r.partsAgreement = double(same) / double(labels.labels.size());
  return r;
}

}  // namespace

TEST(ScanPipelineSteps1to3, FrameLandmarksAndPartsOnThePopulation) {
  const auto ids = sf::test::populationIds();
  ASSERT_EQ(ids.size(), 30u) << "ground-truth population missing at " << sf::test::populationDir();
  std::vector<double> crotch, left, right;
  size_t allPoints = 0, samePoints = 0;
  double worstParts = 1;
  int upOk = 0, leftOk = 0;
  for (const std::string& id : ids) {
    const BodyResult r = evaluate(id);
    std::printf("%s up %d left %d | crotch %5.1f  L %5.1f  R %5.1f mm | parts %.2f%%\n", id.c_str(),
                r.upCorrect, r.leftCorrect, r.crotch, r.left, r.right, 100 * r.partsAgreement);
    upOk += r.upCorrect;
    leftOk += r.leftCorrect;
    crotch.push_back(r.crotch);
    left.push_back(r.left);
    right.push_back(r.right);
    worstParts = std::min(worstParts, r.partsAgreement);
    allPoints += 150000;
    samePoints += size_t(r.partsAgreement * 150000);
  }
  const double overall = double(samePoints) / double(allPoints);
  std::printf("frame: up %d/30, left/right %d/30\n", upOk, leftOk);
  std::printf("landmarks median/max mm: crotch %.1f/%.1f  left %.1f/%.1f  right %.1f/%.1f\n",
              median(crotch), *std::max_element(crotch.begin(), crotch.end()), median(left),
              *std::max_element(left.begin(), left.end()), median(right),
              *std::max_element(right.begin(), right.end()));
  std::printf("parts: %.2f%% overall, worst scan %.2f%%\n", 100 * overall, 100 * worstParts);
  EXPECT_EQ(upOk, 30);
  EXPECT_EQ(leftOk, 30);
  for (const auto* v : {&crotch, &left, &right}) {
    EXPECT_LE(median(*v), 8.0);
    EXPECT_LE(*std::max_element(v->begin(), v->end()), 20.0);
  }
  EXPECT_GE(overall, 0.95);
  EXPECT_GE(worstParts, 0.92);
}
