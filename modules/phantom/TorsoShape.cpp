#include "phantom/TorsoShape.h"
#include "phantom/ConvexHullGirth.h"
#include <algorithm>
#include <cmath>

namespace sf {
namespace {
constexpr double kPi = 3.14159265358979323846;

PchipCurve curveOf(const std::vector<TorsoControl>& c, double TorsoControl::*field) {
  std::vector<double> x, y;
  for (const TorsoControl& k : c) {
    x.push_back(k.z);
    y.push_back(k.*field);
  }
  return PchipCurve(x, y);
}

double bell(double u) {  // 1 at 0, 0 from |u| = 1 on, smooth
  u = std::fabs(u);
  if (u >= 1) return 0;
  const double c = std::cos(0.5 * kPi * u);
  return c * c;
}
}  // namespace

TorsoShape::TorsoShape(std::vector<TorsoControl> controls, BumpPair breasts, BumpPair buttocks,
                       std::vector<double> extraLevels, double step, int raysPerRing)
    : controls_(std::move(controls)), breasts_(breasts), buttocks_(buttocks),
      extraLevels_(std::move(extraLevels)), step_(step), rays_(raysPerRing),
      halfWidth_(curveOf(controls_, &TorsoControl::halfWidth)),
      front_(curveOf(controls_, &TorsoControl::front)),
      back_(curveOf(controls_, &TorsoControl::back)),
      exponent_(curveOf(controls_, &TorsoControl::exponent)) {}

double TorsoShape::baseRadius(double theta, double z) const {
  const double c = std::fabs(std::cos(theta)), s = std::sin(theta);
  const double a = halfWidth_(z), b = s < 0 ? front_(z) : back_(z), n = exponent_(z);
  return 1.0 / std::pow(std::pow(c / a, n) + std::pow(std::fabs(s) / b, n), 1.0 / n);
}

double TorsoShape::bumpOffset(const BumpPair& b, double x, double sinTheta, double z) const {
  const double facing = b.front ? -sinTheta : sinTheta;
  if (facing <= 0 || b.depth <= 0) return 0;
  double vertical = 0;
  if (z < b.zPeak) {
    const double u = (z - (b.zPeak - b.reachBelow)) / b.reachBelow;  // 0 at the lower end
    if (u <= 0) return 0;
    vertical = b.roundBelow ? std::sqrt(std::sin(0.5 * kPi * u)) : bell(1 - u);
  } else {
    vertical = bell((z - b.zPeak) / b.reachAbove);
  }
  const double lateral = std::max(bell((x - b.xOffset) / b.halfWidth),
                                  bell((x + b.xOffset) / b.halfWidth));
  return b.depth * vertical * lateral * facing * facing;
}

Vec3d TorsoShape::surfacePoint(double theta, double z) const {
  const double r = baseRadius(theta, z), s = std::sin(theta);
  const double x = r * std::cos(theta);
  double y = r * s;
  y -= bumpOffset(breasts_, x, s, z);
  y += bumpOffset(buttocks_, x, s, z);
  return {x, y, z};
}

Ring3 TorsoShape::ring(double z, int rays) const {
  Ring3 ring(static_cast<size_t>(rays));
  for (int k = 0; k < rays; ++k) ring[size_t(k)] = surfacePoint(2 * kPi * k / rays, z);
  return ring;
}

double TorsoShape::girth(double z) const {
  std::vector<Eigen::Vector2d> pts;
  for (const Vec3d& p : ring(z, rays_)) pts.emplace_back(p.x(), p.y());
  return convexHullPerimeter(std::move(pts));
}

bool TorsoShape::contains(const Vec3d& p, double margin) const {
  if (p.z() <= bottom() + margin || p.z() >= top() - margin) return false;
  const double theta = std::atan2(p.y(), p.x());
  return std::hypot(p.x(), p.y()) < baseRadius(theta, p.z()) - margin;
}

SolidSurface TorsoShape::surface() const {
  // Uniform levels, except that the measurement levels get exact rings of their own.
  std::vector<double> levels;
  const int count = int(std::ceil((top() - bottom()) / step_));
  for (int i = 0; i <= count; ++i) {
    const double z = bottom() + (top() - bottom()) * i / count;
    const bool nearKey = std::any_of(extraLevels_.begin(), extraLevels_.end(),
                                     [&](double k) { return std::fabs(k - z) < 0.3 * step_; });
    if (!nearKey || i == 0 || i == count) levels.push_back(z);
  }
  for (double k : extraLevels_)
    if (k > bottom() + 0.3 * step_ && k < top() - 0.3 * step_) levels.push_back(k);
  std::sort(levels.begin(), levels.end());
  SolidSurface out;
  for (double z : levels) out.rings.push_back(ring(z, rays_));
  return out;
}

}  // namespace sf
