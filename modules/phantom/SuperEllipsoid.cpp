#include "phantom/SuperEllipsoid.h"
#include <cmath>

namespace sf {
namespace {
constexpr double kPi = 3.14159265358979323846;
double signedPow(double v, double e) { return v < 0 ? -std::pow(-v, e) : std::pow(v, e); }
}  // namespace

SuperEllipsoid::SuperEllipsoid(Vec3d centre, Vec3d e1, Vec3d e2, Vec3d semiAxes, double exponent,
                               int rings, int raysPerRing)
    : centre_(centre), e1_(e1.normalized()), e2_(e2.normalized()), semi_(semiAxes),
      n_(exponent), rings_(rings | 1), rays_(raysPerRing) {  // odd: a ring at the equator
  e3_ = e1_.cross(e2_);
}

bool SuperEllipsoid::contains(const Vec3d& p, double margin) const {
  const Vec3d q = p - centre_;
  const double a = std::fabs(q.dot(e1_)) / (semi_.x() - margin);
  const double b = std::fabs(q.dot(e2_)) / (semi_.y() - margin);
  const double c = std::fabs(q.dot(e3_)) / (semi_.z() - margin);
  return std::pow(a, n_) + std::pow(b, n_) + std::pow(c, n_) < 1.0;
}

SolidSurface SuperEllipsoid::surface() const {
  SolidSurface out;
  const double e = 2.0 / n_;
  for (int i = 1; i <= rings_; ++i) {
    const double psi = kPi * i / (rings_ + 1);  // from the start pole (-e3) to the end pole
    const double w = -signedPow(std::cos(psi), e) * semi_.z();
    const double k = std::pow(std::sin(psi), e);
    Ring3 ring(static_cast<size_t>(rays_));
    for (int j = 0; j < rays_; ++j) {
      const double phi = 2 * kPi * j / rays_;
      ring[size_t(j)] = centre_ + w * e3_ + k * signedPow(std::cos(phi), e) * semi_.x() * e1_ +
                        k * signedPow(std::sin(phi), e) * semi_.y() * e2_;
    }
    out.rings.push_back(std::move(ring));
  }
  out.hasStartPole = out.hasEndPole = true;
  out.startPole = centre_ - semi_.z() * e3_;
  out.endPole = centre_ + semi_.z() * e3_;
  return out;
}

}  // namespace sf
