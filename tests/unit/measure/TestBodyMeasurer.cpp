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

namespace {

// An asymmetric apex as on the buttocks and breasts: y = apexY at z = apexZ,
// falling as a parabola 5.44 times steeper above than below (so the apex
// sits at 0.7 of any run within a tolerance of it), with a 0.6 mm hump of
// noise 15 mm below that is the single extreme.
double asymmetricApex(double z, double apexZ) {
  const double d = z - apexZ;
  const double fall = d > 0 ? 0.01088 * d * d : 0.002 * d * d;
  return -std::min(fall, 50.0) + (std::abs(z - (apexZ - 15.0)) < 1.0 ? 0.6 : 0.0);
}

// Sections: the back point (x = 0) and the breasts' front points (x = +-60)
// follow the apex profile; the extreme points (bust point) are the front's.
class ApexProfiles : public BodySections {
public:
  ApexProfiles(const std::vector<Vec3>& p, const std::vector<uint8_t>& parts) : BodySections(p, parts) {}
  std::vector<Vec2> section(double z) const override {
    const float front = float(-100.0 - asymmetricApex(z, 1150.0));
    return {Vec2(0.f, float(100.0 + asymmetricApex(z, 850.0))), Vec2(-60.f, front), Vec2(60.f, front)};
  }
  std::optional<double> frontY(double, double) const override { return std::nullopt; }
};

}  // namespace

// With noise the single extreme sits on a hump 15 mm below the apex; the run
// within 1.5 mm (hip) or 1 mm (bust) of it, taken at 0.7 of the way up, is at
// the apex within a mm, and the share moves the level along the run.
TEST(BodyMeasurer, LevelsOnAFlatProfileAreAtTheirShareOfThePlateau) {
  std::vector<Vec3> pts;
  for (double z = 1050; z <= 1250; z += 0.25) pts.emplace_back(60.f, float(-100.0 - asymmetricApex(z, 1150.0)), float(z));
  for (double z = 750; z <= 950; z += 0.25) pts.emplace_back(0.f, float(100.0 + asymmetricApex(z, 850.0)), float(z));
  const std::vector<uint8_t> parts(pts.size(), uint8_t(Part::Torso));
  const ApexProfiles body(pts, parts);
  MeasureOptions o;
  o.buttockPlateau = 1.5;
  o.buttockPlateauShare = 0.7;
  o.bustPlateau = 1.0;
  o.bustPlateauShare = 0.7;
  EXPECT_NEAR(BodyMeasurer(body, MeasureOptions{}).hipLevel(760.0, 940.0), 835.0, 1.0);  // the hump
  EXPECT_NEAR(BodyMeasurer(body, o).hipLevel(760.0, 940.0), 850.0, 1.0);
  double low = 0;
  const Vec3 bust = BodyMeasurer(body, o).bustPoint(1060.0, 1240.0, &low);
  EXPECT_NEAR(bust.z(), 1135.f, 1.0f);  // the hump
  EXPECT_NEAR(BodyMeasurer(body, MeasureOptions{}).bustLevel(bust, low, 1240.0), 1135.0, 1.0);
  EXPECT_NEAR(BodyMeasurer(body, o).bustLevel(bust, low, 1240.0), 1150.0, 1.0);
  // Share 0 and 1: the run's ends (1.5 mm below the hump, 1.35 mm below the
  // apex: 26.0 mm below it and 11.1 above).
  o.buttockPlateauShare = 0.0;
  EXPECT_NEAR(BodyMeasurer(body, o).hipLevel(760.0, 940.0), 850.0 - 26.0, 0.5);
  o.buttockPlateauShare = 1.0;
  EXPECT_NEAR(BodyMeasurer(body, o).hipLevel(760.0, 940.0), 850.0 + 11.1, 0.5);
}
