#pragma once
// Step 3 (METHOD.md): one of six parts per point, cut at the landmarks.
// Far from the borders the frontal silhouette decides (the arm and leg gaps
// separate the parts); near a border a cut plane through the landmark does,
// shaped like the anatomical border (docs/landmarks.md, "Parts"):
//   arm/torso: through the armpit, rising inwards over the shoulder;
//   leg/torso: through the crotch, rising laterally along the groin crease
//              and higher at the front than at the back;
//   head/torso: around the base of the neck, lower at the front.
#include "core/Landmarks.h"
#include "core/PartLabels.h"
#include <vector>

namespace sf {

struct SegmentOptions {
  // Arm border: s*(x - ax) = armInward * (z - az) + armBackward * (y - ay) + armOffset.
  double armInward = -0.15, armBackward = 0.15, armOffsetMm = 8.0;
  // Leg border: z = cz + legLateral * |x - cx| + legForward * (y - cy).
  double legLateral = 0.58, legForward = -0.18;
  // Head border: z = neck z + neckForward * (y - neck y).
  double neckForward = 0.25;
  // Fewer points than this in any part: refused (not a six-part body).
  size_t minPartPoints = 200;
};

PartLabels segmentBody(const std::vector<Vec3>& bodyPoints, const Landmarks& landmarks,
                       const SegmentOptions& options = {});

}  // namespace sf
