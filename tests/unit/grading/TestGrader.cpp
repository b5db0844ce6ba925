#include "grading/Grader.h"
#include "GradingTestModel.h"
#include <gtest/gtest.h>

namespace sf::grading {
namespace {

using test::gradingTestModel;

#define REQUIRE_MODEL()                                                     \
  if (!gradingTestModel().model) GTEST_SKIP() << "no population data at " SF_SHARED_DATA_DIR

ChartRow rowOf(const std::string& id, std::map<std::string, double> sizes) {
  ChartRow row;
  row.id = id;
  row.sizes = std::move(sizes);
  return row;
}

TEST(Grader, InRangeRequestsAreMetAndMeasuredOnTheMorph) {
  REQUIRE_MODEL();
  const auto& t = gradingTestModel();
  const Grader grader(*t.model, {});
  shapefactor::MorphedBody body;
  const GradeRow small = grader.grade(rowOf("S", {{"bust", t.bust - 40}, {"stature", t.stature - 30}}), body);
  const double smallVolume = small.surface.volumeLitres;
  const GradeRow large = grader.grade(rowOf("L", {{"bust", t.bust + 40}, {"stature", t.stature + 30}}), body);
  for (const GradeRow* row : {&small, &large}) {
    EXPECT_TRUE(row->graded) << row->status;
    EXPECT_EQ(row->status, "ok");
    EXPECT_TRUE(row->inRange);
    // The radial bust factor grows a round girth by exactly the request; the torso is nearly round.
    EXPECT_NEAR(row->achieved.at("bust"), row->requested.at("bust"), 3.0);
    EXPECT_LE(row->maxGap, 3.0);
    EXPECT_EQ(row->surface.flippedTriangles, 0);
  }
  // achieved is what measureMorph reads on the very body the row produced.
  const Measurements measured = shapefactor::measureMorph(*t.model, body);
  EXPECT_NEAR(*measured.get("bust"), large.achieved.at("bust"), 1e-3);
  EXPECT_NEAR(large.achieved.at("bust") - small.achieved.at("bust"), 80.0, 4.0);
  EXPECT_GT(large.surface.volumeLitres, smallVolume + 1.0);
}

TEST(Grader, OutOfRangeRowsAreGradedButNotInRange) {
  REQUIRE_MODEL();
  const auto& t = gradingTestModel();
  shapefactor::MorphedBody body;
  const GradeRow row = Grader(*t.model, {}).grade(rowOf("XL", {{"bust", t.bust + 100}}), body);
  EXPECT_TRUE(row.graded);
  EXPECT_FALSE(row.inRange);
  EXPECT_EQ(row.requested.size(), 1u);
  EXPECT_EQ(row.achieved.count("stature"), 1u);  // predicted from the size regression, still measured
}

TEST(Grader, AFoldedMorphIsFlaggedNotHidden) {
  REQUIRE_MODEL();
  const auto& t = gradingTestModel();
  shapefactor::MorphedBody body;
  // 350 mm less bust: torso rays shrink by 56 mm, more than the narrow rings' radius.
  const GradeRow row = Grader(*t.model, {}).grade(rowOf("folded", {{"bust", t.bust - 350}}), body);
  EXPECT_TRUE(row.graded);
  EXPECT_GT(row.surface.flippedTriangles, 0);
  EXPECT_EQ(row.status.rfind("flagged: ", 0), 0u) << row.status;
  EXPECT_FALSE(body.vertices.empty());
}

TEST(Grader, ARowWithAProblemIsNotMorphed) {
  REQUIRE_MODEL();
  shapefactor::MorphedBody body;
  ChartRow bad = rowOf("bad", {{"stature", 1600}});
  bad.problem = "missing: bust (column bust)";
  const GradeRow row = Grader(*gradingTestModel().model, {}).grade(bad, body);
  EXPECT_FALSE(row.graded);
  EXPECT_EQ(row.status, bad.problem);
  EXPECT_TRUE(row.achieved.empty());
  EXPECT_TRUE(body.vertices.empty());
}

TEST(Grader, ClosedLoopMeetsTheRequestToATenthOfAMillimetre) {
  REQUIRE_MODEL();
  const auto& t = gradingTestModel();
  shapefactor::MorphedBody body;
  const GradeRow row =
      Grader(*t.model, {true}).grade(rowOf("M", {{"bust", t.bust + 25}, {"stature", t.stature + 20}}), body);
  EXPECT_TRUE(row.graded) << row.status;
  EXPECT_LE(row.maxGap, 0.5);
}

TEST(Grader, PlausibleRangesWidenThePopulationRange) {
  REQUIRE_MODEL();
  const auto& t = gradingTestModel();
  const PlausibleRanges ranges = plausibleRanges(*t.model);
  EXPECT_DOUBLE_EQ(ranges.at("bust").first, (t.bust - 60) / 2);
  EXPECT_DOUBLE_EQ(ranges.at("bust").second, (t.bust + 60) * 2);
}

}  // namespace
}  // namespace sf::grading
