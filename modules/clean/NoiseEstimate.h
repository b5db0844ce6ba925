#pragma once
// Sampling and noise of a scan from its own points (docs/cleaning.md).
#include "clean/PointGrid.h"
#include <optional>

namespace sf {

// The plane of the surface under point i: fitted to its neighbours within
// radiusMm round the point's foot on a first fit (neighbours round the noisy
// point itself lean towards its side); the point itself left out. rms is the
// neighbours' spread about the plane (noise plus what the plane cannot
// follow: curvature, a second surface). Nothing with fewer than 6 neighbours.
struct SurfacePlane {
  Vec3d centre, normal;
  double rms = 0;
  size_t neighbours = 0;
  double distance(const Vec3& p) const { return normal.dot(p.cast<double>() - centre); }
};
std::optional<SurfacePlane> surfacePlaneAt(const std::vector<Vec3>& points, const PointGrid& grid,
                                           uint32_t i, float radiusMm,
                                           const std::vector<uint8_t>& mask = {});
// The same, its queries' cells kept in (and taken from) last.
std::optional<SurfacePlane> surfacePlaneAt(const std::vector<Vec3>& points, const PointGrid& grid,
                                           uint32_t i, float radiusMm, const std::vector<uint8_t>& mask,
                                           NearCells& last);

// Median distance from a point to its nearest neighbour, over an evenly
// spread sample of the grid's points; 0 when no sampled point has a
// neighbour within one cell.
double medianSpacing(const std::vector<Vec3>& points, const PointGrid& grid, size_t samples = 3000);

// Scanner noise (sigma, mm): for an evenly spread sample of the grid's
// points, the distance of the point to the plane fitted to its neighbours
// within radiusMm (<= the grid's cell; the point itself left out); sigma is
// the robust spread of those distances, corrected for the plane's own error.
// Only points with mask[i] != 0 count (all when empty).
double estimateNoise(const std::vector<Vec3>& points, const PointGrid& grid, float radiusMm,
                     const std::vector<uint8_t>& mask = {}, size_t samples = 4000);

}  // namespace sf
