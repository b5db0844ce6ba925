#include "resample/Resample.h"

#include "core/Error.h"
#include "core/ParallelFor.h"
#include "resample/RingFilling.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace sf {
namespace {

constexpr float kPi = 3.14159265358979f;

struct PolarPoint {
  float angle;   // radians in [0, 2 pi) from u towards v
  float radius;  // mm from the slab centre
};
static_assert(sizeof(PolarPoint) == 2 * sizeof(float), "polarOfFour writes angle, radius pairs");

// One slab seen in its plane: 2D coordinates and the raw (unsmoothed) centre.
struct PlanarSlab {
  float level = 0.f;
  std::vector<Vec2> uv;
  Vec2 centre = Vec2::Zero();
};

// Bounding-box centre: unlike the centroid it is not pulled by one-sided holes
// or by denser coverage on the scanner-facing side.
Vec2 boxCentre(const std::vector<Vec2>& uv) {
  Vec2 lo = uv.front(), hi = uv.front();
  for (const Vec2& p : uv) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 0.5f * (lo + hi);
}

std::vector<Vec2> smoothCentres(const std::vector<PlanarSlab>& slabs, float sigma) {
  std::vector<Vec2> out(slabs.size());
  const int reach = int(std::ceil(3.f * sigma));
  for (int i = 0; i < int(slabs.size()); ++i) {
    Vec2 sum = Vec2::Zero();
    float wsum = 0.f;
    for (int j = std::max(0, i - reach); j <= std::min(int(slabs.size()) - 1, i + reach); ++j) {
      const float d = float(j - i);
      const float w = sigma > 0.f ? std::exp(-0.5f * d * d / (sigma * sigma)) : (j == i);
      sum += w * slabs[j].centre;
      wsum += w;
    }
    out[i] = sum / wsum;
  }
  return out;
}

// Per sector (the points nearest to one ray): keep the outer surface layer and
// report whether the sector holds more than one layer (not star-shaped). The
// sectors share one array (sector k is points[first[k], first[k] + size[k])),
// filled in the points' order: one allocation per slab instead of one per ray.
struct SectorSurface {
  std::vector<PolarPoint> points;
  std::vector<size_t> first, size;
  int emptyRays = 0, multiHitRays = 0;
  const PolarPoint* begin(int k) const { return points.data() + first[size_t(k)]; }
  const PolarPoint* end(int k) const { return begin(k) + size[size_t(k)]; }
};

// A sector's points by ascending radius. Up to 16 points (nearly every
// sector) by counting each one's rank, ties in their order: the order
// std::sort gives there (an insertion sort, stable) without its branches,
// which mispredicted on every other point; more by std::sort itself.
void sortByRadius(PolarPoint* pts, size_t n) {
  constexpr size_t kSmall = 16;
  if (n > kSmall) {
    std::sort(pts, pts + n, [](const PolarPoint& a, const PolarPoint& b) { return a.radius < b.radius; });
    return;
  }
  // Keys (radius bits, position): a radius >= 0 orders as its bits do, and
  // the position breaks ties as a stable sort does.
  PolarPoint copy[kSmall];
  uint64_t key[kSmall];
  for (size_t i = 0; i < n; ++i) {
    copy[i] = pts[i];
    uint32_t bits;
    std::memcpy(&bits, &pts[i].radius, sizeof bits);
    key[i] = uint64_t(bits) << 4 | i;
  }
  for (size_t i = 0; i < n; ++i) {
    size_t rank = 0;
    for (size_t j = 0; j < n; ++j) rank += size_t(key[j] < key[i]);
    pts[rank] = copy[i];
  }
}

// lround(q) % rays for an angle in sectors q >= 0 (polarAngle's range), without
// the libm call and the division: q + 0.5 is exact in double, so its floor is
// lround's value; q <= rays, so the wrap is one subtraction.
inline int nearestSector(float q, int rays) {
  int s = int(double(q) + 0.5);
  if (s >= rays) s = s < 2 * rays ? s - rays : s % rays;
  return s;
}

SectorSurface outerLayers(const std::vector<PolarPoint>& polar, int rays, float gapMm) {
  SectorSurface s;
  const float sector = 2.f * kPi / float(rays);
  std::vector<int> sectorOf(polar.size());
  s.first.assign(size_t(rays) + 1, 0);
  for (size_t i = 0; i < polar.size(); ++i) {
    sectorOf[i] = nearestSector(polar[i].angle / sector, rays);
    ++s.first[size_t(sectorOf[i]) + 1];
  }
  for (int k = 0; k < rays; ++k) s.first[size_t(k) + 1] += s.first[size_t(k)];
  s.points.resize(polar.size());
  std::vector<size_t> next(s.first.begin(), s.first.end() - 1);
  for (size_t i = 0; i < polar.size(); ++i) s.points[next[size_t(sectorOf[i])]++] = polar[i];
  s.first.pop_back();
  s.size.assign(size_t(rays), 0);
  for (int k = 0; k < rays; ++k) {
    PolarPoint* pts = s.points.data() + s.first[size_t(k)];
    const size_t n = next[size_t(k)] - s.first[size_t(k)];
    if (n == 0) { ++s.emptyRays; continue; }
    sortByRadius(pts, n);
    size_t start = 0;
    for (size_t j = 1; j < n; ++j)
      if (pts[j].radius - pts[j - 1].radius > gapMm) start = j;
    if (start > 0) ++s.multiHitRays;
    s.first[size_t(k)] += start;  // the inner layers stay in the array, unused
    s.size[size_t(k)] = n - start;
  }
  return s;
}

// Weighted sums of the window's points, dphi in units of the window.
struct WindowSums {
  double s[5] = {0, 0, 0, 0, 0};  // sum w * x^k, k = 0..4
  double t[3] = {0, 0, 0};        // sum w * x^k * r, k = 0..2
  int count = 0;
  bool before = false, after = false;
};

// The window in radians and how many sectors it reaches either side of a ray.
struct WindowReach {
  double sector, window;
  int reach;
};
WindowReach windowReach(const ResampleOptions& o) {
  WindowReach w;
  w.sector = 2.0 * double(kPi) / double(o.rays);
  w.window = double(o.windowDeg) * double(kPi) / 180.0;
  w.reach = int(std::ceil(w.window / w.sector));
  return w;
}

// One ray's sums from one sector's n points (a: their angles from the
// sector's ray, w: their weights for this ray, advanced by g to the next
// ray's). The sums live in registers over the sector's points instead of
// being read and written back for every point and ray.
void addSector(WindowSums& ws, size_t n, const double* a, double* w, const double* g, const PolarPoint* points,
               double shift, double offset, double sector, double window) {
  double s0 = ws.s[0], s1 = ws.s[1], s2 = ws.s[2], s3 = ws.s[3], s4 = ws.s[4];
  double t0 = ws.t[0], t1 = ws.t[1], t2 = ws.t[2];
  int count = ws.count;
  bool before = ws.before, after = ws.after;
  for (size_t i = 0; i < n; ++i) {
    const double dphi = a[i] - offset;
    if (std::fabs(dphi) <= window) {
      before |= dphi <= 0.5 * sector;
      after |= dphi >= -0.5 * sector;
      const double x = dphi / window, r = points[i].radius;
      double xk = w[i] * shift;
      s0 += xk, t0 += xk * r, xk *= x;
      s1 += xk, t1 += xk * r, xk *= x;
      s2 += xk, t2 += xk * r, xk *= x;
      s3 += xk, xk *= x;
      s4 += xk;
      ++count;
    }
    w[i] *= g[i];
  }
  ws.s[0] = s0, ws.s[1] = s1, ws.s[2] = s2, ws.s[3] = s3, ws.s[4] = s4;
  ws.t[0] = t0, ws.t[1] = t1, ws.t[2] = t2;
  ws.count = count;
  ws.before = before, ws.after = after;
}

// Every ray's window sums: each point adds to the rays within the window of
// it. Its weight for ray k + j (k: its own sector) is exp(-(a - j S)^2 / 2
// sigma^2) with a its angle from its sector's ray and S the sector:
// exp(-a^2 / 2 sigma^2) (exp(a S / sigma^2))^j exp(-j^2 S^2 / 2 sigma^2), two
// exponentials per point instead of one per point and ray. Each ray gets its
// sectors' points in the order of the sectors, then of the points (the
// window reaches less than half a turn: checkOptions), as one pass over the
// points did.
std::vector<WindowSums> gatherWindows(const SectorSurface& surface, int rays, const ResampleOptions& o) {
  const auto [sector, window, reach] = windowReach(o);
  const double sigma2 = 0.25 * window * window;  // sigma = half the window
  std::vector<double> shiftWeight(size_t(2 * reach + 1));  // exp(-j^2 S^2 / 2 sigma^2)
  for (int j = -reach; j <= reach; ++j)
    shiftWeight[size_t(j + reach)] = std::exp(-0.5 * double(j * j) * sector * sector / sigma2);
  std::vector<WindowSums> sums(static_cast<size_t>(rays));
  size_t largest = 0;
  for (int k = 0; k < rays; ++k) largest = std::max(largest, size_t(surface.end(k) - surface.begin(k)));
  std::vector<double> a(largest), w(largest), g(largest);  // per point of the sector, sized once
  for (int k = 0; k < rays; ++k) {
    const double theta = double(k) * sector;
    const PolarPoint* points = surface.begin(k);
    const size_t n = size_t(surface.end(k) - points);
    for (size_t i = 0; i < n; ++i) {
      double ai = double(points[i].angle) - theta;
      // Sector 0 holds angles near 2 pi; no other a is near +-pi, so this is
      // a -= 2 pi round(a / 2 pi) without the division and the call.
      if (ai > double(kPi)) ai -= 2.0 * double(kPi);
      a[i] = ai;
      g[i] = std::exp(ai * sector / sigma2);
      w[i] = std::exp((-0.5 * ai * ai - double(reach) * ai * sector) / sigma2);  // exp(-a^2/2s^2) g^-reach
    }
    for (int j = -reach; j <= reach; ++j) {
      int ray = k + j;
      ray += ray < 0 ? rays : 0;
      ray -= ray >= rays ? rays : 0;
      addSector(sums[size_t(ray)], n, a.data(), w.data(), g.data(), points, shiftWeight[size_t(j + reach)],
                double(j) * sector, sector, window);
    }
  }
  return sums;
}

// Weighted line r = a + b x: its intercept, or the weighted mean when the
// points do not spread in angle.
double lineIntercept(const WindowSums& ws) {
  const double mx = ws.s[1] / ws.s[0], my = ws.t[0] / ws.s[0];
  const double vxx = ws.s[2] / ws.s[0] - mx * mx;
  if (ws.count < 3 || vxx < 1e-6) return my;
  const double slope = (ws.t[1] / ws.s[0] - mx * my) / vxx;
  return my - slope * mx;
}

// Weighted parabola r = a + b x + c x^2 (Cramer's rule on the normal
// equations); NaN when the points cannot determine it.
double parabolaIntercept(const WindowSums& ws) {
  const double* s = ws.s;
  const double* t = ws.t;
  const double det = s[0] * (s[2] * s[4] - s[3] * s[3]) - s[1] * (s[1] * s[4] - s[3] * s[2]) +
                     s[2] * (s[1] * s[3] - s[2] * s[2]);
  // Relative to the scale of the sums: a tiny determinant = points bunched on one spot.
  if (ws.count < 5 || !(std::fabs(det) > 1e-4 * s[0] * s[0] * s[0])) return NAN;
  const double detA = t[0] * (s[2] * s[4] - s[3] * s[3]) - s[1] * (t[1] * s[4] - s[3] * t[2]) +
                      s[2] * (t[1] * s[3] - s[2] * t[2]);
  return detA / det;
}

// The ray's radius from a weighted local fit r(phi) over the window. A line
// removes the bias of a one-sided window on a slope; a parabola also removes
// the bias of a window averaging over a curved section (it would flatten
// convex peaks such as the breast apex, and every convex section a little).
float rayRadius(const WindowSums& ws, const ResampleOptions& o) {
  // Data on one side only (the edge of a hole): filling from both sides of the
  // hole and from the neighbouring rings beats extrapolating.
  if (ws.count < o.minWindowPoints || ws.s[0] <= 0 || !ws.before || !ws.after) return NAN;
  const double my = ws.t[0] / ws.s[0];
  double a = lineIntercept(ws);
  if (o.fitDegree >= 2) {
    const double q = parabolaIntercept(ws);
    // A parabola straying from the line by more than the window's spread in
    // radius is fitting noise, not shape.
    if (std::isfinite(q) && std::fabs(q - a) < o.maxCurvatureCorrectionMm) a = q;
  }
  // A wild extrapolation (all points on one side, steep slope) is worse than the mean.
  return float(std::fabs(a - my) > 0.25 * my ? my : a);
}

void checkOptions(const ResampleOptions& o) {
  if (o.rays < 8) throwBadUsage("resample: at least 8 rays are needed, got " + std::to_string(o.rays));
  if (!(o.windowDeg > 0.f)) throwBadUsage("resample: the angular window must be > 0 degrees");
  // A ray's window may not meet itself round the ring (gatherWindows).
  if (2 * windowReach(o).reach + 1 > o.rays)
    throwBadUsage("resample: an angular window of +-" + std::to_string(o.windowDeg) +
                  " degrees reaches round the ring of " + std::to_string(o.rays) + " rays");
  if (o.minWindowPoints < 1) throwBadUsage("resample: minWindowPoints must be >= 1");
}

// polarAngle: the first octant's atan by an odd minimax polynomial, folded
// out (libm's atanf was a sixth of the resampling time). Selects instead of
// branches and inline, so that a loop over points runs on whole vectors; the
// same float operations in the same order as the branching form.
// Its coefficients, of t, t^3, ... t^13.
constexpr float kAtan[7] = {0.99999611f, -0.33317369f, 0.19807818f, -0.13233333f,
                            0.07962333f, -0.03360383f, 0.00681165f};

inline float angleOf(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float hi = std::max(ax, ay), lo = std::min(ax, ay);
  const float t = lo / hi, t2 = t * t;  // NaN for the origin, not used
  float poly = kAtan[6];  // Horner's rule from the highest power
  for (int k = 5; k >= 0; --k) poly = kAtan[k] + t2 * poly;
  float a = t * poly;
  a = ay > ax ? 0.5f * kPi - a : a;
  a = x < 0.f ? kPi - a : a;
  a = y < 0.f ? 2.f * kPi - a : a;
  return hi == 0.f ? 0.f : a;
}

#ifdef __SSE2__
// angleOf and the radius (Eigen's norm: sqrt(x * x + y * y)) of four points
// at once, the same float operations in the same order (so the same bits):
// the scalar loop was a quarter of the resampling time, one latency chain
// of the polynomial per point. `uv`: x0 y0 .. x3 y3; `out`: angle, radius x 4.
inline void polarOfFour(const float* uv, const Vec2& centre, float* out) {
  const __m128 c = _mm_setr_ps(centre.x(), centre.y(), centre.x(), centre.y());
  const __m128 p01 = _mm_sub_ps(_mm_loadu_ps(uv), c), p23 = _mm_sub_ps(_mm_loadu_ps(uv + 4), c);
  const __m128 x = _mm_shuffle_ps(p01, p23, _MM_SHUFFLE(2, 0, 2, 0));
  const __m128 y = _mm_shuffle_ps(p01, p23, _MM_SHUFFLE(3, 1, 3, 1));
  const __m128 signless = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
  const __m128 ax = _mm_and_ps(x, signless), ay = _mm_and_ps(y, signless);
  const __m128 hi = _mm_max_ps(ax, ay), lo = _mm_min_ps(ax, ay);
  const __m128 t = _mm_div_ps(lo, hi), t2 = _mm_mul_ps(t, t);
  __m128 poly = _mm_set1_ps(kAtan[6]);
  for (int k = 5; k >= 0; --k) poly = _mm_add_ps(_mm_set1_ps(kAtan[k]), _mm_mul_ps(t2, poly));
  __m128 a = _mm_mul_ps(t, poly);
  auto select = [](__m128 mask, __m128 yes, __m128 no) {
    return _mm_or_ps(_mm_and_ps(mask, yes), _mm_andnot_ps(mask, no));
  };
  a = select(_mm_cmpgt_ps(ay, ax), _mm_sub_ps(_mm_set1_ps(0.5f * kPi), a), a);
  a = select(_mm_cmplt_ps(x, _mm_setzero_ps()), _mm_sub_ps(_mm_set1_ps(kPi), a), a);
  a = select(_mm_cmplt_ps(y, _mm_setzero_ps()), _mm_sub_ps(_mm_set1_ps(2.f * kPi), a), a);
  a = _mm_andnot_ps(_mm_cmpeq_ps(hi, _mm_setzero_ps()), a);
  const __m128 r = _mm_sqrt_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)));
  _mm_storeu_ps(out, _mm_unpacklo_ps(a, r));
  _mm_storeu_ps(out + 4, _mm_unpackhi_ps(a, r));
}
#endif

