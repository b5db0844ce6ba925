// The figures of the shape-factor model on the 30 population bodies, processed
// by `shapefactor process` into a temporary folder: leave-one-out vertex
// errors (joint vs paper vs baseline), distance to the clean ground-truth
// surfaces, and requested vs achieved sizes with and without the closed loop.
#include "core/Error.h"
#include "shapefactor/BodyFile.h"
#include "shapefactor/FitAccumulator.h"
#include "shapefactor/FitShard.h"
#include "shapefactor/LeaveOneOut.h"
#include "shapefactor/ModelFile.h"
#include "shapefactor/SurfaceDistance.h"
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <fstream>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <unistd.h>

namespace sf::shapefactor {
namespace {

namespace fs = std::filesystem;
const std::string kData = SF_SHARED_DATA_DIR "/population";
const std::vector<std::string> kSizes = {"bust", "waist", "hip", "stature"};

class ModelPopulation : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = (fs::temp_directory_path() / ("sf-model-test-" + std::to_string(::getpid()))).string();
    fs::create_directories(dir_);
    const std::string command = std::string(SF_BINARY_DIR) + "/bin/shapefactor process " + kData +
                                "/f0*.scan.ply --out " + dir_ + " > " + dir_ + "/process.log 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "see " << dir_ << "/process.log";
    for (int i = 1; i <= 30; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "/f%03d.scan.body.ply", i);
      bodies_.push_back(loadPopulationBody(dir_ + name));
    }
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
    bodies_.clear();
  }
  static Model fitAll(FitMode mode, bool calibrate = true) {
    FitAccumulator sums(kSizes, bodies_.front().mesh);
    for (const PopulationBody& b : bodies_) sums.add(b.name, fitPoints(b), sizesOf(b, kSizes));
    FitOptions options;
    options.mode = mode;
    options.calibrateSizes = calibrate;
    return sums.solve(options);
  }
  static std::string dir_;
  static std::vector<PopulationBody> bodies_;
};
std::string ModelPopulation::dir_;
std::vector<PopulationBody> ModelPopulation::bodies_;

TEST_F(ModelPopulation, JointLeaveOneOutBeatsPaperAndBaseline) {
  ASSERT_EQ(bodies_.size(), 30u);
  EvaluationOptions options;
  options.sizes = kSizes;
  std::vector<double> truthModel(bodies_.size()), truthBaseline(bodies_.size());
  options.inspect = [&](size_t i, const MorphedBody& morph, const std::vector<Vec3>& baseline) {
    const std::string id = bodies_[i].name.substr(0, bodies_[i].name.find('.'));
    const SurfaceDistance truth(kData + "/" + id + ".mesh.ply", bodies_[i].scanToBody);
    truthModel[i] = truth.meanDistance(morph.vertices);
    truthBaseline[i] = truth.meanDistance(baseline);
  };
  const Evaluation joint = leaveOneOut(bodies_, options);
  options.fit.mode = FitMode::Paper;
  options.inspect = nullptr;
  const Evaluation paper = leaveOneOut(bodies_, options);
  double toTruth = 0, baselineToTruth = 0;
  for (size_t i = 0; i < bodies_.size(); ++i) {
    toTruth += truthModel[i] / double(bodies_.size());
    baselineToTruth += truthBaseline[i] / double(bodies_.size());
  }
  std::printf("LOO mean vertex error: joint %.2f mm (p95 %.2f), paper %.2f mm (p95 %.2f), "
              "baseline %.2f mm (p95 %.2f)\n",
              joint.meanError, joint.meanP95, paper.meanError, paper.meanP95, joint.meanBaseline,
              joint.meanBaselineP95);
  std::printf("LOO mean distance to the ground-truth surface: joint %.2f mm, baseline %.2f mm\n",
              toTruth, baselineToTruth);
  for (const auto& [name, gap] : joint.meanAbsSizeGap)
    std::printf("LOO joint mean |size gap| %s %.2f mm\n", name.c_str(), gap);
  EXPECT_LE(joint.meanError, 8.0);
  EXPECT_LT(joint.meanError, paper.meanError);
  EXPECT_LT(joint.meanError, joint.meanBaseline);
  EXPECT_LT(toTruth, baselineToTruth);
  EXPECT_LE(toTruth, 8.0);
}

