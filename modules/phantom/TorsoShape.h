#pragma once
// The trunk as a stack of horizontal superellipse cross-sections (half width,
// front and back depth and exponent interpolated between control levels), with
// two breasts pushed forward and two buttocks pushed backward.
#include "phantom/PchipCurve.h"
#include "phantom/Solid.h"

namespace sf {

struct TorsoControl {
  double z, halfWidth, front, back, exponent;
};

// A symmetric pair of bumps at x = +-xOffset displacing the front (or back).
struct BumpPair {
  double xOffset = 0, halfWidth = 1, depth = 0;
  double zPeak = 0, reachBelow = 1, reachAbove = 1;
  bool front = true;        // breasts push -Y, buttocks +Y
  bool roundBelow = false;  // breast: full lower pole ending at a fold
};

class TorsoShape : public Solid {
public:
  TorsoShape(std::vector<TorsoControl> controls, BumpPair breasts, BumpPair buttocks,
             std::vector<double> extraLevels, double step, int raysPerRing);

  double bottom() const { return controls_.front().z; }
  double top() const { return controls_.back().z; }
  const std::vector<TorsoControl>& controls() const { return controls_; }

  Vec3d surfacePoint(double theta, double z) const;
  Ring3 ring(double z, int rays) const;
  double girth(double z) const;  // convex-hull perimeter of the analytic section

  bool contains(const Vec3d& p, double margin) const override;  // bumps ignored
  SolidSurface surface() const override;

private:
  double baseRadius(double theta, double z) const;
  double bumpOffset(const BumpPair& b, double x, double sinTheta, double z) const;

  std::vector<TorsoControl> controls_;
  BumpPair breasts_, buttocks_;
  std::vector<double> extraLevels_;
  double step_;
  int rays_;
  PchipCurve halfWidth_, front_, back_, exponent_;
};

}  // namespace sf