// One slab in its plane, or an empty slab when it has no finite point.
PlanarSlab slabInPlane(const Slab& slab, const PartContours& pc, const RayFrame& f,
                       const std::vector<Vec3>& pts) {
  PlanarSlab ps;
  ps.level = slab.level;
  ps.uv.reserve(slab.points.size());
  const std::vector<int32_t>& ids = slab.points;
  for (size_t j = 0; j < ids.size(); ++j) {
    // A slab's points lie all over the scan: fetch ahead instead of waiting for each.
    constexpr size_t kAhead = 16;
    if (j + kAhead < ids.size() && size_t(ids[j + kAhead]) < pts.size()) __builtin_prefetch(&pts[size_t(ids[j + kAhead])]);
    const int32_t i = ids[j];
    if (i < 0 || size_t(i) >= pts.size())
      throwBadInput("", "resample: slab point index " + std::to_string(i) + " outside the " +
                            std::to_string(pts.size()) + " scan points");
    if (!pts[i].allFinite()) continue;  // no angle for a NaN point
    const Vec3 d = pts[i] - pc.origin;
    ps.uv.emplace_back(d.dot(f.u), d.dot(f.v));
  }
  if (!ps.uv.empty()) ps.centre = boxCentre(ps.uv);
  return ps;
}

