#include "core/LowestValues.h"

#include <gtest/gtest.h>
#include <random>

namespace sf {
namespace {

TEST(LowestValues, KeepsWhatPartialSortOfAllTheValuesGives) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> height(-50.0, 1800.0);
  std::vector<double> values(20000);
  for (double& v : values) v = height(random);
  for (size_t k : {size_t(1), size_t(10), size_t(21), size_t(500)}) {
    LowestValues<double> lowest(k);
    for (double v : values) lowest.offer(v);
    std::vector<double> sorted = values;
    std::partial_sort(sorted.begin(), sorted.begin() + long(k), sorted.end());
    sorted.resize(k);
    EXPECT_EQ(lowest.ascending(), sorted) << k;
    EXPECT_EQ(lowest.largest(), sorted.back()) << k;
  }
}

TEST(LowestValues, FewerValuesThanSlotsAreAllKept) {
  LowestValues<float> lowest(5);
  for (float v : {3.f, -1.f, 2.f}) lowest.offer(v);
  EXPECT_EQ(lowest.ascending(), (std::vector<float>{-1.f, 2.f, 3.f}));
  LowestValues<float> none(0);
  none.offer(1.f);  // no slot: nothing kept, no heap read
  EXPECT_TRUE(none.ascending().empty());
}

}  // namespace
}  // namespace sf
