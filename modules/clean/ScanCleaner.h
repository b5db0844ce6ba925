#pragma once
// Removes what a body scanner captures besides the body (docs/cleaning.md):
// 1. stray points: fewer than minNeighbours other points within the
//    neighbour radius (4 x the scan's point spacing unless set);
// 2. floor and platforms under the feet (FloorFinder), and every point
//    below the plane the feet stand on;
// 3. other objects: the remaining points fall into connected components
//    (grid cells of the neighbour radius, 26-connected); the body is the
//    largest one of human size. Components lying within platformHeightMm of
//    the floor (a turntable's rim or side) count as floor, tiny ones as
//    stray points, the others as objects.
// Also measures the point spacing and the noise of the body's points, and
// brings a noisier body to the reference noise (SurfaceDenoise).
#include "clean/FloorFinder.h"
#include "clean/PoleFinder.h"
#include "clean/SurfaceDenoise.h"
#include "core/ScanCleaning.h"
#include <vector>

namespace sf {

struct CleanOptions {
  bool removeFloor = true;
  double neighbourRadiusMm = 0.0;   // 0 = 4 x median point spacing (clamped to 4..40 mm)
  int minNeighbours = 3;            // fewer within the radius: a stray point
  double platformHeightMm = 120.0;  // a component this low over the floor is part of it
  int minObjectPoints = 30;         // smaller components are stray points
  // Components of at most maxAttachedPoints points within attachDistanceMm of
  // the body belong to it (sparse vaults), mm.
  double attachDistanceMm = 25.0;
  int maxAttachedPoints = 2000;
  double minBodySizeMm = 900.0;     // a human's bounding-box diagonal, at least
  double maxBodySizeMm = 3000.0;    // ... and at most
  FloorOptions floor;
  PoleOptions pole;                 // columns and poles the body touches
  DenoiseOptions denoise;           // noisier scans: body points brought to the reference noise
};

// Never throws on odd data: when no component is of human size, nothing is
// removed as an object (align then says what the cloud looks like); a
// "floor" that would take most of the points is not taken.
ScanCleaning cleanScan(const std::vector<Vec3>& scanMm, const CleanOptions& options = {});

}  // namespace sf
