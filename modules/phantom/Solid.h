#pragma once
// One smooth piece of the phantom: it can say whether a point is inside it
// (to hide the surfaces of other pieces it overlaps) and give its surface as
// rings of points for the mesher.
#include "core/Types.h"
#include <vector>

namespace sf {

using Ring3 = std::vector<Vec3d>;

struct SolidSurface {
  std::vector<Ring3> rings;  // counter-clockwise about the stacking direction
  bool hasStartPole = false, hasEndPole = false;
  Vec3d startPole = Vec3d::Zero(), endPole = Vec3d::Zero();  // else caps close at ring centroids
};

class Solid {
public:
  virtual ~Solid() = default;
  // True when p lies deeper than `margin` mm inside the solid.
  virtual bool contains(const Vec3d& p, double margin) const = 0;
  virtual SolidSurface surface() const = 0;
};

}  // namespace sf
