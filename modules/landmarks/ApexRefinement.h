#pragma once
// Sub-pixel 3D position of a gap apex (crotch or armpit) from the raw points
// around a 2D apex found on the silhouette. The silhouette's closing and the
// scanner's hole in the vault both move the 2D apex; the points do better:
//  x: centre of the columns whose lowest point above the gap is highest;
//  z, y: vertex of a parabola fitted to the visible front and back walls of
//        the vault in the sagittal section (the vault bottom itself is hidden),
//        blended with the lowest visible point;
//  armpits only: x also from the intersection of lines fitted to the two
//        sides of the wedge below the vault, which the hole does not bias.
#include "core/Types.h"
#include <vector>

namespace sf {

struct ApexEstimate {
  Vec3 position = Vec3::Zero();
  bool vaultFitted = false;  // the sagittal parabola could be fitted
  bool wedgeFitted = false;  // the wedge-side lines could be fitted (armpits)
  int support = 0;           // points in the sagittal strip
};

// How the estimates are blended for one kind of gap.
struct ApexBlend {
  double vaultWeight = 0.5;  // z: share of the vault vertex against the lowest visible point
  double wedgeWeight = 0.0;  // x: share of the wedge-line intersection (0 = not used)
  // When the walls' vertex lies more than this below the lowest visible point
  // (a vault hidden deep, e.g. arms close to the body), z follows the vertex
  // beyond it one to one (0 = never; docs/landmarks.md, "Stances").
  double deepVaultMm = 0.0;
};

ApexEstimate refineApex(const std::vector<Vec3>& bodyPoints, double x2d, double z2d,
                        const ApexBlend& blend);

}  // namespace sf
