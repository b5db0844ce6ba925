#pragma once
// Step 2 (METHOD.md): armpits and crotch as the apexes of the gaps in the
// frontal silhouette (OpenCV: closing, outer contour, convexity defects), each
// refined on the raw points (ApexRefinement). Proportions of stature only
// bound where each gap may be. The neck (head/torso border) is placed at a
// fixed share of the armpit-to-vertex distance.
#include "core/Landmarks.h"
#include "landmarks/ApexRefinement.h"
#include <vector>

namespace sf {

struct LandmarkOptions {
  double pixelMm = 2.0;          // raster resolution of the frontal projection
  int closeKernelPx = 5;         // morphological closing (fills sampling holes)
  double minGapDepthMm = 40.0;   // a convexity defect shallower than this is no gap
  double crotchMin = 0.35, crotchMax = 0.60;    // crotch height / stature
  // A hole in the silhouette at most this far above an armpit gap's apex
  // continues the gap through a pinch (the torso bulging towards the arm).
  double maxPinchMm = 20.0;
  double armpitMin = 0.62, armpitMax = 0.85;    // armpit height / stature
  double neckShare = 0.40;       // neck = armpit + share * (stature - armpit)
  double warnBelow = 0.5;        // confidence under which a warning is attached
  // The scanner cannot see into the crotch and armpit vaults. The vertex of a
  // parabola through the vault walls overshoots a flat vault bottom, the lowest
  // visible point undershoots: z blends them. At the armpit the hole also
  // widens the gap top towards the arm, so x blends in the intersection of the
  // wedge sides below it. Weights chosen on the public population
  // (docs/landmarks.md); the vaults differ in shape, hence one blend each.
  ApexBlend crotchBlend{0.25, 0.0};
  ApexBlend armpitBlend{0.5, 0.5, 15.0};
};

// Body-frame points in, body-frame landmarks out. Throws sf::Error (BadInput)
// naming the missing gap ("no crotch gap: legs together?") when one is absent.
Landmarks detectLandmarks(const std::vector<Vec3>& bodyPoints, double stature,
                          const LandmarkOptions& options = {});

// Neck landmark from the armpits and stature (also used after manual edits).
Landmark neckLandmark(const std::vector<Vec3>& bodyPoints, const Landmarks& lm, double stature,
                      double neckShare);

}  // namespace sf
