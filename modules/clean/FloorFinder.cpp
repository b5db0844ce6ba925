#include "clean/FloorFinder.h"
#include "core/LowestValues.h"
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

// The considered points' coordinates, one array per axis: the search runs
// several passes over all of them for each of the 8 candidate ups, and
// contiguous floats read at a third of the cost of gathering pts[i]. The
// arithmetic is in double as before (float -> double is exact), every sum and
// product in the same order, so the planes are the same to the bit.
struct Coords {
  std::vector<float> x, y, z;
  size_t size() const { return x.size(); }
  Vec3d at(size_t k) const { return {double(x[k]), double(y[k]), double(z[k])}; }
  void push(float px, float py, float pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
  }
  void reserve(size_t n) {
    x.reserve(n);
    y.reserve(n);
    z.reserve(n);
  }
};

// h[j] = n . p_k - offset for the points k = first .. first + count - 1, n . p
// as Eigen's dot of a Vec3d evaluates it: (n0 p0 + n1 p1) + n2 p2. The floor
// search's inner loop: compiled for AVX2 too where the CPU has it (without
// FMA, which would round differently), chosen at load time.
__attribute__((target_clones("avx2", "default")))
void heights(const Coords& c, const Vec3d& n, double offset, size_t first, size_t count, double* h) {
  const float *x = c.x.data() + first, *y = c.y.data() + first, *z = c.z.data() + first;
  const double nx = n.x(), ny = n.y(), nz = n.z();
  for (size_t j = 0; j < count; ++j) h[j] = nx * double(x[j]) + ny * double(y[j]) + nz * double(z[j]) - offset;
}

constexpr size_t kChunk = 256;  // heights at a time: they stay in L1

// Calls f(k, h) with h the height of point k over the plane n . p = offset, for every point.
template <class F>
void forEachHeight(const Coords& c, const Vec3d& n, double offset, F&& f) {
  double h[kChunk];
  for (size_t first = 0, size = c.size(); first < size; first += kChunk) {
    const size_t m = std::min(kChunk, size - first);
    heights(c, n, offset, first, m, h);
    for (size_t j = 0; j < m; ++j) f(first + j, h[j]);
  }
}

// The points k whose height passes keep, ascending. Each chunk's kept
// indices are written without branches (a kept point is as likely as not
// next to one that is not), then appended.
template <class Keep>
std::vector<uint32_t> where(const Coords& c, const Vec3d& n, double offset, Keep keep) {
  std::vector<uint32_t> out;
  double h[kChunk];
  uint32_t kept[kChunk];
  for (size_t first = 0, size = c.size(); first < size; first += kChunk) {
    const size_t m = std::min(kChunk, size - first);
    heights(c, n, offset, first, m, h);
    size_t count = 0;
    for (size_t j = 0; j < m; ++j) {
      kept[count] = uint32_t(first + j);
      count += keep(h[j]);
    }
    out.insert(out.end(), kept, kept + count);
  }
  return out;
}

// How many points lie within tol of the plane (RANSAC's count: the same
// heights as above, in one vectorized pass).
__attribute__((target_clones("avx2", "default")))
size_t countNear(const Coords& c, const Vec3d& n, double offset, double tol) {
  const float *x = c.x.data(), *y = c.y.data(), *z = c.z.data();
  const double nx = n.x(), ny = n.y(), nz = n.z();
  int64_t count = 0;
  for (size_t k = 0, size = c.size(); k < size; ++k)
    count += std::abs(nx * double(x[k]) + ny * double(y[k]) + nz * double(z[k]) - offset) <= tol;
  return size_t(count);
}

// Written without branches (every slot, the used ones counted), then cut.
Coords usedCoords(const std::vector<Vec3>& pts, const std::vector<uint8_t>& use) {
  Coords out;
  out.x.resize(pts.size());
  out.y.resize(pts.size());
  out.z.resize(pts.size());
  size_t n = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    out.x[n] = pts[i].x();
    out.y[n] = pts[i].y();
    out.z[n] = pts[i].z();
    n += use.empty() || use[i];
  }
  out.x.resize(n);
  out.y.resize(n);
  out.z.resize(n);
  return out;
}

Coords subset(const Coords& c, const std::vector<uint32_t>& keep) {
  Coords out;
  out.reserve(keep.size());
  for (uint32_t k : keep) out.push(c.x[k], c.y[k], c.z[k]);
  return out;
}

struct Principal {
  Vec3d mean;
  Eigen::Matrix3d axes;  // columns by ascending spread
};

