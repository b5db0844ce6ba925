#include "clean/SurfaceDenoise.h"
#include "clean/NoiseEstimate.h"
#include "core/ParallelFor.h"
#include <Eigen/Dense>
#include <cmath>
#include <algorithm>
#include <optional>

namespace sf {
namespace {

// The surface under a point as heights over its plane: h = quadratic(u, v)
// in the plane's frame, so curved places (the crotch's vault, an arm's
// roundness) are followed as well as flat ones.
struct SurfacePatch {
  double offset = 0;  // the point's height over the fitted surface
  double rms = 0;     // the neighbours' spread about it
};

std::optional<SurfacePatch> fitPatch(const std::vector<Vec3>& points, const PointGrid& grid,
                                     uint32_t i, float radiusMm, const std::vector<uint8_t>& mask,
                                     const SurfacePlane& surface, NearCells& last) {
  const SurfacePlane* plane = &surface;
  const Vec3d p = points[i].cast<double>();
  const Vec3d foot = p - plane->distance(points[i]) * plane->normal;
  const Vec3d u = plane->normal.unitOrthogonal(), v = plane->normal.cross(u);
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
  auto basis = [&](const Vec3d& q) {
    const Vec3d d = q - foot;
    const double a = d.dot(u), b = d.dot(v);
    return Eigen::Matrix<double, 6, 1>(1.0, a, b, a * a, a * b, b * b);
  };
  std::vector<uint32_t> near = grid.within(foot.cast<float>(), radiusMm, mask, last);
  // Six coefficients need a few dozen neighbours, not thousands (a mesh's
  // repeated vertices, a dense patch): an even subset bounds the cost.
  constexpr size_t kMaxNeighbours = 96;
  if (near.size() > kMaxNeighbours) {
    const size_t stride = (near.size() + kMaxNeighbours - 1) / kMaxNeighbours;
    size_t k = 0;
    for (size_t j = 0; j < near.size(); j += stride) near[k++] = near[j];
    near.resize(k);
  }
  size_t n = 0;
  for (uint32_t j : near) {
    if (j == i) continue;
    const Vec3d q = points[j].cast<double>();
    const Eigen::Matrix<double, 6, 1> x = basis(q);
    ata.noalias() += x * x.transpose();
    atb.noalias() += x * plane->normal.dot(q - foot);
    ++n;
  }
  if (n < 12) return std::nullopt;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(ata);
  if (solver.info() != Eigen::Success) return std::nullopt;
  const Eigen::Matrix<double, 6, 1> c = solver.solve(atb);
  double sum = 0;
  for (uint32_t j : near) {
    if (j == i) continue;
    const Vec3d q = points[j].cast<double>();
    const double r = plane->normal.dot(q - foot) - basis(q).dot(c);
    sum += r * r;
  }
  // The point sits over the foot (u = v = 0): the surface's height there is c[0].
  return SurfacePatch{plane->normal.dot(p - foot) - c[0], std::sqrt(sum / double(n))};
}

// Neighbours a fit needs (a denser cloud is thinned to about this many).
constexpr size_t kEnoughNeighbours = 64;

// The mean number of neighbours within radiusMm of an evenly spread sample
// of the grid's points (mask points only, when given).
double meanNeighbours(const std::vector<Vec3>& points, const PointGrid& grid, float radiusMm,
                      const std::vector<uint8_t>& mask) {
  constexpr size_t kSamples = 500;
  const size_t step = std::max<size_t>(1, points.size() / kSamples);
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < points.size(); i += step)
    if (grid.cellOf(i) >= 0 && (mask.empty() || mask[i])) {
      sum += double(grid.within(points[i], radiusMm, mask).size());
      ++n;
    }
  return n ? sum / double(n) : 0.0;
}

// Every stride-th point of each cell (in the cell's order, so the thinning is
// even in space whatever the points' order), of the mask's points.
std::vector<uint32_t> thinned(const PointGrid& grid, const std::vector<uint8_t>& mask, size_t stride) {
  std::vector<uint32_t> out;
  for (size_t c = 0; c < grid.cellCount(); ++c) {
    size_t k = 0;
    for (const uint32_t* p = grid.cellBegin(c); p != grid.cellEnd(c); ++p)
      if (mask.empty() || mask[*p])
        if (k++ % stride == 0) out.push_back(*p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<Vec3> bringNoiseTo(const std::vector<Vec3>& points, const PointGrid& grid, float radiusMm,
                               double noiseMm, const std::vector<uint8_t>& mask,
                               const DenoiseOptions& options) {
  std::vector<Vec3> out = points;
  if (!(options.targetNoiseMm > 0) || !(noiseMm > options.targetNoiseMm)) return out;
  // Offset d = noise (the patch takes the shape out); keeping target / sigma
  // of it leaves noise of the target's size.
  const double keep = options.targetNoiseMm / noiseMm;
  const double maxSpread = options.maxPlaneSpreadSigmas * noiseMm;
  // The fits need a few dozen neighbours. On a very dense cloud (the radius
  // clamps at 4 mm, and hundreds of points lie within it) each query would
  // scan and fit them all: every stride-th point stands for the others, so a
  // point's cost is bounded (a 5M-point cloud of 1 mm jitter took 153 s).
  // Scans of up to twice that many neighbours (the public and the dense bench
  // scans have 17-45) keep every point.
  const size_t stride = size_t(meanNeighbours(points, grid, radiusMm, mask) / double(kEnoughNeighbours));
  std::optional<PointGrid> thin;
  if (stride > 1) thin.emplace(points, grid.cellSize(), thinned(grid, mask, stride));
  const PointGrid& near = thin ? *thin : grid;
  // Every point's patch is fitted to the unmoved points (out is written, points read).
  auto bring = [&](uint32_t i, NearCells& last) {
    if (!mask.empty() && !mask[i]) return;
    const auto plane = surfacePlaneAt(points, near, i, radiusMm, mask, last);
    if (!plane) return;
    const auto patch = fitPatch(points, near, i, radiusMm, mask, *plane, last);
    if (!patch || patch->rms > maxSpread) return;
    out[i] = (points[i].cast<double>() - (1.0 - keep) * patch->offset * plane->normal).cast<float>();
  };
  // Cell by cell (the points not in the grid are not finite, and stay): the
  // queries of neighbouring points read the same memory. Ranges of cells run
  // side by side; each point is written once, by its own cell's range.
  parallelRanges(grid.cellCount(), 64, [&](size_t, size_t first, size_t end) {
    NearCells last;  // a point's three queries, and its cell's next point's, mostly share their cell
    for (size_t c = first; c < end; ++c)
      for (const uint32_t* p = grid.cellBegin(c); p != grid.cellEnd(c); ++p) bring(*p, last);
  });
  return out;
}

}  // namespace sf
