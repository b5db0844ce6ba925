#pragma once
// Radius-grid repairs shared by resample: outlier rejection, filling rays with no
// data (across angle and from neighbouring rings) and light smoothing. A grid is
// rings x rays radii with NaN for "no data".
#include <cstdint>
#include <vector>

namespace sf {

struct RadiusGrid {
  int rays = 0;
  std::vector<float> levels;              // one per ring, mm
  std::vector<std::vector<float>> r;      // [ring][ray], NaN = missing

  int rings() const { return int(r.size()); }
};

// Marks radii far from the median of their angular neighbours as missing;
// returns the count per ring.
std::vector<int> rejectOutliers(RadiusGrid& grid, float thresholdMm);

// Fills every missing radius; `filled[ring][ray]` becomes 1 where it did.
void fillMissing(RadiusGrid& grid, int searchRings, std::vector<std::vector<uint8_t>>& filled);

// [1 2 1] passes across rings (end rings kept) and, when acrossAngle, across
// angle (circular).
void smoothRadii(RadiusGrid& grid, int iterations, bool acrossAngle = true);

}  // namespace sf