// Of the points k in idx (all when idx is null).
Principal principal(const Coords& c, const std::vector<uint32_t>* idx) {
  const size_t n = idx ? idx->size() : c.size();
  auto at = [&](size_t j) { return c.at(idx ? (*idx)[j] : j); };
  Vec3d mean = Vec3d::Zero();
  for (size_t j = 0; j < n; ++j) mean += at(j);
  mean /= double(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t j = 0; j < n; ++j) {
    const Vec3d d = at(j) - mean;
    cov.noalias() += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return {mean, eig.eigenvectors()};
}

// Least-squares plane of the points, normal on the side of up.
FloorPlane fitPlane(const Coords& c, const std::vector<uint32_t>& idx, const Vec3d& up) {
  const Principal p = principal(c, &idx);
  Vec3d n = p.axes.col(0);
  if (n.dot(up) < 0) n = -n;
  return {n, n.dot(p.mean)};
}

std::vector<Vec3d> candidateUps(const Coords& c) {
  const Principal p = principal(c, nullptr);
  std::vector<Vec3d> ups;
  // The body stands along its longest axis (standsOn), so only that
  // principal axis joins the scanner's.
  for (double s : {1.0, -1.0}) {
    for (int a = 0; a < 3; ++a) ups.push_back(s * Vec3d::Unit(a));
    ups.push_back(s * p.axes.col(2));
  }
  return ups;
}

// The (q + 1)-th smallest value (what nth_element puts at q): the q + 1
// smallest kept in a max-heap, as most values fail one comparison with its
// top (a selection over all values cost more than the slab itself).
double smallest(const std::vector<double>& values, size_t q) {
  LowestValues<double> lowest(q + 1);
  for (double v : values) {
    if (std::isnan(v)) {  // no order: as nth_element leaves it
      std::vector<double> all = values;
      std::nth_element(all.begin(), all.begin() + long(q), all.end());
      return all[q];
    }
    lowest.offer(v);
  }
  return lowest.largest();
}

// Points whose height along up lies within [lo, lo + slab], lo a robust minimum.
std::vector<uint32_t> lowestSlab(const Coords& c, const Vec3d& up, double slabMm) {
  std::vector<double> sample;  // every 8th point is plenty for a robust minimum
  sample.reserve(c.size() / 8 + 1);
  for (size_t k = 0; k < c.size(); k += 8) sample.push_back(up.dot(c.at(k)));
  const double top = smallest(sample, sample.size() / 2000) + slabMm;
  return where(c, up, 0.0, [top](double v) { return v <= top; });
}

std::optional<FloorPlane> ransacPlane(const Coords& c, std::vector<uint32_t> slab, const Vec3d& up,
                                      const FloorOptions& opt) {
  if (slab.size() < 3) return std::nullopt;
  std::mt19937 rng(12345);
  if (slab.size() > 4000) {  // a fixed, spread subsample keeps RANSAC cheap
    std::vector<uint32_t> sample;
    const double step = double(slab.size()) / 4000.0;
    for (double k = 0; k < double(slab.size()); k += step) sample.push_back(slab[size_t(k)]);
    slab.swap(sample);
  }
  const Coords s = subset(c, slab);
  const double cosTilt = std::cos(opt.maxTiltDeg * M_PI / 180.0);
  std::uniform_int_distribution<size_t> pick(0, slab.size() - 1);
  std::optional<FloorPlane> best;
  size_t bestCount = 0;
  const double tol = opt.toleranceMm;
  for (int it = 0; it < opt.iterations; ++it) {
    const Vec3d a = s.at(pick(rng)), b = s.at(pick(rng)), cc = s.at(pick(rng));
    Vec3d n = (b - a).cross(cc - a);
    if (n.norm() < 1e-6) continue;
    n.normalize();
    if (n.dot(up) < 0) n = -n;
    if (n.dot(up) < cosTilt) continue;
    const double d = n.dot(a);
    const size_t count = countNear(s, n, d, tol);
    if (count > bestCount) {
      bestCount = count;
      best = FloorPlane{n, d};
    }
  }
  return best;
}

std::vector<uint32_t> within(const Coords& c, const FloorPlane& plane, double tol) {
  return where(c, plane.normal, plane.offset, [tol](double h) { return std::abs(h) <= tol; });
}

// The smaller in-plane standard deviation of the points: a floor is wide both ways.
double smallerSpread(const Coords& c, const std::vector<uint32_t>& idx, const FloorPlane& plane) {
  const Vec3d u = plane.normal.unitOrthogonal(), v = plane.normal.cross(u);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (uint32_t k : idx) mean += Eigen::Vector2d(u.dot(c.at(k)), v.dot(c.at(k)));
  mean /= double(idx.size());
  for (uint32_t k : idx) {
    const Eigen::Vector2d d = Eigen::Vector2d(u.dot(c.at(k)), v.dot(c.at(k))) - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov / double(idx.size()));
  return std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
}

double share(const Coords& c, const FloorPlane& plane, double above) {
  size_t n = 0;
  forEachHeight(c, plane.normal, plane.offset, [&](size_t, double h) { n += h >= above; });
  return c.size() == 0 ? 0.0 : double(n) / double(c.size());
}

// A body standing on the plane is long along its normal: the principal axis
// of the points above it lies within maxTiltDeg of the normal (a flat patch
// of the back or a side has the body lying across it).
bool standsOn(const Coords& c, const FloorPlane& plane, const FloorOptions& opt) {
  const double over = 3 * opt.toleranceMm;
  const std::vector<uint32_t> above = where(c, plane.normal, plane.offset, [over](double h) { return h > over; });
  if (above.size() < 100) return false;
  const Vec3d axis = principal(c, &above).axes.col(2);
  return std::abs(axis.dot(plane.normal)) >= std::cos(opt.maxTiltDeg * M_PI / 180.0);
}

// The plane in the lowest slab along up, refined on all points near it, if it
// passes as a floor: enough points, wide both ways, the rest above it.
std::optional<Candidate> floorAlong(const Coords& c, const Vec3d& up, size_t minPoints, const FloorOptions& opt) {
  const std::vector<uint32_t> slab = lowestSlab(c, up, opt.slabMm);
  const auto rough = ransacPlane(c, slab, up, opt);
  if (!rough) return std::nullopt;
  // The plane must dominate its slab: feet or a shoe top cover a small part of it.
  // Counted first: most candidate ups fail here, and need no list.
  const double tol = opt.toleranceMm;
  const size_t near = countNear(c, rough->normal, rough->offset, tol);
  if (near < minPoints || double(near) < 0.25 * double(slab.size())) return std::nullopt;
  std::vector<uint32_t> in = within(c, *rough, opt.toleranceMm);
  const FloorPlane plane = fitPlane(c, in, up);
  in = within(c, plane, opt.toleranceMm);
  if (in.size() < minPoints || smallerSpread(c, in, plane) < opt.minSpreadMm) return std::nullopt;
  if (share(c, plane, -opt.toleranceMm) < opt.minShareAbove) return std::nullopt;
  if (!standsOn(c, plane, opt)) return std::nullopt;
  return Candidate{plane, in.size()};
}

// Robust sigma of the heights of the points near the plane.
double bandSigma(const Coords& c, const FloorPlane& plane, double tol) {
  std::vector<double> r;
  forEachHeight(c, plane.normal, plane.offset, [&](size_t, double h) {
    if (std::abs(h) <= tol) r.push_back(std::abs(h));
  });
  if (r.empty()) return 0.0;
  std::nth_element(r.begin(), r.begin() + long(r.size() / 2), r.end());
  return 1.4826 * r[r.size() / 2];
}

}  // namespace

