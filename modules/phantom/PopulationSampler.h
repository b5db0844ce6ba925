#pragma once
// Realistic adult-female size sets for building a phantom population: a
// multivariate normal of stature, bust, waist and hip with the means, standard
// deviations and correlations of the ANSUR II female survey, plus a rule for
// the underbust (which ANSUR does not measure).
#include "phantom/PhantomSizes.h"
#include <array>
#include <vector>

namespace sf {

// Order of the sampled sizes: stature, bust (chest), waist, hip (buttock).
struct PopulationStatistics {
  std::array<double, 4> mean, sd;
  std::array<std::array<double, 4>, 4> correlation;
  double clampSd;  // each size is kept within mean +- clampSd * sd
};

// The baked statistics the sampler draws from (waist already converted to the
// natural, smallest-girth waist; see PopulationSampler.cpp).
const PopulationStatistics& femalePopulationStatistics();

// n size sets, deterministic for a seed; every set passes validatePhantomSizes.
std::vector<PhantomSizes> samplePopulation(int n, uint64_t seed);

}  // namespace sf
