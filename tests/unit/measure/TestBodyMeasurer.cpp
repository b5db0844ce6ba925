#include "measure/BodyMeasurer.h"
#include <gtest/gtest.h>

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
