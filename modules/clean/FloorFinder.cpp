#include "clean/FloorFinder.h"
#include "core/ParallelFor.h"
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

namespace sf {
namespace {

struct Candidate {
  FloorPlane plane;
  size_t inliers = 0;
};

std::vector<uint32_t> usedIndices(const std::vector<Vec3>& pts, const std::vector<uint8_t>& use) {
  std::vector<uint32_t> out;
  out.reserve(pts.size());
  for (size_t i = 0; i < pts.size(); ++i)
    if (use.empty() || use[i]) out.push_back(uint32_t(i));
  return out;
}

struct Principal {
  Vec3d mean;
  Eigen::Matrix3d axes;  // columns by ascending spread
};

Principal principal(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx) {
  Vec3d mean = Vec3d::Zero();
  for (uint32_t i : idx) mean += pts[i].cast<double>();
  mean /= double(idx.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (uint32_t i : idx) {
    const Vec3d d = pts[i].cast<double>() - mean;
    cov.noalias() += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return {mean, eig.eigenvectors()};
}

// Least-squares plane of the points, normal on the side of up.
FloorPlane fitPlane(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx,
                    const Vec3d& up) {
  const Principal p = principal(pts, idx);
  Vec3d n = p.axes.col(0);
  if (n.dot(up) < 0) n = -n;
  return {n, n.dot(p.mean)};
}

std::vector<Vec3d> candidateUps(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx) {
  const Principal p = principal(pts, idx);
  std::vector<Vec3d> ups;
  // The body stands along its longest axis (standsOn), so only that
  // principal axis joins the scanner's.
  for (double s : {1.0, -1.0}) {
    for (int a = 0; a < 3; ++a) ups.push_back(s * Vec3d::Unit(a));
    ups.push_back(s * p.axes.col(2));
  }
  return ups;
}

// Points of idx whose height along up lies within [lo, lo + slab], lo a robust minimum.
std::vector<uint32_t> lowestSlab(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx,
                                 const Vec3d& up, double slabMm) {
  std::vector<double> sample;  // every 8th point is plenty for a robust minimum
  for (size_t k = 0; k < idx.size(); k += 8) sample.push_back(up.dot(pts[idx[k]].cast<double>()));
  const size_t q = sample.size() / 2000;
  std::nth_element(sample.begin(), sample.begin() + long(q), sample.end());
  const double top = sample[q] + slabMm;
  std::vector<uint32_t> out;
  for (uint32_t i : idx)
    if (up.dot(pts[i].cast<double>()) <= top) out.push_back(i);
  return out;
}

std::optional<FloorPlane> ransacPlane(const std::vector<Vec3>& pts, std::vector<uint32_t> slab,
                                      const Vec3d& up, const FloorOptions& opt) {
  if (slab.size() < 3) return std::nullopt;
  std::mt19937 rng(12345);
  if (slab.size() > 4000) {  // a fixed, spread subsample keeps RANSAC cheap
    std::vector<uint32_t> sample;
    const double step = double(slab.size()) / 4000.0;
    for (double k = 0; k < double(slab.size()); k += step) sample.push_back(slab[size_t(k)]);
    slab.swap(sample);
  }
  const double cosTilt = std::cos(opt.maxTiltDeg * M_PI / 180.0);
  std::uniform_int_distribution<size_t> pick(0, slab.size() - 1);
  std::optional<FloorPlane> best;
  size_t bestCount = 0;
  for (int it = 0; it < opt.iterations; ++it) {
    const Vec3d a = pts[slab[pick(rng)]].cast<double>(), b = pts[slab[pick(rng)]].cast<double>(),
                c = pts[slab[pick(rng)]].cast<double>();
    Vec3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-6) continue;
    n.normalize();
    if (n.dot(up) < 0) n = -n;
    if (n.dot(up) < cosTilt) continue;
    const double d = n.dot(a);
    size_t count = 0;
    for (uint32_t i : slab) count += std::abs(n.dot(pts[i].cast<double>()) - d) <= opt.toleranceMm;
    if (count > bestCount) {
      bestCount = count;
      best = FloorPlane{n, d};
    }
  }
  return best;
}

std::vector<uint32_t> within(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx,
                             const FloorPlane& plane, double tol) {
  std::vector<uint32_t> out;
  for (uint32_t i : idx)
    if (std::abs(plane.height(pts[i])) <= tol) out.push_back(i);
  return out;
}

// The smaller in-plane standard deviation of the points: a floor is wide both ways.
double smallerSpread(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx,
                     const FloorPlane& plane) {
  const Vec3d u = plane.normal.unitOrthogonal(), v = plane.normal.cross(u);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (uint32_t i : idx) mean += Eigen::Vector2d(u.dot(pts[i].cast<double>()), v.dot(pts[i].cast<double>()));
  mean /= double(idx.size());
  for (uint32_t i : idx) {
    const Eigen::Vector2d d =
        Eigen::Vector2d(u.dot(pts[i].cast<double>()), v.dot(pts[i].cast<double>())) - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov / double(idx.size()));
  return std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
}

double share(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx,
             const FloorPlane& plane, double above) {
  size_t n = 0;
  for (uint32_t i : idx) n += plane.height(pts[i]) >= above;
  return idx.empty() ? 0.0 : double(n) / double(idx.size());
}

// A body standing on the plane is long along its normal: the principal axis
// of the points above it lies within maxTiltDeg of the normal (a flat patch
// of the back or a side has the body lying across it).
bool standsOn(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx,
              const FloorPlane& plane, const FloorOptions& opt) {
  std::vector<uint32_t> above;
  for (uint32_t i : idx)
    if (plane.height(pts[i]) > 3 * opt.toleranceMm) above.push_back(i);
  if (above.size() < 100) return false;
  const Vec3d axis = principal(pts, above).axes.col(2);
  return std::abs(axis.dot(plane.normal)) >= std::cos(opt.maxTiltDeg * M_PI / 180.0);
}

// The plane in the lowest slab along up, refined on all points near it, if it
// passes as a floor: enough points, wide both ways, the rest above it.
std::optional<Candidate> floorAlong(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx,
                                    const Vec3d& up, size_t minPoints, const FloorOptions& opt) {
  const std::vector<uint32_t> slab = lowestSlab(pts, idx, up, opt.slabMm);
  const auto rough = ransacPlane(pts, slab, up, opt);
  if (!rough) return std::nullopt;
  std::vector<uint32_t> in = within(pts, idx, *rough, opt.toleranceMm);
  // The plane must dominate its slab: feet or a shoe top cover a small part of it.
  if (in.size() < minPoints || double(in.size()) < 0.25 * double(slab.size())) return std::nullopt;
  const FloorPlane plane = fitPlane(pts, in, up);
  in = within(pts, idx, plane, opt.toleranceMm);
  if (in.size() < minPoints || smallerSpread(pts, in, plane) < opt.minSpreadMm) return std::nullopt;
  if (share(pts, idx, plane, -opt.toleranceMm) < opt.minShareAbove) return std::nullopt;
  if (!standsOn(pts, idx, plane, opt)) return std::nullopt;
  return Candidate{plane, in.size()};
}

// Robust sigma of the heights of the points near the plane.
double bandSigma(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx,
                 const FloorPlane& plane, double tol) {
  std::vector<double> r;
  for (uint32_t i : idx) {
    const double h = plane.height(pts[i]);
    if (std::abs(h) <= tol) r.push_back(std::abs(h));
  }
  if (r.empty()) return 0.0;
  std::nth_element(r.begin(), r.begin() + long(r.size() / 2), r.end());
  return 1.4826 * r[r.size() / 2];
}

}  // namespace

FloorResult findFloor(const std::vector<Vec3>& pts, const std::vector<uint8_t>& use,
                      const FloorOptions& opt) {
  FloorResult result;
  result.onFloor.assign(pts.size(), 0);
  std::vector<uint32_t> idx = usedIndices(pts, use);
  if (idx.size() < 1000) return result;
  const size_t minPoints = std::max<size_t>(200, size_t(opt.minShare * double(idx.size())));
  // The candidate ups are independent (each RANSAC has its own seed): tried
  // side by side, chosen in their order.
  const std::vector<Vec3d> ups = candidateUps(pts, idx);
  std::vector<std::optional<Candidate>> along(ups.size());
  parallelFor(ups.size(), [&](size_t k) { along[k] = floorAlong(pts, idx, ups[k], minPoints, opt); });
  std::optional<Candidate> best;
  for (const std::optional<Candidate>& c : along)
    if (c && (!best || c->inliers > best->inliers)) best = c;
  if (!best) return result;
  result.planes.push_back(best->plane);
  const double sigma = bandSigma(pts, idx, best->plane, 2 * opt.toleranceMm);
  result.thicknessMm = std::clamp(3.5 * sigma, 1.5, 2 * opt.toleranceMm);
  size_t lastInliers = best->inliers;
  // Platforms: parallel planes above the floor, found on what is left.
  for (int k = 1; k < opt.maxPlanes; ++k) {
    const FloorPlane& top = result.planes.back();
    std::vector<uint32_t> rest;
    for (uint32_t i : idx)
      if (top.height(pts[i]) > result.thicknessMm) rest.push_back(i);
    if (rest.size() < 1000) break;
    FloorOptions platform = opt;
    platform.minSpreadMm = 1.5 * opt.minSpreadMm;  // wider than the two feet on it
    platform.minShareAbove = 0.9;                  // its side wall stands below it
    const auto next = floorAlong(pts, rest, top.normal, minPoints, platform);
    if (!next || next->plane.normal.dot(top.normal) < std::cos(5.0 * M_PI / 180.0)) break;
    const double rise = top.height(Vec3((next->plane.normal * next->plane.offset).cast<float>()));
    if (rise <= 0 || rise > opt.maxPlatformMm) break;
    // A platform is a surface like the floor, not a ring cut through a rim
    // and the feet: it holds a good share of the floor's points.
    if (double(next->inliers) < 0.2 * double(lastInliers)) break;
    lastInliers = next->inliers;
    result.planes.push_back(next->plane);
    idx.swap(rest);
  }
  const FloorPlane& feet = result.planes.back();
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!use.empty() && !use[i]) continue;
    bool floor = feet.height(pts[i]) < -result.thicknessMm;
    for (const FloorPlane& p : result.planes) floor |= std::abs(p.height(pts[i])) <= result.thicknessMm;
    result.onFloor[i] = floor;
  }
  return result;
}

}  // namespace sf
