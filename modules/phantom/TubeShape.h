#pragma once
// A limb or the neck: a tube along a straight axis with elliptical sections
// (semi-axes given along the tube as fractions of its length), optionally with
// a rounded (half-ellipsoid) start such as the shoulder.
#include "phantom/PchipCurve.h"
#include "phantom/Solid.h"

namespace sf {

class TubeShape : public Solid {
public:
  // The section frame is (sideAxis, depthAxis) with depthAxis = +Y, so the
  // axis must be perpendicular to Y. radiusX/radiusY take u = t / length.
  TubeShape(Vec3d start, Vec3d axis, double length, PchipCurve radiusX, PchipCurve radiusY,
            bool roundStart, double step, int raysPerRing);

  Vec3d pointAt(double t) const { return start_ + t * axis_; }
  const Vec3d& axis() const { return axis_; }
  const Vec3d& sideAxis() const { return side_; }
  double length() const { return length_; }

  bool contains(const Vec3d& p, double margin) const override;
  SolidSurface surface() const override;

private:
  Ring3 ring(double t, double scale) const;

  Vec3d start_, axis_, side_, depth_ = Vec3d::UnitY();
  double length_;
  PchipCurve radiusX_, radiusY_;
  bool roundStart_;
  double step_;
  int rays_;
};

}  // namespace sf
