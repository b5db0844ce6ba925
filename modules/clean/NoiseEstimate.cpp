#include "clean/NoiseEstimate.h"
#include "core/ParallelFor.h"
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace sf {
namespace {

// Every k-th point of the grid (and of the mask), k chosen for about
// `samples` of them, in the order of their cells: neighbouring queries then
// read neighbouring memory (each sample's result is its own, so the order
// changes nothing else).
std::vector<uint32_t> spreadSample(const std::vector<Vec3>& points, const PointGrid& grid,
                                   const std::vector<uint8_t>& mask, size_t samples) {
  const size_t step = std::max<size_t>(1, points.size() / std::max<size_t>(samples, 1));
  std::vector<uint64_t> keyed;
  for (size_t i = 0; i < points.size(); i += step)
    if (grid.cellOf(i) >= 0 && (mask.empty() || mask[i])) keyed.push_back(uint64_t(grid.cellOf(i)) << 32 | i);
  std::sort(keyed.begin(), keyed.end());
  std::vector<uint32_t> out(keyed.size());
  for (size_t k = 0; k < keyed.size(); ++k) out[k] = uint32_t(keyed[k]);
  return out;
}

// f(k, cells) for each sample k (sorted by cell), cells those round its
// cell, in a few contiguous ranges side by side (the sorted samples' locality
// stays within a thread; each range walks the grid's cells once).
template <class F>
void inRanges(const PointGrid& grid, const std::vector<uint32_t>& sample, F&& f) {
  parallelRanges(sample.size(), 8, [&](size_t, size_t first, size_t last) {
    grid.walkCells(last - first, [&](size_t k) { return size_t(grid.cellOf(sample[first + k])); },
                   false, [&](size_t k, size_t, const CellList& cells) { f(first + k, cells); });
  });
}

// The plane through the neighbours' positions (sums in their order).
SurfacePlane fitLocalPlane(const std::vector<Vec3>& near) {
  Vec3d mean = Vec3d::Zero();
  for (const Vec3& p : near) mean += p.cast<double>();
  mean /= double(near.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : near) {
    const Vec3d d = p.cast<double>() - mean;
    cov.noalias() += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return {mean, eig.eigenvectors().col(0), std::sqrt(std::max(0.0, eig.eigenvalues()(0)) / double(near.size())),
          near.size()};
}

// The positions of the mask's points within radius of q but self, in the
// grid's order (taken from the grid's cells: no look-up of each point).
// Each position is written and counted when it qualifies (no branch: about
// half of the cells' points do).
void neighboursOf(const PointGrid& grid, const Vec3& q, uint32_t self, float radius,
                  const std::vector<uint8_t>& mask, NearCells& last, std::vector<Vec3>& near) {
  const CellList& cells = grid.cellsNear(q, last);
  near.resize(grid.pointsIn(cells));
  const float r2 = radius * radius;
  const uint8_t* use = mask.empty() ? nullptr : mask.data();
  size_t n = 0;
  for (uint32_t c : cells) {
    const Vec3* at = grid.cellPositions(c);
    for (const uint32_t *p = grid.cellBegin(c), *end = grid.cellEnd(c); p != end; ++p, ++at) {
      near[n] = *at;
      n += ((*at - q).squaredNorm() <= r2) & (!use || use[*p]) & (*p != self);
    }
  }
  near.resize(n);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

double medianSpacing(const std::vector<Vec3>& points, const PointGrid& grid, size_t samples) {
  const std::vector<uint32_t> sample = spreadSample(points, grid, {}, samples);
  std::vector<float> best(sample.size());
  inRanges(grid, sample, [&](size_t k, const CellList& around) { best[k] = grid.nearestOtherSquared(sample[k], around); });
  std::vector<double> nearest;
  for (float b : best)
    if (std::isfinite(b)) nearest.push_back(std::sqrt(double(b)));
  return median(std::move(nearest));
}

std::optional<SurfacePlane> surfacePlaneAt(const std::vector<Vec3>& points, const PointGrid& grid,
                                           uint32_t i, float radiusMm, const std::vector<uint8_t>& mask) {
  NearCells last;
  return surfacePlaneAt(points, grid, i, radiusMm, mask, last);
}

std::optional<SurfacePlane> surfacePlaneAt(const std::vector<Vec3>& points, const PointGrid& grid,
                                           uint32_t i, float radiusMm, const std::vector<uint8_t>& mask,
                                           NearCells& last) {
  std::vector<Vec3> near;
  near.reserve(128);
  neighboursOf(grid, points[i], i, radiusMm, mask, last, near);
  if (near.size() < 6) return std::nullopt;
  const SurfacePlane first = fitLocalPlane(near);
  const Vec3d p = points[i].cast<double>();
  const Vec3 foot = (p - first.normal * first.normal.dot(p - first.centre)).cast<float>();
  neighboursOf(grid, foot, i, radiusMm, mask, last, near);
  if (near.size() < 6) return std::nullopt;
  return fitLocalPlane(near);
}

double estimateNoise(const std::vector<Vec3>& points, const PointGrid& grid, float radiusMm,
                     const std::vector<uint8_t>& mask, size_t samples) {
  const std::vector<uint32_t> sample = spreadSample(points, grid, mask, samples);
  std::vector<std::optional<std::pair<double, size_t>>> found(sample.size());
  inRanges(grid, sample, [&](size_t k, const CellList& around) {
    NearCells last = grid.nearCellsOf(sample[k], around);
    const auto plane = surfacePlaneAt(points, grid, sample[k], radiusMm, mask, last);
    if (plane) found[k] = std::make_pair(std::abs(plane->distance(points[sample[k]])), plane->neighbours);
  });
  std::vector<double> dist;
  double neighbours = 0;
  for (const auto& f : found)
    if (f) {
      dist.push_back(f->first);
      neighbours += double(f->second);
    }
  if (dist.empty()) return 0.0;
  const double n = neighbours / double(dist.size());
  // median |N(0, s)| = 0.6745 s; the fitted plane adds its own error (~s^2 / n).
  return median(std::move(dist)) / 0.6745 / std::sqrt(1.0 + 1.0 / n);
}

}  // namespace sf
