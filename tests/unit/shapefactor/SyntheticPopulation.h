#pragma once
// Bodies with known factors: v = a + R g + noise on a tiny ring layout, for
// checking that the fit recovers what it should.
#include "shapefactor/FitAccumulator.h"
#include <random>

namespace sf::shapefactor::test {

struct SyntheticPopulation {
  BodyMesh layout;                          // 6 parts x 2 rings x 3 rays
  std::vector<std::string> sizes;
  std::vector<Eigen::Vector3d> intercept;   // per point
  std::vector<Eigen::MatrixXd> factors;     // per point, 3 x m
  std::vector<std::vector<double>> g;       // per body
  std::vector<std::vector<Vec3>> points;    // per body, vertices + landmarks
};

// `correlated`: the second size is the first plus 2 mm noise and the bodies
// depend on the first size only.
SyntheticPopulation makePopulation(int bodies, double noiseMm, bool correlated, unsigned seed = 1);

FitAccumulator accumulate(const SyntheticPopulation& population);

// The pure least squares (no re-measured reference, no calibration: the
// synthetic layout is not a body measureMesh could measure).
FitOptions plainFit(FitMode mode);

}  // namespace sf::shapefactor::test
