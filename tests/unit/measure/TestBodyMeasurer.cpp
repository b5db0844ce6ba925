#include "measure/BodyMeasurer.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

using namespace sf;

namespace {

// Bare torso points: only extreme points matter for the bust point.
class TorsoPoints : public BodySections {
public:
  TorsoPoints(const std::vector<Vec3>& p, const std::vector<uint8_t>& parts)
      : BodySections(p, parts) {}
  std::vector<Vec2> section(double) const override { return {}; }
  std::optional<double> frontY(double, double) const override { return std::nullopt; }
};

}  // namespace

// A belly (or lower chest) sloping forwards down to the bottom of the breast
// area is more anterior there than a small breast: the bust point is the
// breast's apex, not the slope clipped by the area.
TEST(BodyMeasurer, BustPointIsTheBreastApexNotASlopeClippedByTheArea) {
  std::vector<Vec3> pts;
  for (int z = 1000; z <= 1100; ++z) pts.emplace_back(-40.f, -100.f - 0.1f * float(1100 - z), float(z));
  for (int z = 1110; z <= 1150; ++z)  // the breast: apex at z = 1130, y = -105
    pts.emplace_back(90.f, -105.f + 0.01f * float((z - 1130) * (z - 1130)), float(z));
  const std::vector<uint8_t> parts(pts.size(), uint8_t(Part::Torso));
  const TorsoPoints body(pts, parts);
  const Vec3 bust = BodyMeasurer(body, MeasureOptions{}).bustPoint(1000.0, 1200.0);
  EXPECT_NEAR(bust.z(), 1130.f, 0.5f);
  EXPECT_NEAR(bust.x(), 90.f, 1e-3f);
}

namespace {

// A back flat to 0.05 mm between z = 800 and 820 with its single (smoothing
// made) maximum at z = 803; sections are that back point and two front points.
double flatBackY(double z) {
  return 100.0 - 0.5 * std::max(0.0, z - 820.0) - 0.5 * std::max(0.0, 800.0 - z) +
         (std::abs(z - 803.0) < 1.0 ? 0.05 : 0.0);
}

class FlatBack : public BodySections {
public:
  FlatBack(const std::vector<Vec3>& p, const std::vector<uint8_t>& parts) : BodySections(p, parts) {}
  std::vector<Vec2> section(double z) const override {
    return {Vec2(0.f, float(flatBackY(z))), Vec2(-60.f, -50.f), Vec2(60.f, -50.f)};
  }
  std::optional<double> frontY(double, double) const override { return -50.0; }
};

}  // namespace

// The definition (plateau 0) takes the single most posterior point; a
// smoothed mesh's flat back is taken at the centre of its plateau instead.
TEST(BodyMeasurer, HipLevelIsTheButtockPointOrTheCentreOfTheBacksPlateau) {
  std::vector<Vec3> pts;
  for (double z = 700; z <= 900; z += 0.25) pts.emplace_back(0.f, float(flatBackY(z)), float(z));
  const std::vector<uint8_t> parts(pts.size(), uint8_t(Part::Torso));
  const FlatBack body(pts, parts);
  MeasureOptions exact;
  EXPECT_NEAR(BodyMeasurer(body, exact).hipLevel(720.0, 880.0), 803.0, 1.0);
  MeasureOptions smoothed;
  smoothed.buttockPlateau = 0.2;
  EXPECT_NEAR(BodyMeasurer(body, smoothed).hipLevel(720.0, 880.0), 810.0, 0.5);
  // A plateau wider than the search range ends at the range.
  EXPECT_NEAR(BodyMeasurer(body, smoothed).hipLevel(810.0, 880.0), 815.0, 0.5);
}
