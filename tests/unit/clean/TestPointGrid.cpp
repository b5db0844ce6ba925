// The clean step's grid against brute force on a cloud with dense and sparse
// parts and a far point: the cells' neighbourhoods walked in order (one
// cursor per column, no hashing), radius queries and nearest neighbours.
#include "clean/PointGrid.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace {

using sf::Vec3;

std::vector<Vec3> testCloud() {
  std::mt19937 rng(3);
  std::normal_distribution<float> gauss(0.f, 1.f);
  std::vector<Vec3> pts;
  for (int i = 0; i < 3000; ++i) pts.emplace_back(20 * gauss(rng), 20 * gauss(rng), 60 * gauss(rng));
  for (int i = 0; i < 200; ++i) pts.emplace_back(150 + 3 * gauss(rng), 2 * gauss(rng), 5 * gauss(rng));
  pts.emplace_back(5000.f, -3000.f, 100.f);  // far off: its own cell
  pts.push_back(pts[10]);                    // a duplicate point
  return pts;
}

std::array<int64_t, 3> coordOf(const Vec3& p, const Vec3& origin, float cell) {
  const Vec3 g = (p - origin) / cell;
  return {int64_t(std::floor(g.x())), int64_t(std::floor(g.y())), int64_t(std::floor(g.z()))};
}

class PointGridTest : public ::testing::TestWithParam<float> {};

TEST_P(PointGridTest, CellsHoldTheirPointsInOrderAndWalkTheirNeighbours) {
  const float cell = GetParam();
  const std::vector<Vec3> pts = testCloud();
  const sf::PointGrid grid(pts, cell);
  Vec3 origin = pts[0];
  for (const Vec3& p : pts) origin = origin.cwiseMin(p);
  std::vector<std::array<int64_t, 3>> coord(grid.cellCount());
  size_t seen = 0;
  for (size_t c = 0; c < grid.cellCount(); ++c) {
    ASSERT_NE(grid.cellBegin(c), grid.cellEnd(c));
    coord[c] = coordOf(pts[*grid.cellBegin(c)], origin, cell);
    for (const uint32_t* p = grid.cellBegin(c); p != grid.cellEnd(c); ++p, ++seen) {
      EXPECT_EQ(coordOf(pts[*p], origin, cell), coord[c]);
      EXPECT_EQ(grid.cellOf(*p), int64_t(c));
      if (p + 1 != grid.cellEnd(c)) {
        EXPECT_LT(*p, *(p + 1));
      }
    }
    if (c > 0) {
      EXPECT_LT(coord[c - 1], coord[c]);  // cells in (x, y, z) order
    }
  }
  EXPECT_EQ(seen, pts.size());
  for (bool forward : {false, true}) {
    size_t visited = 0;
    grid.forEachCell(forward, [&](size_t c, const sf::CellList& list) {
      EXPECT_EQ(c, visited++);
      std::vector<uint32_t> expected;
      for (size_t d = 0; d < grid.cellCount(); ++d) {
        bool near = true;
        for (int a = 0; a < 3; ++a) near &= std::abs(coord[d][a] - coord[c][a]) <= 1;
        if (near && (!forward || coord[d] > coord[c])) expected.push_back(uint32_t(d));
      }
      EXPECT_EQ(std::vector<uint32_t>(list.begin(), list.end()), expected) << "cell " << c;
    });
    EXPECT_EQ(visited, grid.cellCount());
  }
}

TEST_P(PointGridTest, RadiusQueriesAndNearestNeighbourMatchBruteForce) {
  const float cell = GetParam();
  const std::vector<Vec3> pts = testCloud();
  const sf::PointGrid grid(pts, cell);
  for (size_t i = 0; i < pts.size(); i += 7) {
    for (const Vec3& q : {pts[i], Vec3(pts[i] + Vec3(0.3f * cell, -0.2f * cell, 0.45f * cell))}) {
      std::set<uint32_t> expected;
      for (size_t j = 0; j < pts.size(); ++j)
        if ((pts[j] - q).squaredNorm() <= cell * cell) expected.insert(uint32_t(j));
      const std::vector<uint32_t> got = grid.within(q, cell);
      EXPECT_EQ(std::set<uint32_t>(got.begin(), got.end()), expected);
      EXPECT_EQ(got.size(), expected.size());
      EXPECT_EQ(grid.anyWithin(q, cell), !expected.empty());
    }
    // The nearest other point, where it lies within one cell.
    float best = std::numeric_limits<float>::infinity();
    for (size_t j = 0; j < pts.size(); ++j)
      if (j != i) best = std::min(best, (pts[j] - pts[i]).squaredNorm());
    if (best <= cell * cell) {
      EXPECT_EQ(grid.nearestOtherSquared(uint32_t(i)), best);
    }
  }
  EXPECT_FALSE(grid.anyWithin(Vec3(-9000.f, 0.f, 0.f), cell));  // outside the grid
}

