#pragma once
// The frontal gaps between the arms and the torso below the armpits, row by
// row of a fine frontal projection (docs/landmarks.md, "Parts"). The border
// planes through the armpits put an arm's inner side on the torso where the
// torso bulges towards a close arm (a gap of 7 mm below the armpit); the gap
// itself is the border wherever it is open.
#include "core/Landmarks.h"
#include <optional>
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

  // The middle x of the gap beside the torso at height z on the left (side
  // +1) or right (-1), where it is open there.
  std::optional<double> centreAt(int side, double z) const;

private:
  struct Track {
    double topZ = 0;
    std::vector<std::optional<double>> centre;  // by row, from topZ down
  };
  double pixel_;
  Track left_, right_;
};

}  // namespace sf
