#pragma once
// What a phantom body is asked to be: its sizes (mm, METHOD.md definitions) and
// the shape options that do not change any size.
#include <cstdint>
#include <optional>

namespace sf {

struct PhantomSizes {
  double stature = 1650, bust = 900, underbust = 760, waist = 720, hip = 980;
};

struct PhantomShape {
  double armAbductionDeg = 24.0;  // arms from vertical in the frontal plane (A-pose), 10..50
  double legSpreadDeg = 4.0;      // each leg from vertical, outward (-5..15; < 0: converging)
  // The stance: the gap (mm) between the inner edges of the two feet on the
  // floor, 0 (touching) .. 400. When set, the leg spread is solved for it (the
  // legs turn about the top of the thigh, the feet stay flat on the floor) and
  // legSpreadDeg is not used.
  std::optional<double> stanceWidthMm;
  uint64_t seed = 0;              // 0 = the canonical proportions; else small jitter
};

// Throws sf::Error(BadUsage) when the sizes cannot describe one body (e.g. the
// waist, the smallest girth between hip and bust, larger than the underbust).
void validatePhantomSizes(const PhantomSizes& sizes);

}  // namespace sf
