#include "resample/RingFilling.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sf;

namespace {

// One ring of 12 rays at radius 100 mm.
RadiusGrid ringOf100() {
  RadiusGrid g;
  g.rays = 12;
  g.levels = {0.f};
  g.r = {std::vector<float>(12, 100.f)};
  return g;
}

}  // namespace

// A spike 30 mm off its neighbours' median is removed, on either side of the
// ring's seam (ray 0 and ray 11 see each other), a 5 mm bump is kept.
TEST(RejectOutliers, RemovesSpikesAcrossTheSeamAndKeepsSmallBumps) {
  RadiusGrid g = ringOf100();
  g.r[0][0] = 130.f;
  g.r[0][11] = 70.f;
  g.r[0][6] = 105.f;
  const std::vector<int> count = rejectOutliers(g, 10.f);
  ASSERT_EQ(count.size(), 1u);
  EXPECT_EQ(count[0], 2);
  EXPECT_TRUE(std::isnan(g.r[0][0]));
  EXPECT_TRUE(std::isnan(g.r[0][11]));
  EXPECT_EQ(g.r[0][6], 105.f);
  EXPECT_EQ(g.r[0][1], 100.f);  // judged against the ring before the pass, spikes included
}

// With three measured neighbours the median is their middle one; with fewer
// the ray is kept whatever its value.
TEST(RejectOutliers, JudgesByTheMiddleOfThreeAndKeepsRaysWithTwoNeighbours) {
  RadiusGrid g = ringOf100();
  g.r[0][4] = NAN;   // ray 5 has neighbours 3, 6, 7: 100, 100, 140 -> median 100
  g.r[0][7] = 140.f;
  g.r[0][5] = 112.f;  // 12 from the median, above 10 mm and 15 mm (0.15 x 100)? no: kept
  RadiusGrid h = g;
  rejectOutliers(g, 10.f);
  EXPECT_EQ(g.r[0][5], 112.f);
  h.r[0][5] = 120.f;  // 20 mm: removed
  rejectOutliers(h, 10.f);
  EXPECT_TRUE(std::isnan(h.r[0][5]));

  RadiusGrid lonely = ringOf100();
  for (int k : {0, 1, 3, 4}) lonely.r[0][size_t(k)] = NAN;  // ray 2: no neighbour
  lonely.r[0][2] = 300.f;
  for (int k : {7, 9}) lonely.r[0][size_t(k)] = NAN;  // ray 8: neighbours 6 and 10 only
  lonely.r[0][8] = 300.f;
  EXPECT_EQ(rejectOutliers(lonely, 10.f)[0], 0);
  EXPECT_EQ(lonely.r[0][2], 300.f);
  EXPECT_EQ(lonely.r[0][8], 300.f);
}