// 20 requests drawn from the population's own size distribution (mean +
// Cholesky factor x z, |z| <= 1.5 per size), kept inside the observed range.
std::vector<std::map<std::string, double>> requestsInside(const Model& model) {
  const PopulationSizes& pop = model.data().population;
  const long m = long(pop.mean.size());
  const Eigen::Map<const Eigen::MatrixXd> cov(pop.covariance.data(), m, m);
  const Eigen::MatrixXd chol = cov.llt().matrixL();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> z(-1.5, 1.5);
  std::vector<std::map<std::string, double>> requests;
  while (requests.size() < 20) {
    Eigen::VectorXd draw(m);
    for (long k = 0; k < m; ++k) draw(k) = z(random);
    const Eigen::VectorXd g = chol * draw;
    std::map<std::string, double> request;
    bool inside = true;
    for (long k = 0; k < m; ++k) {
      const double v = pop.mean[size_t(k)] + g(k);
      inside = inside && v > pop.min[size_t(k)] && v < pop.max[size_t(k)];
      request[model.sizes()[size_t(k)]] = v;
    }
    if (inside) requests.push_back(request);
  }
  return requests;
}

struct Gaps {
  double openWorst = 0, openMean = 0, closedWorst = 0;
  int closedMet = 0, openMet = 0;  // requests with every size within 0.5 / 2 mm
  std::map<std::string, double> openWorstPerSize;
};

Gaps requestGaps(const Model& model) {
  Gaps gaps;
  const auto requests = requestsInside(model);
  for (const auto& request : requests) {
    MorphOptions options;
    const MorphOutcome open = morphToSizes(model, request, options);
    EXPECT_TRUE(open.warnings.empty());
    options.closedLoop = true;
    const MorphOutcome closed = morphToSizes(model, request, options);
    gaps.openWorst = std::max(gaps.openWorst, open.maxGap);
    gaps.openMean += open.maxGap / double(requests.size());
    gaps.closedWorst = std::max(gaps.closedWorst, closed.maxGap);
    gaps.closedMet += closed.maxGap <= 0.5;
    for (const auto& [name, value] : request)
      gaps.openWorstPerSize[name] = std::max(gaps.openWorstPerSize[name], std::abs(open.achieved.at(name) - value));
    gaps.openMet += open.maxGap <= 2.0;
  }
  return gaps;
}

// The quick path (carried levels, landmark heights, no level searches) reads
// the same numbers as measureMesh plus the carried girths.
TEST_F(ModelPopulation, QuickMorphMeasurementMatchesTheFullOne) {
  const Model model = fitAll(FitMode::Joint);
  const MorphedBody body = model.morph({{"bust", 900}, {"hip", 1000}});
  const BodyMesh& layout = model.referenceMesh();
  const std::vector<std::string> sizes = {"stature", "crotch_height", "bust", "underbust", "waist", "hip",
                                         "waist_navel"};
  const Measurements quick = measureAtLevels(body.vertices, layout, body.landmarks, body.levels, bodyMeshOptions(), sizes);
  const Measurements full = measureAtLevels(body.vertices, layout, body.landmarks, body.levels);
  for (const std::string& size : sizes) {
    ASSERT_TRUE(quick.get(size) && full.get(size)) << size;
    EXPECT_DOUBLE_EQ(*quick.get(size), *full.get(size)) << size;
  }
  EXPECT_FALSE(quick.get("hip_max"));  // searched sizes only on the full path
  EXPECT_TRUE(full.get("hip_max"));
}

// A bigger girth moves the torso surface outwards, a taller body moves the head up.
void expectFieldsPointTheRightWay(const Model& model) {
  const std::vector<uint8_t>& part = model.referenceMesh().part;
  for (const char* size : {"bust", "waist", "hip"}) {
    const std::vector<float> along = model.factorAlongNormal(size);
    double torso = 0;
    int count = 0;
    for (size_t v = 0; v < along.size(); ++v)
      if (part[v] == uint8_t(Part::Torso)) torso += along[v], ++count;
    EXPECT_GT(torso / count, 0.0) << size;
  }
  const std::vector<float> r2 = model.r2("stature"), magnitude = model.factorMagnitude("stature");
  double headR2 = 0, headMagnitude = 0;
  int count = 0;
  for (size_t v = 0; v < r2.size(); ++v)
    if (part[v] == uint8_t(Part::Head)) headR2 += r2[v], headMagnitude += magnitude[v], ++count;
  EXPECT_GT(headR2 / count, 0.9);  // head height is almost all stature
  EXPECT_NEAR(headMagnitude / count, 1.0, 0.15);
}