// The spacing and noise samples (points sorted by cell) take their cells'
// neighbourhoods from one walk: the same cells, in the same order, as the
// look-ups of a query at the point (the order sets the plane fits' sums),
// and so the same radius queries and nearest neighbours. Lazily (a list
// only for some cells, the cursors passing the others) the same again.
TEST_P(PointGridTest, AWalkOverSortedSamplesFindsTheQueriesCells) {
  const float cell = GetParam();
  const std::vector<Vec3> pts = testCloud();
  const sf::PointGrid grid(pts, cell);
  std::vector<uint32_t> sample;  // every 5th point and a repeat, by cell
  for (uint32_t i = 0; i < pts.size(); i += 5) sample.push_back(i);
  sample.push_back(sample[3]);
  std::sort(sample.begin(), sample.end(), [&](uint32_t a, uint32_t b) {
    return std::make_pair(grid.cellOf(a), a) < std::make_pair(grid.cellOf(b), b);
  });
  size_t walked = 0;
  grid.walkCells(sample.size(), [&](size_t k) { return size_t(grid.cellOf(sample[k])); }, false,
                 [&](size_t k, size_t c, const sf::CellList& around) {
                   ASSERT_EQ(k, walked++);
                   ASSERT_EQ(int64_t(c), grid.cellOf(sample[k]));
                   sf::NearCells fresh, given = grid.nearCellsOf(sample[k], around);
                   EXPECT_EQ(grid.within(pts[sample[k]], cell, {}, given), grid.within(pts[sample[k]], cell, {}, fresh));
                   EXPECT_EQ(std::vector<uint32_t>(given.cells.begin(), given.cells.end()),
                             std::vector<uint32_t>(fresh.cells.begin(), fresh.cells.end()));
                   EXPECT_EQ(grid.nearestOtherSquared(sample[k], around), grid.nearestOtherSquared(sample[k]));
                 });
  EXPECT_EQ(walked, sample.size());
  std::vector<std::vector<uint32_t>> all(grid.cellCount());
  grid.forEachCell(false, [&](size_t c, const sf::CellList& list) { all[c].assign(list.begin(), list.end()); });
  size_t asked = 0;
  grid.forEachCellLazy(0, grid.cellCount(), false, [&](size_t c, auto&& around) {
    if (c % 3 != 1) return;  // most cells pass without a list
    const sf::CellList list = around(c);
    EXPECT_EQ(std::vector<uint32_t>(list.begin(), list.end()), all[c]) << "cell " << c;
    ++asked;
  });
  EXPECT_GT(asked, 10u);
}

INSTANTIATE_TEST_SUITE_P(CellSizes, PointGridTest, ::testing::Values(2.f, 5.15f, 25.f));

TEST(PointGrid, OnlyTheUsedFinitePointsAreInserted) {
  std::vector<Vec3> pts = testCloud();
  pts[5] = Vec3(NAN, 0.f, 0.f);
  std::vector<uint8_t> use(pts.size(), 1);
  use[7] = 0;
  const sf::PointGrid grid(pts, 5.f, use);
  EXPECT_EQ(grid.cellOf(5), -1);
  EXPECT_EQ(grid.cellOf(7), -1);
  EXPECT_GE(grid.cellOf(8), 0);
  size_t inserted = 0;
  for (size_t c = 0; c < grid.cellCount(); ++c) inserted += size_t(grid.cellEnd(c) - grid.cellBegin(c));
  EXPECT_EQ(inserted, pts.size() - 2);
  const sf::PointGrid empty(pts, 5.f, std::vector<uint8_t>(pts.size(), 0));
  EXPECT_EQ(empty.cellCount(), 0u);
  EXPECT_TRUE(empty.within(pts[0], 5.f).empty());
}

// The grid of an index list is the grid of the same points' mask: cells,
// their points and positions, and every neighbour query.
TEST(PointGrid, AnIndexListGivesTheGridOfItsMask) {
  std::vector<Vec3> pts = testCloud();
  pts[6] = Vec3(0.f, INFINITY, 0.f);
  std::vector<uint8_t> use(pts.size(), 0);
  std::vector<uint32_t> list;
  for (uint32_t i = 0; i < pts.size(); i += 3) {
    use[i] = 1;
    list.push_back(i);
  }
  const sf::PointGrid masked(pts, 5.f, use), listed(pts, 5.f, list);
  ASSERT_EQ(listed.cellCount(), masked.cellCount());
  ASSERT_GT(listed.cellCount(), 10u);
  for (size_t c = 0; c < masked.cellCount(); ++c)
    ASSERT_TRUE(std::equal(masked.cellBegin(c), masked.cellEnd(c), listed.cellBegin(c), listed.cellEnd(c)));
  for (size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(listed.cellOf(i), masked.cellOf(i));
    EXPECT_EQ(listed.within(pts[i], 4.f), masked.within(pts[i], 4.f));
  }
  EXPECT_EQ(listed.cellOf(6), -1);
}

}  // namespace
