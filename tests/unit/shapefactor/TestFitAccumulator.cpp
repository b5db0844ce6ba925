#include "SyntheticPopulation.h"
#include "core/Error.h"
#include "shapefactor/Morpher.h"
#include "shapefactor/PopulationBody.h"
#include <gtest/gtest.h>

namespace sf::shapefactor {
namespace {

using test::accumulate;
using test::makePopulation;
using test::plainFit;

TEST(FitAccumulator, JointFitRecoversTheTrueFactors) {
  const auto pop = makePopulation(60, 0.05, false);
  const Model model = accumulate(pop).solve(plainFit(FitMode::Joint));
  double worst = 0;
  for (size_t p = 0; p < pop.factors.size(); ++p)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d truth = pop.factors[p].col(k);
      const float* f = &model.data().factors[p * 9];
      worst = std::max(worst, (Eigen::Vector3d(f[k], f[3 + k], f[6 + k]) - truth).norm());
    }
  EXPECT_LT(worst, 5e-3);  // mm per mm; noise 0.05 mm over ~60 mm size spreads
  for (float r2 : model.r2Fit()) EXPECT_GT(r2, 0.999f);
  // Residual RMS of a 3-D noise of 0.05 mm per axis: about 0.05 * sqrt(3).
  for (float rms : model.residualRms()) EXPECT_NEAR(rms, 0.05 * std::sqrt(3.0), 0.03);
}

TEST(FitAccumulator, MorphReproducesAMemberFromItsSizes) {
  const auto pop = makePopulation(40, 0.0, false);
  const Model model = accumulate(pop).solve(plainFit(FitMode::Joint));
  std::map<std::string, double> sizes;
  for (size_t k = 0; k < pop.sizes.size(); ++k) sizes[pop.sizes[k]] = pop.g[7][k];
  const MorphedBody body = model.morph(sizes);
  for (size_t v = 0; v < body.vertices.size(); ++v)
    EXPECT_LT((body.vertices[v] - pop.points[7][v]).norm(), 0.02f);
  // Landmarks are morphed like vertices.
  EXPECT_LT((body.landmarks.crotch.position - pop.points[7][model.vertexCount() + 2]).norm(), 0.02f);
}

TEST(FitAccumulator, PaperModeDoubleCountsCorrelatedSizesJointDoesNot) {
  // Bodies depend on bust only; underbust follows bust within 2 mm.
  const auto pop = makePopulation(80, 0.05, true);
  const Model paper = accumulate(pop).solve(plainFit(FitMode::Paper));
  const Model joint = accumulate(pop).solve(plainFit(FitMode::Joint));
  const double step = 30;
  std::map<std::string, double> request{{"bust", paper.data().gRef[0] + step},
                                        {"underbust", paper.data().gRef[1] + step}};
  const MorphedBody p = paper.morph(request), j = joint.morph(request);
  const MorphedBody p0 = paper.morph({}), j0 = joint.morph({});
  double paperRatio = 0, jointRatio = 0;
  int counted = 0;
  for (size_t v = 0; v < p.vertices.size(); ++v) {
    const double truth = (pop.factors[v].col(0) * step).norm();
    if (truth < 3) continue;
    paperRatio += (p.vertices[v] - p0.vertices[v]).norm() / truth;
    jointRatio += (j.vertices[v] - j0.vertices[v]).norm() / truth;
    ++counted;
  }
  ASSERT_GT(counted, 10);
  EXPECT_NEAR(paperRatio / counted, 2.0, 0.1);  // both slopes add up: twice the true move
  EXPECT_NEAR(jointRatio / counted, 1.0, 0.1);
}

TEST(FitAccumulator, RemovingABodyEqualsFittingWithoutIt) {
  const auto pop = makePopulation(30, 0.5, false);
  FitAccumulator all = accumulate(pop);
  all.remove("body3", pop.points[3], pop.g[3]);
  FitAccumulator without(pop.sizes, pop.layout);
  for (size_t b = 0; b < pop.g.size(); ++b)
    if (b != 3) without.add("body" + std::to_string(b), pop.points[b], pop.g[b]);
  const Model a = all.solve(plainFit(FitMode::Joint)), b = without.solve(plainFit(FitMode::Joint));
  EXPECT_EQ(a.data().population.count, 29);
  for (size_t i = 0; i < a.data().factors.size(); ++i)
    EXPECT_NEAR(a.data().factors[i], b.data().factors[i], 1e-4);
}

TEST(FitAccumulator, MemberReferenceKeepsThatBody) {
  const auto pop = makePopulation(20, 0.5, false);
  FitOptions options = plainFit(FitMode::Joint);
  options.reference = "body0";
  const Model model = accumulate(pop).solve(options);
  EXPECT_EQ(model.data().gRef, pop.g[0]);
  EXPECT_EQ(model.referenceMesh().vertices[5], pop.points[0][5]);
  options.reference = "nobody";
  EXPECT_THROW(accumulate(pop).solve(options), Error);
}

TEST(FitAccumulator, RejectsTooFewBodiesAndConstantSizes) {
  const auto pop = makePopulation(4, 0.5, false);
  try {
    accumulate(pop).solve(plainFit(FitMode::Joint));
    FAIL() << "4 bodies for 3 sizes must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
  auto flat = makePopulation(10, 0.5, false);
  for (auto& g : flat.g) g[1] = 700;
  EXPECT_THROW(accumulate(flat).solve(plainFit(FitMode::Joint)), Error);
}

TEST(FitAccumulator, RequestsOutsideThePopulationWarnWithSizeAndRange) {
  const auto pop = makePopulation(30, 0.5, false);
  const Model model = accumulate(pop).solve(plainFit(FitMode::Joint));
  const double max = model.data().population.max[0];
  const auto warnings = rangeWarnings(model, {{"bust", max + 50}, {"waist", model.data().gRef[1]}});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("bust="), std::string::npos);
  EXPECT_NE(warnings[0].find("outside the population's range"), std::string::npos);
  char range[32];
  std::snprintf(range, sizeof range, "%.1f mm", max);
  EXPECT_NE(warnings[0].find(range), std::string::npos) << warnings[0];
  EXPECT_TRUE(rangeWarnings(model, {{"bust", model.data().population.mean[0]}}).empty());
}

TEST(FitAccumulator, UnknownSizeIsBadUsage) {
  const auto pop = makePopulation(30, 0.5, false);
  const Model model = accumulate(pop).solve(plainFit(FitMode::Joint));
  try {
    model.morph({{"shoe", 40}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadUsage);
    EXPECT_NE(std::string(e.what()).find("shoe"), std::string::npos);
  }
}

TEST(FitAccumulator, PredictUnsetFollowsThePopulationRegression) {
  const auto pop = makePopulation(80, 0.05, true);  // underbust ~= bust
  const Model model = accumulate(pop).solve(plainFit(FitMode::Joint));
  const std::vector<double> g = model.predictedSizeVector({{"bust", 960}});
  EXPECT_DOUBLE_EQ(g[0], 960);
  EXPECT_NEAR(g[1], 960, 2.0);
  EXPECT_DOUBLE_EQ(model.sizeVector({{"bust", 960}})[1], model.data().gRef[1]);
}

TEST(FitAccumulator, FieldsHaveOneValuePerVertex) {
  const auto pop = makePopulation(30, 0.5, false);
  const Model model = accumulate(pop).solve(plainFit(FitMode::Joint));
  EXPECT_EQ(model.factorMagnitude("waist").size(), model.vertexCount());
  EXPECT_EQ(model.factorAlongNormal("waist").size(), model.vertexCount());
  EXPECT_EQ(model.r2("hip").size(), model.vertexCount());
  EXPECT_NEAR(model.factorMagnitude("waist")[4], model.factor(4, 1).norm(), 1e-6);
}

}  // namespace
}  // namespace sf::shapefactor