FloorResult findFloor(const std::vector<Vec3>& pts, const std::vector<uint8_t>& use,
                      const FloorOptions& opt) {
  FloorResult result;
  result.onFloor.assign(pts.size(), 0);
  Coords considered = usedCoords(pts, use);
  if (considered.size() < 1000) return result;
  const size_t minPoints = std::max<size_t>(200, size_t(opt.minShare * double(considered.size())));
  // The candidate ups are independent (each RANSAC has its own seed): tried
  // side by side, chosen in their order.
  const std::vector<Vec3d> ups = candidateUps(considered);
  std::vector<std::optional<Candidate>> along(ups.size());
  parallelFor(ups.size(), [&](size_t k) { along[k] = floorAlong(considered, ups[k], minPoints, opt); });
  std::optional<Candidate> best;
  for (const std::optional<Candidate>& c : along)
    if (c && (!best || c->inliers > best->inliers)) best = c;
  if (!best) return result;
  result.planes.push_back(best->plane);
  const double sigma = bandSigma(considered, best->plane, 2 * opt.toleranceMm);
  result.thicknessMm = std::clamp(3.5 * sigma, 1.5, 2 * opt.toleranceMm);
  size_t lastInliers = best->inliers;
  // Platforms: parallel planes above the floor, found on what is left.
  for (int k = 1; k < opt.maxPlanes; ++k) {
    const FloorPlane& top = result.planes.back();
    const double thickness = result.thicknessMm;
    const std::vector<uint32_t> keep =
        where(considered, top.normal, top.offset, [thickness](double h) { return h > thickness; });
    if (keep.size() < 1000) break;
    Coords rest = subset(considered, keep);
    FloorOptions platform = opt;
    platform.minSpreadMm = 1.5 * opt.minSpreadMm;  // wider than the two feet on it
    platform.minShareAbove = 0.9;                  // its side wall stands below it
    const auto next = floorAlong(rest, top.normal, minPoints, platform);
    if (!next || next->plane.normal.dot(top.normal) < std::cos(5.0 * M_PI / 180.0)) break;
    const double rise = top.height(Vec3((next->plane.normal * next->plane.offset).cast<float>()));
    if (rise <= 0 || rise > opt.maxPlatformMm) break;
    // A platform is a surface like the floor, not a ring cut through a rim
    // and the feet: it holds a good share of the floor's points.
    if (double(next->inliers) < 0.2 * double(lastInliers)) break;
    lastInliers = next->inliers;
    result.planes.push_back(next->plane);
    considered = std::move(rest);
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
