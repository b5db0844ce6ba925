// The size run behind the Studio's size-run view: every chart row graded into
// a body kept in memory, with its tape lines at bust, waist and hip, progress
// and cancel, and the row limit.
#include "grading/SizeRun.h"
#include "GradingTestModel.h"
#include "measure/ConvexHull.h"
#include "measure/Measure.h"
#include "shapefactor/Morpher.h"
#include <gtest/gtest.h>
#include <cmath>

namespace sf::grading {
namespace {

using test::gradingTestModel;

#define REQUIRE_MODEL()                                                     \
  if (!gradingTestModel().model) GTEST_SKIP() << "no population data at " SF_SHARED_DATA_DIR

SizeChart threeSizes(const std::string& extraRow = {}) {
  const auto& t = gradingTestModel();
  std::string text = "size,bust,stature\n";
  for (const auto& [id, delta] : std::vector<std::pair<std::string, double>>{{"S", -40}, {"M", 0}, {"L", 40}})
    text += id + "," + std::to_string(t.bust + delta) + "," + std::to_string(t.stature + delta / 2) + "\n";
  text += extraRow;
  return parseSizeChart(text, ColumnMap(), t.model->sizes(), plausibleRanges(*t.model));
}

double area(const std::vector<Vec2>& polygon) {
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    twice += double(a.x()) * b.y() - double(b.x()) * a.y();
  }
  return twice / 2;
}

const GirthContour& contourOf(const SizeRunBody& body, const std::string& size) {
  for (const GirthContour& c : body.contours)
    if (c.size == size) return c;
  throw std::runtime_error("no " + size + " contour");
}

TEST(SizeRun, ContourGirthsAreBustTheModelsWaistAndHip) {
  REQUIRE_MODEL();
  EXPECT_EQ(contourGirths(*gradingTestModel().model), (std::vector<std::string>{"bust", "waist", "hip"}));
}

TEST(SizeRun, EveryRowBecomesABodyWhoseTapeLinesMeasureItsGirths) {
  REQUIRE_MODEL();
  const auto& t = gradingTestModel();
  std::vector<int> seen;
  const SizeRun run = gradeSizeRun(*t.model, threeSizes(), {}, [&](int done, int total) {
    seen.push_back(done);
    EXPECT_EQ(total, 3);
    return true;
  });
  EXPECT_EQ(seen, (std::vector<int>{1, 2, 3}));
  EXPECT_FALSE(run.cancelled);
  EXPECT_EQ(run.skippedRows, 0);
  EXPECT_EQ(run.sizes, t.model->sizes());
  ASSERT_EQ(run.bodies.size(), 3u);
  for (const SizeRunBody& body : run.bodies) {
    ASSERT_TRUE(body.row.graded) << body.row.status;
    ASSERT_EQ(body.vertices.size(), t.model->vertexCount());
    ASSERT_EQ(body.contours.size(), 3u);
    // The outline is the tape line: its perimeter is the girth measured on
    // the body (the bust's with the rings' deficit added back,
    // kBustRingDeficitMm), and it is counter-clockwise (positive area).
    EXPECT_NEAR(convexHullPerimeter(contourOf(body, "bust").outline) + kBustRingDeficitMm,
                body.row.achieved.at("bust"), 0.01);
    const shapefactor::MorphedBody morph = t.model->morph(body.row.requested);
    const Measurements measured = shapefactor::measureMorph(*t.model, morph);
    for (const char* girth : {"waist", "hip"}) {
      EXPECT_NEAR(convexHullPerimeter(contourOf(body, girth).outline), *measured.get(girth), 0.05) << girth;
      EXPECT_NEAR(contourOf(body, girth).level, measured.levels.at(girth), 0.01) << girth;
    }
    for (const GirthContour& c : body.contours) EXPECT_GT(area(c.outline), 0) << c.size;
  }
  // The bust factor grows the torso outwards: the bust lines nest, S inside M inside L.
  const double s = area(contourOf(run.bodies[0], "bust").outline), m = area(contourOf(run.bodies[1], "bust").outline),
               l = area(contourOf(run.bodies[2], "bust").outline);
  EXPECT_LT(s, m);
  EXPECT_LT(m, l);
  // 80 mm more girth on a ~900 mm round section: about 2 x 80 / 900 more area.
  EXPECT_NEAR(l / s, std::pow(run.bodies[2].row.achieved.at("bust") / run.bodies[0].row.achieved.at("bust"), 2), 0.05);
}

TEST(SizeRun, AFailedRowKeepsItsReasonAndHasNoBody) {
  REQUIRE_MODEL();
  const SizeRun run = gradeSizeRun(*gradingTestModel().model, threeSizes("XL,,1700\n"));
  ASSERT_EQ(run.bodies.size(), 4u);
  const SizeRunBody& bad = run.bodies[3];
  EXPECT_FALSE(bad.row.graded);
  EXPECT_EQ(bad.row.status.rfind("missing: bust", 0), 0u) << bad.row.status;
  EXPECT_TRUE(bad.vertices.empty());
  EXPECT_TRUE(bad.contours.empty());
}

TEST(SizeRun, ProgressThatSaysStopEndsTheRunAfterThatRow) {
  REQUIRE_MODEL();
  const SizeRun run = gradeSizeRun(*gradingTestModel().model, threeSizes(), {}, [](int done, int) { return done < 1; });
  EXPECT_TRUE(run.cancelled);
  ASSERT_EQ(run.bodies.size(), 1u);
  EXPECT_EQ(run.bodies[0].row.id, "S");
}

TEST(SizeRun, RowsOverTheLimitAreLeftOutAndCounted) {
  REQUIRE_MODEL();
  const SizeRun run = gradeSizeRun(*gradingTestModel().model, threeSizes(), {}, {}, 2);
  EXPECT_EQ(run.bodies.size(), 2u);
  EXPECT_EQ(run.skippedRows, 1);
  EXPECT_FALSE(run.cancelled);
}

}  // namespace
}  // namespace sf::grading
