#pragma once
// The frontal gaps between the arms and the torso below the armpits, row by
// row of a fine frontal projection (docs/landmarks.md, "Parts"). The border
// planes through the armpits put an arm's inner side on the torso where the
// torso bulges towards a close arm (a gap of 7 mm below the armpit); the gap
// itself is the border wherever it is open.
#include "core/Landmarks.h"
#include <limits>
#include <vector>

namespace sf {

struct ArmGapOptions {
  double pixelMm = 1.0;
  // Closing by a narrow, tall rectangle: fills the sparse samples up and down
  // while gaps wider than kernelWidthPx pixels stay open.
  int kernelWidthPx = 3, kernelHeightPx = 9;
  // Background regions smaller than this are sampling holes, not gaps, mm^2.
  double minGapAreaMm2 = 60.0;
  // How far either side of the row above's gap the next row's is looked for, mm.
  double windowMm = 30.0;
  // The gap must open within this below the armpit, or it is not followed, mm.
  double startWithinMm = 20.0;
  // Armpits found with less confidence than this are left to the planes.
  double minArmpitConfidence = 0.5;
};

class ArmGaps {
public:
  // The gaps below both armpits, down to the crotch's height.
  ArmGaps(const std::vector<Vec3>& bodyPoints, const Landmarks& landmarks,
          const ArmGapOptions& options = {});
  // No gap open anywhere (centreAt is NaN at every height).
  ArmGaps() = default;

  // Heights outside which no gap is open, known before the gaps are found:
  // from a little below the crotch (the rows end one or two pixels under it)
  // to the higher armpit. The points outside can be cut without them.
  struct Band {
    double low, high;
    bool contains(double z) const { return z >= low && z < high; }
  };
  static Band band(const Landmarks& landmarks, const ArmGapOptions& options = {});

  // The middle x of the gap beside the torso at height z on the left (side
  // +1) or right (-1); NaN where it is closed there. Inline and without
  // std::optional: asked twice for every point of the scan, and an optional's
  // flag byte read back with its value stalled the store forwarding.
  double centreAt(int side, double z) const {
    const Track& track = side > 0 ? left_ : right_;
    // Most points lie outside the rows: one compare, not the division.
    if (!(z < track.topZ) || !(z > track.belowRows)) return kClosed;
    const size_t row = size_t((track.topZ - z) / pixel_);
    return row < track.centre.size() ? track.centre[row] : kClosed;
  }
  static constexpr double kClosed = std::numeric_limits<double>::quiet_NaN();

private:
  struct Track {
    double topZ = 0;
    std::vector<double> centre;  // by row, from topZ down; kClosed where closed
    double belowRows = 0;  // a little below the last row: no row for z under it
  };
  double pixel_ = 1.0;
  Track left_, right_;
};

}  // namespace sf
