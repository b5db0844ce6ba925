#include "phantom/PhantomBody.h"
#include "phantom/PopulationSampler.h"
#include <gtest/gtest.h>
#include <cmath>

namespace {
std::array<double, 4> values(const sf::PhantomSizes& s) { return {s.stature, s.bust, s.waist, s.hip}; }
}  // namespace

TEST(PopulationSampler, ReproducesTheBakedMeansSpreadsAndCorrelations) {
  const auto pop = sf::samplePopulation(2000, 11);
  ASSERT_EQ(pop.size(), 2000u);
  const sf::PopulationStatistics& st = sf::femalePopulationStatistics();
  std::array<double, 4> mean{}, sd{};
  for (const auto& s : pop)
    for (int i = 0; i < 4; ++i) mean[size_t(i)] += values(s)[size_t(i)] / double(pop.size());
  std::array<std::array<double, 4>, 4> cov{};
  for (const auto& s : pop) {
    const auto v = values(s);
    for (size_t i = 0; i < 4; ++i)
      for (size_t j = 0; j < 4; ++j) cov[i][j] += (v[i] - mean[i]) * (v[j] - mean[j]) / (pop.size() - 1.0);
  }
  for (size_t i = 0; i < 4; ++i) {
    sd[i] = std::sqrt(cov[i][i]);
    EXPECT_NEAR(mean[i], st.mean[i], 0.01 * st.mean[i]) << i;
    EXPECT_NEAR(sd[i], st.sd[i], 0.15 * st.sd[i]) << i;  // clamping at 2.5 sd narrows a little
  }
  for (size_t i = 0; i < 4; ++i)
    for (size_t j = 0; j < 4; ++j)
      EXPECT_NEAR(cov[i][j] / (sd[i] * sd[j]), st.correlation[i][j], 0.05) << i << "," << j;
  // The baked numbers are ANSUR II female ones (waist converted to the natural waist).
  EXPECT_NEAR(st.mean[0], 1628.5, 1.0);
  EXPECT_NEAR(st.mean[1], 946.9, 1.0);
  EXPECT_NEAR(st.correlation[1][2], 0.844, 0.001);
}

TEST(PopulationSampler, EverySetDescribesOneBodyWithARealisticCup) {
  const auto pop = sf::samplePopulation(2000, 3);
  double cup = 0;
  for (const auto& s : pop) {
    EXPECT_NO_THROW(sf::validatePhantomSizes(s));
    EXPECT_LE(s.waist, s.underbust);
    cup += (s.bust - s.underbust) / pop.size();
  }
  EXPECT_GT(cup, 80);
  EXPECT_LT(cup, 150);
}

TEST(PopulationSampler, DeterministicForASeed) {
  const auto a = sf::samplePopulation(50, 5), b = sf::samplePopulation(50, 5), c = sf::samplePopulation(50, 6);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(values(a[i]), values(b[i]));
    EXPECT_EQ(a[i].underbust, b[i].underbust);
  }
  EXPECT_NE(values(a[0]), values(c[0]));
}

TEST(PopulationSampler, SampledBodiesCanBeBuilt) {
  for (const auto& s : sf::samplePopulation(2, 99)) {
    const sf::PhantomBody body(s);
    EXPECT_NEAR(body.measuredSizes().waist, s.waist, 0.01 * s.waist);
    EXPECT_NEAR(body.measuredSizes().bust, s.bust, 0.01 * s.bust);
  }
}
