#pragma once
// Head, hands and feet: |u/a|^n + |v/b|^n + |w/c|^n <= 1 in a local frame
// (e1, e2, e3 = e1 x e2), meshed as rings stacked along e3 between two poles.
#include "phantom/Solid.h"

namespace sf {

class SuperEllipsoid : public Solid {
public:
  SuperEllipsoid(Vec3d centre, Vec3d e1, Vec3d e2, Vec3d semiAxes, double exponent,
                 int rings, int raysPerRing);

  bool contains(const Vec3d& p, double margin) const override;
  SolidSurface surface() const override;

private:
  Vec3d centre_, e1_, e2_, e3_, semi_;
  double n_;
  int rings_, rays_;
};

}  // namespace sf