// The rays of one slab around its (smoothed) centre.
struct SlabRays {
  std::vector<float> radii;
  int valid = 0, emptyRays = 0, multiHitRays = 0;
};

// Every point's angle and radius round the centre.
std::vector<PolarPoint> polarPoints(const std::vector<Vec2>& uv, const Vec2& centre) {
  std::vector<PolarPoint> polar(uv.size());
  size_t i = 0;
#ifdef __SSE2__
  for (; i + 4 <= uv.size(); i += 4) polarOfFour(uv[i].data(), centre, &polar[i].angle);
#endif
  for (; i < uv.size(); ++i) {
    const Vec2 d = uv[i] - centre;
    polar[i] = {angleOf(d.y(), d.x()), d.norm()};
  }
  return polar;
}

SlabRays raysOfSlab(const PlanarSlab& slab, const Vec2& centre, const ResampleOptions& o) {
  const std::vector<PolarPoint> polar = polarPoints(slab.uv, centre);
  const SectorSurface surface = outerLayers(polar, o.rays, o.starGapMm);
  SlabRays out;
  out.radii.resize(size_t(o.rays));
  const std::vector<WindowSums> windows = gatherWindows(surface, o.rays, o);
  for (int k = 0; k < o.rays; ++k) out.valid += !std::isnan(out.radii[k] = rayRadius(windows[size_t(k)], o));
  out.emptyRays = surface.emptyRays;
  out.multiHitRays = surface.multiHitRays;
  return out;
}

