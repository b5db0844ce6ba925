#include "landmarks/ApexRefinement.h"
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

namespace sf {
namespace {

constexpr double kWindowX = 25, kWindowZ = 45;   // neighbourhood of the 2D apex, mm
constexpr double kColumnHalfWidth = 2.0;         // column profile, mm (narrower columns see through sparse hole rims)
constexpr double kWedgeTrustMm = 10.0;           // see refineApex
constexpr double kPlateauMm = 2.0;               // columns this close to the top are "the top"
constexpr double kStripHalfWidth = 3.0;          // sagittal strip, mm
constexpr double kBinMm = 3.0;                   // y bins of the vault's lower boundary
constexpr double kWallMm = 25.0;                 // walls used for the parabola
constexpr double kMaxDrop = 15.0;                // the vault fit may lower z at most this
constexpr double kMaxDeepDrop = 25.0;            // ... and a deep hidden vault at most this

struct Column { double x, lowZ; };

std::vector<Vec3> neighbourhood(const std::vector<Vec3>& pts, double x, double z) {
  std::vector<Vec3> out;
  for (const Vec3& p : pts)
    if (std::abs(p.x() - x) < kWindowX + 40 && p.z() > z - kWindowZ - 10 && p.z() < z + kWindowZ)
      out.push_back(p);
  return out;
}

// Second-lowest height per column (the lowest may be a noise outlier).
std::vector<Column> columnProfile(const std::vector<Vec3>& near, double x, double z) {
  std::vector<Column> prof;
  for (double cx = x - 20; cx <= x + 20; cx += 1.0) {
    float low1 = 1e30f, low2 = 1e30f;
    for (const Vec3& p : near) {
      if (std::abs(p.x() - cx) >= kColumnHalfWidth || p.z() < z - kWindowZ) continue;
      if (p.z() < low1) { low2 = low1; low1 = p.z(); }
      else if (p.z() < low2) low2 = p.z();
    }
    if (low2 < 1e29f) prof.push_back({cx, low2});
  }
  return prof;
}

// Least-squares z = a y^2 + b y + c through the vault's lower boundary.
std::optional<Eigen::Vector2d> vaultVertex(const std::vector<Vec3>& strip, double topZ) {
  if (strip.empty()) return std::nullopt;
  auto [lo, hi] = std::minmax_element(strip.begin(), strip.end(),
                                      [](const Vec3& a, const Vec3& b) { return a.y() < b.y(); });
  const double y0 = lo->y();
  const int bins = int((hi->y() - y0) / kBinMm) + 1;
  std::vector<double> lowest(size_t(bins), 1e30);
  for (const Vec3& p : strip) {
    double& l = lowest[size_t((p.y() - y0) / kBinMm)];
    l = std::min(l, double(p.z()));
  }
  std::vector<Eigen::Vector3d> rows;
  std::vector<double> zs;
  for (int b = 0; b < bins; ++b) {
    if (lowest[size_t(b)] >= topZ + kWallMm) continue;
    const double y = y0 + (b + 0.5) * kBinMm;
    rows.emplace_back(y * y, y, 1.0);
    zs.push_back(lowest[size_t(b)]);
  }
  if (rows.size() < 5) return std::nullopt;
  Eigen::MatrixXd a(Eigen::Index(rows.size()), 3);
  Eigen::VectorXd z(Eigen::Index(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    a.row(Eigen::Index(i)) = rows[i].transpose();
    z[Eigen::Index(i)] = zs[i];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(z);
  if (c[0] <= 1e-6) return std::nullopt;  // must open upwards (a vault seen from below)
  const double vy = -c[1] / (2 * c[0]);
  return Eigen::Vector2d(vy, c[2] - c[1] * c[1] / (4 * c[0]));
}

// Intersection of lines x = a z + b fitted to the left and right sides of the
// wedge in the rows 10-45 mm below the apex.
std::optional<double> wedgeApexX(const std::vector<Vec3>& near, double x, double z) {
  std::vector<Eigen::Vector3d> sides;  // z, left x, right x
  std::vector<float> row;
  for (double rz = z - 45; rz < z - 10; rz += 2.0) {
    row.clear();
    for (const Vec3& p : near)
      if (p.z() >= rz && p.z() < rz + 2 && std::abs(p.x() - x) < kWindowX + 35) row.push_back(p.x());
    if (row.size() < 4) continue;
    std::sort(row.begin(), row.end());
    size_t best = 0;
    for (size_t i = 1; i + 1 < row.size(); ++i)
      if (row[i + 1] - row[i] > row[best + 1] - row[best]) best = i;
    if (row[best + 1] - row[best] < 2.5f) continue;
    sides.emplace_back(rz + 1, row[best], row[best + 1]);
  }
  if (sides.size() < 5) return std::nullopt;
  Eigen::MatrixXd a(Eigen::Index(sides.size()), 2);
  Eigen::VectorXd left(Eigen::Index(sides.size())), right(Eigen::Index(sides.size()));
  for (size_t i = 0; i < sides.size(); ++i) {
    a.row(Eigen::Index(i)) << sides[i][0], 1.0;
    left[Eigen::Index(i)] = sides[i][1];
    right[Eigen::Index(i)] = sides[i][2];
  }
  const Eigen::Vector2d l = a.colPivHouseholderQr().solve(left);
  const Eigen::Vector2d r = a.colPivHouseholderQr().solve(right);
  if (std::abs(l[0] - r[0]) < 1e-6) return std::nullopt;
  const double zi = (r[1] - l[1]) / (l[0] - r[0]);
  return l[0] * zi + l[1];
}

// How far below the lowest visible point the apex lies, from how far below it
// the walls' vertex lies (`depth`). The lowest visible point is the rim of
// the scanner's hole; the deeper the hidden part of the vault, the less that
// rim says and the more the walls do: beyond `deepVaultMm` the apex moves
// on towards the walls' vertex (what remains above it, (1 - w) deepVaultMm
// at the border, halves every 0.7 deepVaultMm).
double vaultDrop(double depth, const ApexBlend& blend) {
  const double w = blend.vaultWeight, d0 = blend.deepVaultMm;
  if (d0 <= 0 || depth <= d0) return w * std::min(depth, kMaxDrop);
  const double above = (1 - w) * d0 * std::exp(-(depth - d0) / d0);
  return std::min(depth - above, kMaxDeepDrop);
}

}  // namespace

ApexEstimate refineApex(const std::vector<Vec3>& pts, double x2d, double z2d,
                        const ApexBlend& blend) {
  ApexEstimate est;
  const std::vector<Vec3> near = neighbourhood(pts, x2d, z2d);
  const std::vector<Column> prof = columnProfile(near, x2d, z2d);
  if (prof.empty()) {
    est.position = Vec3(float(x2d), 0.f, float(z2d));
    return est;
  }
  double topZ = -1e30;
  for (const Column& c : prof) topZ = std::max(topZ, c.lowZ);
  double sumX = 0;
  int n = 0;
  for (const Column& c : prof)
    if (c.lowZ > topZ - kPlateauMm) { sumX += c.x; ++n; }
  double x = sumX / n;

  std::vector<Vec3> strip;
  for (const Vec3& p : near)
    if (std::abs(p.x() - x) < kStripHalfWidth && p.z() > topZ - kWindowZ) strip.push_back(p);
  est.support = int(strip.size());
  double y = 0, z = topZ;
  if (auto v = vaultVertex(strip, topZ)) {
    est.vaultFitted = true;
    y = (*v)[0];
    z = topZ - vaultDrop(topZ - (*v)[1], blend);
  } else {
    double minY = 1e30, maxY = -1e30;
    for (const Vec3& p : strip)
      if (p.z() < topZ + 3) { minY = std::min(minY, double(p.y())); maxY = std::max(maxY, double(p.y())); }
    if (maxY >= minY) y = 0.5 * (minY + maxY);
  }
  // A wedge line bent by a bulging vault (a gap wider at its top than below)
  // meets the other far out: the wedge is trusted only near the columns' x.
  if (blend.wedgeWeight > 0) {
    if (auto wx = wedgeApexX(near, x, topZ); wx && std::abs(*wx - x) < kWedgeTrustMm) {
      est.wedgeFitted = true;
      x = blend.wedgeWeight * *wx + (1 - blend.wedgeWeight) * x;
    }
  }
  est.position = Vec3(float(x), float(y), float(z));
  return est;
}

}  // namespace sf
