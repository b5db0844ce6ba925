#pragma once
// Step 4 (METHOD.md): cut every body part into slabs of points, `step` mm apart
// along the part's slicing axis. Works in the body frame.
#include "core/ContourStack.h"
#include "core/Landmarks.h"
#include "core/PartLabels.h"
#include <vector>

namespace sf {

// How arms are cut. Vertical: horizontal slabs as in the paper (oblique cuts in
// A-pose). LimbAxis: slabs normal to the arm's own axis (PCA, shoulder -> hand).
enum class ArmSlicing { Vertical, LimbAxis };

struct SliceOptions {
  float step = 2.f;                          // mm between slab levels
  // mm either side of a level; 0 = step / 2 (each point in one slab). Scans are
  // sparse (~1-3 points per 5-degree sector of a limb slab): 2 mm (a 4 mm window,
  // slabs overlap) halves the rays without data (docs/rings.md).
  float gatherHalfWidth = 2.f;
  ArmSlicing armSlicing = ArmSlicing::LimbAxis;
  // Labels follow skin weights, so a leg reaches above the crotch on the hip and
  // an arm over the shoulder: slabs there are crescents, not cross-sections.
  // When set (and landmarks are valid), points past a junction plane are sliced
  // with the part on the other side: leg points above the crotch level and arm
  // points proximal of the plane through the armpit (normal to the arm axis)
  // with the torso; torso points below the crotch level with the leg on their
  // side (x of the crotch splits left and right). Head points below the neck
  // level go to the torso.
  bool reassignAtJunctions = true;
};

// Slabs per part. Trunk, head and legs use +Z (bottom first); arms use an axis
// pointing from the shoulder to the hand (-Z when Vertical), proximal first.
// Non-finite points are in no slab. Throws BadInput when labels and points
// disagree in size, a label is not 0..5 or a part spans more than 2e5 steps;
// BadUsage for a step that is not positive or a negative gather width.
ContourStack slice(const std::vector<Vec3>& pts, const PartLabels& labels,
                   const Landmarks& landmarks, const SliceOptions& options = {});

// The unit axis an arm is sliced along (exposed for tests and the GUI).
Vec3 armAxis(const std::vector<Vec3>& pts, const std::vector<int32_t>& armPoints,
             const Vec3& armpit, ArmSlicing mode);

}  // namespace sf