// One part on its way to rings: its frame, its slabs that have points (in
// order), their smoothed centres and their rays.
struct PartWork {
  const PartContours* contours = nullptr;
  RayFrame frame;
  std::vector<PlanarSlab> slabs;
  std::vector<Vec2> centres;
  std::vector<SlabRays> rays;
};

// A part's rings from its slabs' rays: rings with too few measured rays
// dropped, outlying radii replaced, holes filled, radii smoothed.
PartRings finishPart(PartWork& w, const ResampleOptions& o) {
  const PartContours& pc = *w.contours;
  const RayFrame& f = w.frame;
  PartRings out;
  out.part = pc.part;
  out.axis = f.axis;
  if (w.slabs.empty()) return out;
  out.extentLo = w.slabs.front().level - 0.5f * pc.step;
  out.extentHi = w.slabs.back().level + 0.5f * pc.step;

  RadiusGrid grid;
  grid.rays = o.rays;
  std::vector<RingQuality> quality;
  std::vector<Vec2> keptCentres;
  const int minValid = std::max(1, int(std::ceil(o.minValidFraction * float(o.rays))));
  for (size_t i = 0; i < w.slabs.size(); ++i) {
    if (w.rays[i].valid < minValid) continue;  // a few stray points at a part's end: no ring
    RingQuality q;
    q.emptyRays = w.rays[i].emptyRays;
    q.multiHitRays = w.rays[i].multiHitRays;
    q.centreJump = i > 0 ? (w.slabs[i].centre - w.slabs[i - 1].centre).norm() : 0.f;
    quality.push_back(q);
    grid.levels.push_back(w.slabs[i].level);
    grid.r.push_back(std::move(w.rays[i].radii));
    keptCentres.push_back(w.centres[i]);
  }

  const std::vector<int> outliers = rejectOutliers(grid, o.outlierMm);
  std::vector<std::vector<uint8_t>> filled;
  fillMissing(grid, o.fillSearchRings, filled);
  smoothRadii(grid, o.smoothIterations, o.smoothAcrossAngle);

  const float sector = 2.f * kPi / float(o.rays);
  out.rings.resize(grid.rings());
  for (int i = 0; i < grid.rings(); ++i) {
    Ring& ring = out.rings[i];
    ring.level = grid.levels[i];
    ring.centre = pc.origin + ring.level * f.axis + keptCentres[i].x() * f.u + keptCentres[i].y() * f.v;
    ring.samples.resize(o.rays);
    for (int k = 0; k < o.rays; ++k) {
      const float a = float(k) * sector;
      ring.samples[k] = ring.centre + grid.r[i][k] * (std::cos(a) * f.u + std::sin(a) * f.v);
    }
    ring.filled = std::move(filled[i]);
    ring.quality = quality[i];
    ring.quality.radiusOutliers = outliers[i];
    ring.quality.filledRays = int(std::count(ring.filled.begin(), ring.filled.end(), uint8_t(1)));
  }
  return out;
}

