#include "phantom/TubeShape.h"
#include <cmath>

namespace sf {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kCapRings = 8;
}  // namespace

TubeShape::TubeShape(Vec3d start, Vec3d axis, double length, PchipCurve radiusX,
                     PchipCurve radiusY, bool roundStart, double step, int raysPerRing)
    : start_(start), axis_(axis.normalized()), length_(length), radiusX_(std::move(radiusX)),
      radiusY_(std::move(radiusY)), roundStart_(roundStart), step_(step), rays_(raysPerRing) {
  side_ = depth_.cross(axis_);  // side x depth = axis: rings run counter-clockwise about it
}

Ring3 TubeShape::ring(double t, double scale) const {
  const double u = std::min(1.0, std::max(0.0, t / length_));
  const double rx = radiusX_(u) * scale, ry = radiusY_(u) * scale;
  const Vec3d c = pointAt(t);
  Ring3 ring(static_cast<size_t>(rays_));
  for (int k = 0; k < rays_; ++k) {
    const double phi = 2 * kPi * k / rays_;
    ring[size_t(k)] = c + rx * std::cos(phi) * side_ + ry * std::sin(phi) * depth_;
  }
  return ring;
}

bool TubeShape::contains(const Vec3d& p, double margin) const {
  const Vec3d q = p - start_;
  double t = q.dot(axis_);
  const double rx0 = radiusX_(0.0), ry0 = radiusY_(0.0);
  double along = 0;  // normalised position inside the rounded start
  if (t < 0) {
    if (!roundStart_) return false;
    along = -t / rx0;
    t = 0;
  }
  if (t > length_) return false;
  const double u = t / length_;
  const double rx = (t == 0 ? rx0 : radiusX_(u)) - margin, ry = (t == 0 ? ry0 : radiusY_(u)) - margin;
  if (rx <= 0 || ry <= 0) return false;
  const double a = q.dot(side_) / rx, b = q.dot(depth_) / ry;
  const double c = along * rx0 / (rx0 - margin);
  return a * a + b * b + c * c < 1.0;
}

SolidSurface TubeShape::surface() const {
  SolidSurface out;
  if (roundStart_) {
    const double r0 = radiusX_(0.0);
    for (int k = 1; k < kCapRings; ++k) {  // half ellipsoid from near the pole to t = 0
      const double alpha = 0.5 * kPi * k / kCapRings;
      Ring3 r = ring(0.0, std::sin(alpha));
      for (Vec3d& p : r) p -= std::cos(alpha) * r0 * axis_;
      out.rings.push_back(std::move(r));
    }
    out.hasStartPole = true;
    out.startPole = start_ - r0 * axis_;
  }
  const int count = std::max(2, int(std::ceil(length_ / step_)));
  for (int i = 0; i <= count; ++i) out.rings.push_back(ring(length_ * i / count, 1.0));
  return out;
}

}  // namespace sf