TEST_F(ModelPopulation, RequestedSizesAreAchieved) {
  expectFieldsPointTheRightWay(fitAll(FitMode::Joint));
  for (bool calibrate : {false, true}) {
    const Gaps gaps = requestGaps(fitAll(FitMode::Joint, calibrate));
    std::printf("20 requests (calibrated %d): worst gap open loop %.2f mm (mean per-request max %.2f), "
                "closed loop %.3f mm; within 2 mm open %d/20, within 0.5 mm closed %d/20\n", int(calibrate),
                gaps.openWorst, gaps.openMean, gaps.closedWorst, gaps.openMet, gaps.closedMet);
    for (const auto& [name, gap] : gaps.openWorstPerSize)
      std::printf("  open loop worst %s gap %.2f mm\n", name.c_str(), gap);
    if (!calibrate) continue;
    // Issue figures: every requested size within 2 mm open loop, 0.5 mm closed loop.
    EXPECT_EQ(gaps.openMet, 20);
    EXPECT_LE(gaps.openWorst, 2.0);
    EXPECT_EQ(gaps.closedMet, 20);
    EXPECT_LE(gaps.closedWorst, 0.5);
  }
}

// The split fit of `shapefactor fit --partial` + `--merge`: the shards go
// through their bytes, each shifted by its own first body.
Model fitInShards(const std::vector<PopulationBody>& bodies, const std::vector<size_t>& cuts) {
  const FitOptions options;  // what `shapefactor fit` uses
  std::optional<FitShard> all;
  for (size_t s = 0; s + 1 < cuts.size(); ++s) {
    FitAccumulator sums(kSizes, bodies.front().mesh, options.reference);
    for (size_t b = cuts[s]; b < cuts[s + 1]; ++b)
      sums.add(bodies[b].name, fitPoints(bodies[b]), sizesOf(bodies[b], kSizes));
    const FitShard shard = FitShard::parse(FitShard(std::move(sums), options).encode(), "shard");
    if (all) all->merge(shard, "shard");
    else all = shard;
  }
  return all->solve();
}

// Largest distance (mm) between the two models' morphs for the same request.
double morphDistance(const Model& a, const Model& b, const std::map<std::string, double>& request) {
  const MorphedBody ma = a.morph(request), mb = b.morph(request);
  double worst = 0;
  for (size_t v = 0; v < ma.vertices.size(); ++v)
    worst = std::max(worst, double((ma.vertices[v] - mb.vertices[v]).norm()));
  return worst;
}

TEST_F(ModelPopulation, SplitFitMergesIntoTheSingleFit) {
  const Model single = fitAll(FitMode::Joint);
  const std::map<std::string, double> far = requestsInside(single).front();
  for (const std::vector<size_t>& cuts : {std::vector<size_t>{0, 15, 30}, std::vector<size_t>{0, 10, 20, 30}}) {
    const Model merged = fitInShards(bodies_, cuts);
    const ModelData &a = single.data(), &b = merged.data();
    double points = 0, factors = 0;
    for (size_t p = 0; p < a.referencePoints.size(); ++p)
      points = std::max(points, double((a.referencePoints[p] - b.referencePoints[p]).norm()));
    for (size_t i = 0; i < a.factors.size(); ++i)
      factors = std::max(factors, double(std::fabs(a.factors[i] - b.factors[i])));
    const double morphs = std::max(morphDistance(single, merged, {}), morphDistance(single, merged, far));
    std::printf("%zu shards vs one fit: reference points %.2g mm, factors %.2g mm/mm, morphs %.2g mm\n",
                cuts.size() - 1, points, factors, morphs);
    EXPECT_LT(points, 0.01);
    EXPECT_LT(morphs, 0.01);
    EXPECT_LT(factors, 1e-4);
    EXPECT_EQ(b.members, a.members);
    EXPECT_EQ(b.population.count, 30);
  }
}

// One number per size (issue 11): a written morph, in every format, measures
// what morphToSizes reported for it, and a processed scan body what its
// report.json holds, for every size.
void expectSameSizes(const std::map<std::string, double>& expected, const Measurements& measured,
                     const std::string& what) {
  for (const auto& [name, value] : expected) {
    ASSERT_TRUE(measured.get(name)) << what << ": no " << name;
    EXPECT_NEAR(*measured.get(name), value, 0.5) << what << ": " << name;
  }
}

double largestDifference(const std::map<std::string, double>& expected, const Measurements& measured) {
  double worst = 0;
  for (const auto& [name, value] : expected) worst = std::max(worst, std::abs(*measured.get(name) - value));
  return worst;
}