// (part, slab) pairs of all parts, in order: one loop on both cores for all
// the slabs instead of one per part (and the parts' own ends in parallel).
struct SlabIndex {
  size_t part, slab;
};

std::vector<SlabIndex> slabsOf(const std::vector<PartWork>& work, bool planar) {
  std::vector<SlabIndex> out;
  for (size_t p = 0; p < work.size(); ++p) {
    const size_t n = planar ? work[p].slabs.size() : work[p].contours->slabs.size();
    for (size_t i = 0; i < n; ++i) out.push_back({p, i});
  }
  return out;
}

// Rings of each part of `work` (every part's slabs, then rays, then the rest,
// each stage on both cores; each part's result is its own: the same as one
// part at a time).
std::vector<PartRings> resampleParts(std::vector<PartWork>& work, const std::vector<Vec3>& pts,
                                     const ResampleOptions& o) {
  std::vector<std::vector<PlanarSlab>> planar(work.size());
  for (size_t p = 0; p < work.size(); ++p) planar[p].resize(work[p].contours->slabs.size());
  const std::vector<SlabIndex> all = slabsOf(work, false);
  parallelFor(all.size(), [&](size_t k) {
    const PartWork& w = work[all[k].part];
    planar[all[k].part][all[k].slab] = slabInPlane(w.contours->slabs[all[k].slab], *w.contours, w.frame, pts);
  });
  for (size_t p = 0; p < work.size(); ++p) {
    for (PlanarSlab& ps : planar[p])
      if (!ps.uv.empty()) work[p].slabs.push_back(std::move(ps));
    work[p].centres = smoothCentres(work[p].slabs, o.centreSigmaSlabs);
    work[p].rays.resize(work[p].slabs.size());
  }
  const std::vector<SlabIndex> kept = slabsOf(work, true);
  parallelFor(kept.size(), [&](size_t k) {
    PartWork& w = work[kept[k].part];
    w.rays[kept[k].slab] = raysOfSlab(w.slabs[kept[k].slab], w.centres[kept[k].slab], o);
  });
  std::vector<PartRings> rings(work.size());
  parallelFor(work.size(), [&](size_t p) { rings[p] = finishPart(work[p], o); });
  return rings;
}

}  // namespace

