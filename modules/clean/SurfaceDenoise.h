#pragma once
// Brings a scan noisier than the reference to the reference's noise
// (docs/cleaning.md). The pipeline's sizes are calibrated on scans of about
// 0.7 mm noise; a noisier scan's hull lies further out (the bust and hip
// girths grow) and its profiles wobble (the hip and crotch levels drift). Each
// point's offset from the plane of the surface under it is noise plus a
// fraction of a mm of shape, so scaling it by target / sigma leaves the
// surface where it is and the noise across it at the target.
#include "clean/PointGrid.h"
#include <vector>

namespace sf {

struct DenoiseOptions {
  // The public scans (0.7 mm of simulated noise) read 0.72-0.78 mm; 0 = never.
  double targetNoiseMm = 0.8;
  // A point whose surface patch (a quadratic over the plane under it, so that
  // vaults and limbs are followed) spreads its neighbours by more than this
  // many sigmas sits between two surfaces (an arm on the torso, the inner
  // thighs): the patch is not its surface, and it stays where it is.
  double maxPlaneSpreadSigmas = 3.0;
};

// The points with mask[i] != 0 moved towards their surface plane (within
// radiusMm, the grid's cell at most) so that the noise across the surface
// drops from noiseMm to options.targetNoiseMm; the others unchanged. Returns
// the points as they are when noiseMm is at or below the target.
std::vector<Vec3> bringNoiseTo(const std::vector<Vec3>& points, const PointGrid& grid, float radiusMm,
                               double noiseMm, const std::vector<uint8_t>& mask,
                               const DenoiseOptions& options = {});

}  // namespace sf