TEST_F(ModelPopulation, MeasureOfAWrittenMorphReadsTheSizesMorphReported) {
  const Model model = fitAll(FitMode::Joint);
  double worst = 0;
  int files = 0;
  for (const auto& request : requestsInside(model)) {
    const MorphOutcome morph = morphToSizes(model, request);
    for (const char* ext : {"ply", "obj", "stl"}) {
      const std::string path = dir_ + "/morph." + ext;
      writeMorphFile(path, model, morph.body);
      const std::optional<BodyFile> file = readBodyFile(path);
      ASSERT_TRUE(file) << path;
      const Measurements measured = measureBodyFile(*file, path);
      expectSameSizes(morph.achieved, measured, path);
      worst = std::max(worst, largestDifference(morph.achieved, measured));
      ++files;
    }
  }
  std::printf("measure of %d written morphs (ply, obj, stl) vs morph's achieved: worst %.4f mm\n", files, worst);
}

// The paper drives its bodies by height, weight, bust and waist (issue 11):
// body_mass_kg is a size like the others in the fit, the morph and `measure`
// of the written file. Gaps: mm for lengths, kg for the mass.
TEST_F(ModelPopulation, HeightWeightBustWaistDriveTheModel) {
  const std::vector<std::string> sizes = {"stature", "body_mass_kg", "bust", "waist"};
  const Model model = fitBodies(bodies_, sizes, FitOptions{});
  double openWorst = 0, closedWorst = 0, massWorst = 0, measureWorst = 0;
  for (const auto& request : requestsInside(model)) {
    MorphOptions options;
    const MorphOutcome open = morphToSizes(model, request, options);
    EXPECT_TRUE(open.warnings.empty());
    for (const auto& [name, value] : request) {
      double& worst = name == "body_mass_kg" ? massWorst : openWorst;
      worst = std::max(worst, std::abs(open.achieved.at(name) - value));
    }
    options.closedLoop = true;
    closedWorst = std::max(closedWorst, morphToSizes(model, request, options).maxGap);
    const std::string path = dir_ + "/driven.ply";
    writeMorphFile(path, model, open.body);
    const Measurements measured = measureBodyFile(*readBodyFile(path), path);
    expectSameSizes(open.achieved, measured, path);
    measureWorst = std::max(measureWorst, largestDifference(open.achieved, measured));
  }
  std::printf("stature, body_mass_kg, bust, waist: 20 requests, open loop worst %.2f mm and %.3f kg, "
              "closed loop %.3f, measure vs morph %.4f\n", openWorst, massWorst, closedWorst, measureWorst);
  EXPECT_LE(openWorst, 2.0);
  EXPECT_LE(massWorst, 0.1);  // kg
  EXPECT_LE(closedWorst, 0.5);
}

// The bodies' density travels through the model into its morphs, so a morph
// weighs as a body of the population would.
TEST_F(ModelPopulation, TheBodiesDensityTravelsIntoTheMorphs) {
  std::vector<PopulationBody> bodies = bodies_;
  for (PopulationBody& b : bodies) {
    b.density = 1.1;
    b.sizes.values["body_mass_kg"] = *b.sizes.get("body_volume_l") * 1.1;
  }
  const std::vector<std::string> sizes = {"stature", "body_mass_kg"};
  const Model fitted = fitBodies(bodies, sizes, FitOptions{});
  const std::string modelPath = dir_ + "/dense-model.ply";
  writeModel(modelPath, fitted);
  const Model model = readModel(modelPath);
  EXPECT_DOUBLE_EQ(model.data().density, 1.1);
  const MorphOutcome morph = morphToSizes(model, {{"body_mass_kg", 62.0}});
  const std::string path = dir_ + "/dense-morph.ply";
  writeMorphFile(path, model, morph.body);
  const Measurements measured = measureBodyFile(*readBodyFile(path), path);
  EXPECT_NEAR(*measured.get("body_mass_kg"), *measured.get("body_volume_l") * 1.1, 1e-6);
  EXPECT_NEAR(*measured.get("body_mass_kg"), morph.achieved.at("body_mass_kg"), 0.01);

  bodies[3].density = 1.04;  // one body processed with another --density
  EXPECT_THROW(fitBodies(bodies, sizes, FitOptions{}), Error);
}

TEST_F(ModelPopulation, MeasureOfAProcessedBodyReadsItsReport) {
  double worst = 0;
  for (const PopulationBody& body : bodies_) {
    std::ifstream in(dir_ + "/" + body.name + ".report.json");
    const nlohmann::json report = nlohmann::json::parse(in);
    std::map<std::string, double> reported;
    for (const auto& [name, value] : report.at("measurements").items()) reported[name] = value.get<double>();
    expectSameSizes(reported, body.sizes, body.name);
    worst = std::max(worst, largestDifference(reported, body.sizes));
  }
  std::printf("measure of 30 processed bodies vs their report.json: worst %.4f mm\n", worst);
}

}  // namespace
}  // namespace sf::shapefactor