float polarAngle(float y, float x) { return angleOf(y, x); }

RayFrame rayFrame(const Vec3& axis, const Vec3& reference) {
  RayFrame f;
  f.axis = axis.normalized();
  Vec3 u = reference - reference.dot(f.axis) * f.axis;
  // A reference (nearly) along the axis gives no direction; fall back on a fixed one.
  for (const Vec3& alt : {Vec3(-Vec3::UnitY()), Vec3(Vec3::UnitZ()), Vec3(Vec3::UnitX())}) {
    if (u.norm() > 0.2f * reference.norm()) break;
    u = alt - alt.dot(f.axis) * f.axis;
  }
  f.u = u.normalized();
  f.v = f.axis.cross(f.u);
  return f;
}

namespace {

// A 64-bit digest (multiply-xorshift over 64-bit words).
class Digest {
public:
  void add(uint64_t word) {
    h_ = (h_ ^ word) * 0x9E3779B97F4A7C15ull;
    h_ ^= h_ >> 29;
  }
  void add(float a, float b = 0.f) { add(uint64_t(bits(a)) << 32 | bits(b)); }
  void add(const Vec3& v) {
    add(v.x(), v.y());
    add(v.z());
  }
  uint64_t value() const { return h_ | 1u; }  // never 0 (= unknown)

private:
  static uint32_t bits(float v) {
    uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  uint64_t h_ = 0xcbf29ce484222325ull;
};

// `bytes` of `data` into `d`, as 64-bit words dealt to four digests in turn
// and then their values: one digest's multiply waits on its last, so four
// side by side run about four times faster (a scan's positions took 0.8 ms
// on one core before every resample).
void addBytes(Digest& d, const void* data, size_t bytes) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  auto word = [p](size_t at) {
    uint64_t w;
    std::memcpy(&w, p + at, sizeof w);
    return w;
  };
  std::array<Digest, 4> lane;
  size_t i = 0;
  for (; i + 32 <= bytes; i += 32)
    for (size_t k = 0; k < 4; ++k) lane[k].add(word(i + 8 * k));
  for (; i + 8 <= bytes; i += 8) lane[0].add(word(i));
  uint64_t tail = 0;
  if (i < bytes) std::memcpy(&tail, p + i, bytes - i);
  lane[1].add(tail);
  d.add(uint64_t(bytes));
  for (const Digest& l : lane) d.add(l.value());
}

// Every position, in order: read once and in sequence (hashing each slab's
// points where they lie in memory costs as much as resampling a part).
uint64_t pointsDigest(const std::vector<Vec3>& pts) {
  static_assert(sizeof(Vec3) == 3 * sizeof(float), "positions are packed floats");
  Digest d;
  d.add(uint64_t(pts.size()));
  if (!pts.empty()) addBytes(d, pts.data(), pts.size() * sizeof(Vec3));
  return d.value();
}

// Everything a part's rings depend on: the positions (pointsDigest), the
// options, the part's frame and per slab its level and point indices.
uint64_t partSourceKey(const PartContours& pc, uint64_t positions, const ResampleOptions& o) {
  Digest d;
  d.add(positions);
  // Every ResampleOptions field.
  for (float v : {o.windowDeg, o.maxCurvatureCorrectionMm, o.starGapMm, o.outlierMm, o.minValidFraction,
                  o.centreSigmaSlabs})
    d.add(v);
  for (int v : {o.rays, o.minWindowPoints, o.fitDegree, o.fillSearchRings, o.smoothIterations})
    d.add(uint64_t(uint32_t(v)));
  d.add(uint64_t(o.smoothAcrossAngle));
  d.add(o.reference);
  d.add(uint64_t(pc.part));
  d.add(pc.axis);
  d.add(pc.origin);
  d.add(pc.step);
  for (const Slab& slab : pc.slabs) {
    d.add(slab.level);
    d.add(uint64_t(slab.points.size()));
    if (!slab.points.empty()) addBytes(d, slab.points.data(), slab.points.size() * sizeof(int32_t));
  }
  return d.value();
}

}  // namespace

RingStack resample(const ContourStack& contours, const std::vector<Vec3>& pts,
                   const ResampleOptions& options, const RingStack* previous) {
  checkOptions(options);
  RingStack stack;
  stack.rays = options.rays;
  const uint64_t positions = pointsDigest(pts);
  std::array<uint64_t, kPartCount> keys{};
  parallelFor(kPartCount, [&](size_t p) { keys[p] = partSourceKey(contours.parts[p], positions, options); });
  std::vector<PartWork> work;
  std::vector<int> partOf;
  for (int p = 0; p < kPartCount; ++p) {
    if (previous && previous->parts[p].sourceKey == keys[size_t(p)]) {
      stack.parts[p] = previous->parts[p];
      continue;
    }
    PartWork w;
    w.contours = &contours.parts[p];
    w.frame = rayFrame(w.contours->axis, options.reference);
    work.push_back(std::move(w));
    partOf.push_back(p);
  }
  std::vector<PartRings> rings = resampleParts(work, pts, options);
  for (size_t i = 0; i < rings.size(); ++i) {
    stack.parts[partOf[i]] = std::move(rings[i]);
    stack.parts[partOf[i]].sourceKey = keys[size_t(partOf[i])];
  }
  return stack;
}

}  // namespace sf
