#include "phantom/ScanDegrader.h"
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace sf {
namespace {

// The scan's vertical frame: origin on the floor under the body's centre.
struct UpFrame {
  Vec3d origin, e1, e2, up;
  Vec3 toScan(double x, double y, double z) const {
    return (origin + x * e1 + y * e2 + z * up).cast<float>();
  }
  Vec3d local(const Vec3& p) const {
    const Vec3d d = p.cast<double>() - origin;
    return {d.dot(e1), d.dot(e2), d.dot(up)};
  }
};

UpFrame upFrame(const std::vector<Vec3>& pts, const Vec3d& up, const Vec3d& floorPoint) {
  UpFrame f;
  f.up = up.normalized();
  f.e1 = f.up.unitOrthogonal();
  f.e2 = f.up.cross(f.e1);
  Vec3d centre = Vec3d::Zero();
  for (const Vec3& p : pts) centre += p.cast<double>();
  centre /= double(std::max<size_t>(1, pts.size()));
  f.origin = centre - f.up * f.up.dot(centre - floorPoint);
  return f;
}

// 10 mm cells under the body's lowest 150 mm: the floor there is hidden by the feet.
std::set<std::pair<int, int>> footprint(const std::vector<Vec3>& pts, const UpFrame& f) {
  std::set<std::pair<int, int>> cells;
  for (const Vec3& p : pts) {
    const Vec3d l = f.local(p);
    if (l.z() < 150) cells.insert({int(std::floor(l.x() / 10)), int(std::floor(l.y() / 10))});
  }
  return cells;
}

class Adder {
public:
  Adder(DegradedScan& out, const UpFrame& f, const DegradeOptions& o)
      : out_(out), f_(f), noise_(0.0, std::max(o.addedNoiseMm, 1e-9)), rng_(o.seed) {}
  void add(double x, double y, double z, PointCause why) {
    out_.cloud.points.push_back(f_.toScan(x + noise_(rng_), y + noise_(rng_), z + noise_(rng_)));
    out_.truth.push_back(uint8_t(why));
  }
  std::mt19937_64& rng() { return rng_; }

private:
  DegradedScan& out_;
  const UpFrame& f_;
  std::normal_distribution<double> noise_;
  std::mt19937_64 rng_;
};

// A jittered grid on the disc of the given radius at height z, outside the footprint.
void addDisc(Adder& a, double radius, double z, double spacing,
             const std::set<std::pair<int, int>>& hidden, PointCause why) {
  std::uniform_real_distribution<double> jitter(-0.5 * spacing, 0.5 * spacing);
  for (double x = -radius; x <= radius; x += spacing)
    for (double y = -radius; y <= radius; y += spacing) {
      const double px = x + jitter(a.rng()), py = y + jitter(a.rng());
      if (px * px + py * py > radius * radius) continue;
      if (hidden.count({int(std::floor(px / 10)), int(std::floor(py / 10))})) continue;
      a.add(px, py, z, why);
    }
}

// A vertical cylinder wall round (cx, cy) from z0 to z1.
void addWall(Adder& a, double cx, double cy, double radius, double z0, double z1, double spacing,
             PointCause why) {
  const int around = std::max(8, int(2 * M_PI * radius / spacing));
  for (double z = z0; z <= z1; z += spacing)
    for (int k = 0; k < around; ++k) {
      const double t = 2 * M_PI * (k + 0.5 * std::fmod(z / spacing, 2.0)) / around;
      a.add(cx + radius * std::cos(t), cy + radius * std::sin(t), z, why);
    }
}

void addOutliers(Adder& a, const std::vector<Vec3>& body, const UpFrame& f, const DegradeOptions& o) {
  Eigen::AlignedBox3d box;
  for (const Vec3& p : body) box.extend(f.local(p));
  const size_t n = size_t(o.outlierShare * double(body.size()));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec3d lo = box.min() - Vec3d::Constant(o.outlierMarginMm);
  const Vec3d hi = box.max() + Vec3d::Constant(o.outlierMarginMm);
  lo.z() = std::max(lo.z(), 5.0);  // nothing is seen below the floor
  const Vec3d span = hi - lo;
  for (size_t i = 0; i < n; ++i)
    a.add(lo.x() + u(a.rng()) * span.x(), lo.y() + u(a.rng()) * span.y(),
          lo.z() + u(a.rng()) * span.z(), PointCause::Outlier);
}

void addCluster(Adder& a) {
  std::normal_distribution<double> blob(0.0, 25.0);
  for (int i = 0; i < 300; ++i) a.add(-420 + blob(a.rng()), 250 + blob(a.rng()), 1100 + blob(a.rng()), PointCause::Object);
}

}  // namespace

size_t DegradedScan::added(PointCause c) const {
  return size_t(std::count(truth.begin(), truth.end(), uint8_t(c)));
}

DegradedScan degradeScan(const PointCloud& scan, const Vec3d& up, const Vec3d& floorPoint,
                         const DegradeOptions& o) {
  DegradedScan out;
  out.cloud = scan;
  out.cloud.faces.clear();
  out.truth.assign(scan.size(), uint8_t(PointCause::Body));
  const UpFrame f = upFrame(scan.points, up, floorPoint);
  std::mt19937_64 noiseRng(o.seed ^ 0x9e3779b97f4a7c15ull);
  std::normal_distribution<float> extra(0.f, float(std::max(o.extraNoiseMm, 1e-9)));
  if (o.extraNoiseMm > 0)
    for (Vec3& p : out.cloud.points) p += Vec3(extra(noiseRng), extra(noiseRng), extra(noiseRng));
  Adder a(out, f, o);
  const auto hidden = footprint(scan.points, f);
  const double floorZ = o.turntable ? -o.turntableHeightMm : 0.0;
  if (o.turntable) {
    addDisc(a, o.turntableRadiusMm, 0.0, o.floorSpacingMm, hidden, PointCause::Floor);
    addWall(a, 0, 0, o.turntableRadiusMm, floorZ, o.rimHeightMm, o.floorSpacingMm, PointCause::Floor);
  }
  if (o.floor) {
    std::set<std::pair<int, int>> underTable = hidden;
    if (o.turntable)  // the floor under the turntable is hidden too
      for (int x = -int(o.turntableRadiusMm / 10) - 1; x <= int(o.turntableRadiusMm / 10); ++x)
        for (int y = -int(o.turntableRadiusMm / 10) - 1; y <= int(o.turntableRadiusMm / 10); ++y)
          if (std::hypot(x * 10 + 5, y * 10 + 5) < o.turntableRadiusMm) underTable.insert({x, y});
    addDisc(a, o.floorRadiusMm, floorZ, o.floorSpacingMm, underTable, PointCause::Floor);
  }
  if (o.column) addWall(a, o.columnDistanceMm, 0, o.columnRadiusMm, floorZ, o.columnHeightMm,
                        o.floorSpacingMm, PointCause::Object);
  if (o.secondCluster) addCluster(a);
  if (o.outlierShare > 0) addOutliers(a, scan.points, f, o);
  for (auto& [name, values] : out.cloud.extra) values.resize(out.cloud.size(), 0.f);
  if (!out.cloud.normals.empty()) out.cloud.normals.resize(out.cloud.size(), Vec3::Zero());
  return out;
}

}  // namespace sf
