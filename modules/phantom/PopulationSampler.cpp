#include "phantom/PopulationSampler.h"
#include "core/Error.h"
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <random>

namespace sf {
namespace {
constexpr double kPi = 3.14159265358979323846;

// ANSUR II female (1986 women), columns stature, chestcircumference,
// waistcircumference, buttockcircumference of ANSUR_II_FEMALE.csv, computed once
// with a short python script (sample mean, sample sd with n-1, Pearson r).
constexpr std::array<double, 4> kAnsurMean = {1628.47, 946.86, 860.91, 1021.25};
constexpr std::array<double, 4> kAnsurSd = {64.20, 82.70, 99.93, 75.89};
constexpr std::array<std::array<double, 4>, 4> kAnsurCorrelation = {{
    {1.0000, 0.2596, 0.2292, 0.3788},
    {0.2596, 1.0000, 0.8441, 0.7429},
    {0.2292, 0.8441, 1.0000, 0.8025},
    {0.3788, 0.7429, 0.8025, 1.0000},
}};
// ANSUR's waist is taken at the navel (omphalion); this project's waist is the
// smallest girth between hip and bust (natural waist), on average smaller for
// women. Documented choice: natural = 0.92 x navel waist (scales mean and sd,
// keeps the correlations).
constexpr double kNaturalWaistRatio = 0.92;
// Underbust (not in ANSUR): underbust = waist + f * (bust - waist) with f drawn
// from N(0.25, 0.10) clamped to [0.05, 0.6]; this keeps waist <= underbust < bust
// and gives a bust - underbust difference of ~115 mm on average (B-C cup).
constexpr double kUnderbustFractionMean = 0.25, kUnderbustFractionSd = 0.10;
constexpr double kClampSd = 2.5;
// Margins so that every size set describes one body (validatePhantomSizes).
constexpr double kMinBustOverWaist = 80, kMinHipOverWaist = 50;

PopulationStatistics bakeStatistics() {
  PopulationStatistics s{kAnsurMean, kAnsurSd, kAnsurCorrelation, kClampSd};
  s.mean[2] *= kNaturalWaistRatio;
  s.sd[2] *= kNaturalWaistRatio;
  return s;
}

class Gaussian {
public:
  explicit Gaussian(uint64_t seed) : engine_(seed) {}
  double operator()() {
    const double u = std::max(uniform(), 1e-300), v = uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * kPi * v);
  }

private:
  double uniform() { return double(engine_() >> 11) / double(1ull << 53); }
  std::mt19937_64 engine_;
};
}  // namespace

const PopulationStatistics& femalePopulationStatistics() {
  static const PopulationStatistics stats = bakeStatistics();
  return stats;
}

std::vector<PhantomSizes> samplePopulation(int n, uint64_t seed) {
  if (n < 0 || n > 10000000) throwBadUsage("population size must be 0..10000000");
  const PopulationStatistics& st = femalePopulationStatistics();
  Eigen::Matrix4d corr;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) corr(i, j) = st.correlation[size_t(i)][size_t(j)];
  const Eigen::Matrix4d chol = corr.llt().matrixL();
  Gaussian gauss(seed);
  std::vector<PhantomSizes> out;
  out.reserve(size_t(n));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector4d z(gauss(), gauss(), gauss(), gauss());
    const Eigen::Vector4d c = chol * z;
    std::array<double, 4> v{};
    for (int i = 0; i < 4; ++i)
      v[size_t(i)] = st.mean[size_t(i)] + st.sd[size_t(i)] * std::clamp(c[i], -st.clampSd, st.clampSd);
    PhantomSizes s;
    s.stature = v[0];
    s.waist = v[2];
    s.bust = std::max(v[1], s.waist + kMinBustOverWaist);
    s.hip = std::max(v[3], s.waist + kMinHipOverWaist);
    const double f = std::clamp(kUnderbustFractionMean + kUnderbustFractionSd * gauss(), 0.05, 0.6);
    s.underbust = s.waist + f * (s.bust - s.waist);
    out.push_back(s);
  }
  return out;
}

}  // namespace sf
