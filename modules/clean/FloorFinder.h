#pragma once
// Floor and platform planes under the feet (docs/cleaning.md): RANSAC in the
// lowest slab of the cloud along each candidate up (the scanner axes and the
// cloud's principal axes), kept when the plane is wide (not a foot or a patch
// of the back) and has the rest of the cloud above it. A turntable or a step
// on the floor is a second, parallel plane above the first.
#include "core/ScanCleaning.h"
#include <vector>

namespace sf {

struct FloorOptions {
  double slabMm = 100.0;          // height of the lowest slab searched for a plane
  double toleranceMm = 5.0;       // RANSAC inlier distance
  int iterations = 300;           // RANSAC hypotheses per candidate up
  double minSpreadMm = 100.0;     // both in-plane standard deviations of a floor at least this
  double minShare = 0.002;        // a floor holds at least this share of the points (and 200)
  double maxTiltDeg = 30.0;       // plane normal within this of the candidate up
  int maxPlanes = 3;              // floor, platform, step
  double maxPlatformMm = 400.0;   // a platform's top at most this above the floor
  double minShareAbove = 0.97;    // of the other points, at least this share above the plane
};

struct FloorResult {
  std::vector<FloorPlane> planes;   // lowest first; the last one carries the feet
  std::vector<uint8_t> onFloor;     // per point: 1 on a plane or below the top one
  double thicknessMm = 0.0;         // half-thickness of the floor band (from its residuals)
};

// Considers only the points with use[i] != 0 (all when use is empty).
FloorResult findFloor(const std::vector<Vec3>& points, const std::vector<uint8_t>& use,
                      const FloorOptions& options = {});

}  // namespace sf
