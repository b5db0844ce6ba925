#include "clean/PoleFinder.h"
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace sf {
namespace {

// Positions along the candidates' long axis (t) and across it (x, y), mm, of
// a sample of them (the search needs cells occupied, not every point).
struct AxisCoordinates {
  Eigen::Vector3d mean, axis, u, v;
  std::vector<double> t, x, y;
  double tMin = 0, xMin = 0, yMin = 0, tMax = 0, xMax = 0, yMax = 0;
  void at(const Vec3& p, double& pt, double& px, double& py) const {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    pt = d.dot(axis), px = d.dot(u), py = d.dot(v);
  }
};

AxisCoordinates alongLongAxis(const std::vector<Vec3>& points, const std::vector<uint32_t>& candidates,
                              size_t stride) {
  AxisCoordinates c;
  // The sample's positions gathered once (the candidates are scattered over
  // the cloud: three passes of look-ups cost more than the sums).
  std::vector<Vec3> sample;
  sample.reserve(candidates.size() / stride + 1);
  for (size_t k = 0; k < candidates.size(); k += stride) sample.push_back(points[candidates[k]]);
  const size_t n = sample.size();
  c.mean = Eigen::Vector3d::Zero();
  for (const Vec3& p : sample) c.mean += p.cast<double>();
  c.mean /= double(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : sample) {
    const Eigen::Vector3d d = p.cast<double>() - c.mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
  c.axis = eigen.eigenvectors().col(2);
  c.u = c.axis.unitOrthogonal();
  c.v = c.axis.cross(c.u);
  c.t.reserve(n), c.x.reserve(n), c.y.reserve(n);
  for (const Vec3& p : sample) {
    double t, x, y;
    c.at(p, t, x, y);
    c.t.push_back(t), c.x.push_back(x), c.y.push_back(y);
  }
  const auto range = [](const std::vector<double>& values, double& lo, double& hi) {
    const auto [a, b] = std::minmax_element(values.begin(), values.end());
    lo = *a;
    hi = *b;
  };
  range(c.t, c.tMin, c.tMax);
  range(c.x, c.xMin, c.xMax);
  range(c.y, c.yMin, c.yMax);
  return c;
}

// A connected group of occupied cells of one slab narrower than a pole's limit.
struct Section {
  int slab = 0;
  double x = 0, y = 0;  // centre, mm
  double width = 0;     // the larger side of its cell box, mm
};

// Per slab, its thin sections (8-connected groups of occupied cells).
std::vector<Section> thinSections(const AxisCoordinates& c, const PoleOptions& o, int slabs, int nx, int ny) {
  std::vector<uint8_t> occupied(size_t(slabs) * size_t(nx) * size_t(ny), 0);
  for (size_t k = 0; k < c.t.size(); ++k) {
    const int s = int((c.t[k] - c.tMin) / o.slabMm), i = int((c.x[k] - c.xMin) / o.cellMm),
              j = int((c.y[k] - c.yMin) / o.cellMm);
    occupied[(size_t(s) * size_t(nx) + size_t(i)) * size_t(ny) + size_t(j)] = 1;
  }
  std::vector<Section> out;
  std::vector<int> stack;
  for (int s = 0; s < slabs; ++s) {
    uint8_t* cell = occupied.data() + size_t(s) * size_t(nx) * size_t(ny);
    for (int start = 0; start < nx * ny; ++start) {
      if (cell[start] != 1) continue;
      int loI = nx, hiI = -1, loJ = ny, hiJ = -1, count = 0;
      double sumI = 0, sumJ = 0;
      stack.assign(1, start);
      cell[start] = 2;  // visited
      while (!stack.empty()) {
        const int at = stack.back();
        stack.pop_back();
        const int i = at / ny, j = at % ny;
        loI = std::min(loI, i), hiI = std::max(hiI, i), loJ = std::min(loJ, j), hiJ = std::max(hiJ, j);
        sumI += i, sumJ += j, ++count;
        for (int di = -1; di <= 1; ++di)
          for (int dj = -1; dj <= 1; ++dj) {
            const int ni = i + di, nj = j + dj;
            if (ni < 0 || nj < 0 || ni >= nx || nj >= ny || cell[ni * ny + nj] != 1) continue;
            cell[ni * ny + nj] = 2;
            stack.push_back(ni * ny + nj);
          }
      }
      const double width = double(std::max(hiI - loI, hiJ - loJ) + 1) * o.cellMm;
      if (width <= o.maxWidthMm)
        out.push_back({s, c.xMin + (sumI / count + 0.5) * o.cellMm, c.yMin + (sumJ / count + 0.5) * o.cellMm, width});
    }
  }
  return out;  // in slab order
}

// Thin sections linked from slab to slab where their centres stay put.
std::vector<std::vector<Section>> tracks(const std::vector<Section>& sections, const PoleOptions& o) {
  constexpr int kMaxGapSlabs = 6;  // a hand on the column hides its thin section there (0.3 m)
  std::vector<std::vector<Section>> out;
  for (const Section& s : sections) {
    std::vector<Section>* best = nullptr;
    double bestDistance = 0;
    for (std::vector<Section>& track : out) {
      const Section& last = track.back();
      const int gap = s.slab - last.slab;
      if (gap < 1 || gap > kMaxGapSlabs) continue;
      const double distance = std::hypot(s.x - last.x, s.y - last.y);
      if (distance > o.maxDriftMm * gap || (best && distance >= bestDistance)) continue;
      best = &track;
      bestDistance = distance;
    }
    if (best) best->push_back(s);
    else out.push_back({s});
  }
  return out;
}

// x and y of a track's centre as straight lines in the slab index.
struct PoleLine {
  int firstSlab, lastSlab;
  double x0, dx, y0, dy, radius;
};

PoleLine fitLine(const std::vector<Section>& track, const PoleOptions& o) {
  double n = 0, s = 0, ss = 0, sx = 0, sy = 0, sxs = 0, sys = 0;
  std::vector<double> widths;
  for (const Section& c : track) {
    n += 1, s += c.slab, ss += double(c.slab) * c.slab, sx += c.x, sy += c.y;
    sxs += c.x * c.slab, sys += c.y * c.slab;
    widths.push_back(c.width);
  }
  const double det = n * ss - s * s;
  const double dx = det > 0 ? (n * sxs - s * sx) / det : 0, dy = det > 0 ? (n * sys - s * sy) / det : 0;
  // The pole's own width: the median section's (one merged with a hand is wider).
  std::nth_element(widths.begin(), widths.begin() + long(widths.size() / 2), widths.end());
  return {track.front().slab, track.back().slab, (sx - dx * s) / n, dx, (sy - dy * s) / n, dy,
          0.5 * widths[widths.size() / 2] + o.marginMm};
}

}  // namespace

std::vector<uint32_t> polePoints(const std::vector<Vec3>& points, const std::vector<uint32_t>& candidates,
                                 const PoleOptions& o) {
  if (candidates.size() < 100) return {};
  constexpr size_t kSample = 40000;  // about 1 point in 8 of a dense scan: every 20 mm cell still seen
  const AxisCoordinates c = alongLongAxis(points, candidates, std::max<size_t>(1, candidates.size() / kSample));
  const int slabs = int((c.tMax - c.tMin) / o.slabMm) + 1, nx = int((c.xMax - c.xMin) / o.cellMm) + 1,
            ny = int((c.yMax - c.yMin) / o.cellMm) + 1;
  if (double(slabs) * nx * ny > 5e7) return {};  // not a body's size: nothing to follow
  const std::vector<std::vector<Section>> all = tracks(thinSections(c, o, slabs, nx, ny), o);
  std::vector<PoleLine> poles;
  for (const std::vector<Section>& track : all) {
    const int span = track.back().slab - track.front().slab + 1;
    if (span * o.slabMm >= o.minLengthMm && double(track.size()) >= o.minCoverage * span)
      poles.push_back(fitLine(track, o));
  }
  // A thin track on a pole's line is that pole on the other side of where a
  // hand or an arm runs along it for longer than a gap.
  for (PoleLine& p : poles)
    for (const std::vector<Section>& track : all)
      if (std::all_of(track.begin(), track.end(), [&](const Section& s) {
            return std::hypot(s.x - (p.x0 + p.dx * s.slab), s.y - (p.y0 + p.dy * s.slab)) <= p.radius;
          })) {
        p.firstSlab = std::min(p.firstSlab, track.front().slab);
        p.lastSlab = std::max(p.lastSlab, track.back().slab);
      }
  std::vector<uint32_t> out;
  if (poles.empty()) return out;
  for (uint32_t i : candidates) {
    double t, x, y;
    c.at(points[i], t, x, y);
    const double slab = (t - c.tMin) / o.slabMm - 0.5;  // in slab-centre units
    for (const PoleLine& p : poles) {
      if (slab < p.firstSlab - 1 || slab > p.lastSlab + 1) continue;
      if (std::hypot(x - (p.x0 + p.dx * slab), y - (p.y0 + p.dy * slab)) <= p.radius) {
        out.push_back(i);
        break;
      }
    }
  }
  return out;
}

}  // namespace sf
