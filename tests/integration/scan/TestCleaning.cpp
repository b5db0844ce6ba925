// The clean step on public scans with what real scanners also capture added
// (floor, turntable, flying pixels, a column, more noise): landmarks, parts
// and sizes must stay within the clean-scan figures, and the added points
// must be the ones removed (docs/cleaning.md, issue figures).
#include "DegradedVariants.h"
#include "GroundTruth.h"
#include "NoisyPhantom.h"
#include "PipelineRunner.h"
#include "phantom/PhantomScan.h"
#include "phantom/ScanDegrader.h"
#include "bodyfile/BodyFile.h"
#include "report/BodyReport.h"
#include "shapefactor/BodyFile.h"
#include <gtest/gtest.h>
#include <cstdlib>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <thread>

namespace {

using sf::PointCause;

using Variant = sf::test::DegradedVariant;
const auto variants = sf::test::degradedVariants;

struct Result {
  double crotch = 0, left = 0, right = 0, parts = 0;
  std::map<std::string, double> sizeError;
  size_t added = 0, addedRemoved = 0, body = 0, bodyRemoved = 0;
  double noise = 0;
  double hipLevel = 0;  // measured minus true hip height, mm
  double bodyFileGap = 0;  // largest |measure of the written body file - the report's size|
  std::string failure;     // the pipeline's error on this body; empty when it ran
};

// One number per size (issue 11): the body file `process` writes measures
// what the report says, floor-plane heights included.
double bodyFileGap(const sf::BodyState& s, const std::string& path) {
  sf::writeBodyFile(path, *s.mesh, sf::bodyFileMeta(s));
  const sf::Measurements again = sf::shapefactor::measureBodyFile(*sf::readBodyFile(path), path);
  std::filesystem::remove(path);
  double gap = 0;
  for (const auto& [name, value] : s.measurements->values) gap = std::max(gap, std::abs(*again.get(name) - value));
  return gap;
}

Result evaluate(sf::test::PipelineRunner& runner, const std::string& id, const Variant& v) {
  const sf::test::GroundTruth gt = sf::test::loadGroundTruth(id);
  const sf::Vec3d floorPoint = sf::test::canonicalToScan(gt, sf::Vec3::Zero()).cast<double>();
  const sf::DegradedScan degraded =
      sf::degradeScan(gt.scan, gt.upInScan.cast<double>(), floorPoint, v.options);
  sf::BodyState s;
  s.name = id;
  s.scan = degraded.cloud;
  s.scan.sourcePath = id + " (" + v.name + ")";
  runner.pipeline().run(s, "clean");
  Result r;
  const std::vector<uint8_t> parts = sf::partsPerInputPoint(s);
  size_t same = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const bool removed = parts[i] == sf::kNotBodyPart;
    if (degraded.truth[i] == uint8_t(PointCause::Body)) {
      ++r.body;
      r.bodyRemoved += removed;
      same += parts[i] == gt.parts[i];
    } else {
      ++r.added;
      r.addedRemoved += removed;
    }
  }
  r.parts = double(same) / double(r.body);
  auto err = [&](const sf::Landmark& l, const char* name) {
    return double((s.frame->toScan(l.position) - gt.landmarksScanMm.at(name)).norm());
  };
  r.crotch = err(s.landmarks->crotch, "crotch");
  r.left = err(s.landmarks->leftArmpit, "armpit_left");
  r.right = err(s.landmarks->rightArmpit, "armpit_right");
  for (const char* size : {"stature", "bust", "waist", "hip", "crotch_height"})
    r.sizeError[size] = s.measurements->get(size).value_or(0) - gt.measurements.at(size);
  r.noise = s.cleaning->noiseMm;
  r.hipLevel = s.measurements->get("hip_height").value_or(0) - gt.heights.at("hip");
  r.bodyFileGap = bodyFileGap(s, (std::filesystem::temp_directory_path() /
                                  ("sf-cleaning-" + id + "-" + std::to_string(::getpid()) + ".body.ply")).string());
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
double meanAbs(const std::vector<double>& v) {
  double s = 0;
  for (double e : v) s += std::abs(e);
  return v.empty() ? 0 : s / double(v.size());
}
double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double e : v) m = std::max(m, std::abs(e));
  return m;
}

// Six of the thirty public scans keep the test's time down.
// SF_CLEANING_ALL_SCANS=1 takes all thirty (a few minutes; for the figures of
// docs/cleaning.md, where the landmark medians are the over 30 scans).
const std::vector<std::string> kIds = [] {
  if (!std::getenv("SF_CLEANING_ALL_SCANS"))
    return std::vector<std::string>{"f001", "f006", "f011", "f016", "f021", "f026"};
  std::vector<std::string> all;
  for (int i = 1; i <= 30; ++i) all.push_back((i < 10 ? "f00" : "f0") + std::to_string(i));
  return all;
}();

}  // namespace

class CleaningOnPublicScans : public ::testing::TestWithParam<size_t> {};

TEST_P(CleaningOnPublicScans, FiguresHoldAndAddedPointsAreRemoved) {
  const Variant v = variants()[GetParam()];
  sf::test::PipelineRunner runner;
  std::vector<Result> results(kIds.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < kIds.size(); i = next++) {
      try {
        results[i] = evaluate(runner, kIds[i], v);
      } catch (const std::exception& e) {  // reported below, not thrown out of the helper thread
        results[i].failure = e.what();
      }
    }
  };
  std::thread helper(work);
  work();
  helper.join();
  for (size_t i = 0; i < kIds.size(); ++i)
    ASSERT_TRUE(results[i].failure.empty()) << v.name << " " << kIds[i] << ": " << results[i].failure;

  std::vector<double> crotch, left, right;
  std::map<std::string, std::vector<double>> sizes;
  size_t added = 0, addedRemoved = 0, body = 0, bodyRemoved = 0;
  double worstParts = 1;
  for (size_t i = 0; i < kIds.size(); ++i) {
    const Result& r = results[i];
    std::printf("[%s] %s crotch %5.1f L %5.1f R %5.1f | parts %.2f%% | bust %+.1f waist %+.1f hip "
                "%+.1f (level %+.0f) stature %+.1f crotch_h %+.1f | removed %zu/%zu added, %zu/%zu body | noise %.2f\n",
                v.name, kIds[i].c_str(), r.crotch, r.left, r.right, 100 * r.parts,
                r.sizeError.at("bust"), r.sizeError.at("waist"), r.sizeError.at("hip"), r.hipLevel,
                r.sizeError.at("stature"), r.sizeError.at("crotch_height"), r.addedRemoved, r.added,
                r.bodyRemoved, r.body, r.noise);
    crotch.push_back(r.crotch);
    left.push_back(r.left);
    right.push_back(r.right);
    for (const auto& [k, e] : r.sizeError) sizes[k].push_back(e);
    added += r.added;
    addedRemoved += r.addedRemoved;
    body += r.body;
    bodyRemoved += r.bodyRemoved;
    worstParts = std::min(worstParts, r.parts);
  }
  const double addedShare = added ? double(addedRemoved) / double(added) : 1.0;
  const double bodyShare = double(bodyRemoved) / double(body);
  std::printf("[%s] median crotch %.1f L %.1f R %.1f | worst parts %.2f%% | removed %.2f%% of added, "
              "%.3f%% of body\n",
              v.name, median(crotch), median(left), median(right), 100 * worstParts,
              100 * addedShare, 100 * bodyShare);
  for (const auto& [k, e] : sizes)
    std::printf("[%s] %-13s mean |err| %.2f max %.2f mm\n", v.name, k.c_str(), meanAbs(e), maxAbs(e));
  // Landmarks: the median 8 mm is over all 30 scans; these six reach
  // 5.3 / 10.5 / 8.2 mm when clean, so each variant is held to its clean run.
  static const std::map<std::string, double> kClean = {{"crotch", 5.5}, {"left", 10.9}, {"right", 8.3}};
  const bool noisy = v.options.extraNoiseMm > 0;
  // With 2 mm of noise the crotch apex moves 2 mm (7.5 mm): within the 8.
  EXPECT_LE(median(crotch), noisy ? 8.0 : kClean.at("crotch") + 1.0);
  EXPECT_LE(median(left), kClean.at("left") + 1.5);
  EXPECT_LE(median(right), kClean.at("right") + 1.5);
  EXPECT_GE(worstParts, 0.95);
  // The figures for every girth on every variant. The hip and bust
  // levels on a flat back or breast front are taken on their plateaus (the
  // single extreme jumped from hump to hump with noise: f001's hip read +21
  // mm), the bust from the body mesh (the points' hull grew with noise;
  // docs/measurements.md "Levels on flat profiles").
  for (const char* g : {"bust", "waist", "hip"}) {
    EXPECT_LE(meanAbs(sizes[g]), 4.0) << g;
    EXPECT_LE(maxAbs(sizes[g]), 9.0) << g;
  }
  EXPECT_LE(meanAbs(sizes["stature"]), 3.0);
  // Heights from the floor plane, not from the soles the floor's band took.
  EXPECT_LE(meanAbs(sizes["crotch_height"]), 3.0);
  EXPECT_GE(addedShare, 0.90);
  EXPECT_LE(bodyShare, 0.005);
  for (size_t i = 0; i < kIds.size(); ++i) EXPECT_LE(results[i].bodyFileGap, 0.01) << kIds[i];  // float round-off only
}

INSTANTIATE_TEST_SUITE_P(Variants, CleaningOnPublicScans, ::testing::Range<size_t>(0, variants().size()),
                         [](const auto& info) {
                           std::string n = variants()[info.param].name;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// The noise range from 0.3 mm (below the public scans') to 2 mm, on
// the phantom (its noise is a parameter) with a floor and 2 % flying pixels:
// every girth within the 9 mm, and no size drifting from the
// phantom's figure at the public scans' 0.7 mm by more than 1.5 mm: girths
// must not grow with the noise (the points' hull made the bust +3.1 -> +6.7
// mm from 0.7 to 2.0 mm; the body mesh's bust moves 0.5 mm). (Its crotch sits
// about 2 mm high at every noise level: the phantom's vault, not the noise.)
TEST(CleaningOnThePhantom, SizesHoldFromLowToHighNoise) {
  sf::test::PipelineRunner runner;
  const std::vector<const char*> sizes = {"bust", "waist", "hip", "stature", "crotch_height"};
  std::map<double, std::map<std::string, double>> error;
  std::printf("phantom noise | bust waist hip stature crotch_h (error, mm) | noise read\n");
  for (double sigma : {0.3, 0.7, 1.2, 2.0}) {
    const auto [phantom, degraded] = sf::test::noisyPhantomWithFloor(sigma);
    sf::BodyState s;
    s.name = "phantom";
    s.scan = degraded.cloud;
    s.scan.sourcePath = "phantom (noise " + std::to_string(sigma) + ")";
    runner.pipeline().run(s, "clean");
    std::printf("%.1f mm |", sigma);
    for (const char* size : sizes) {
      error[sigma][size] =
          s.measurements->get(size).value_or(0) - phantom.truth.measurements.get(size).value_or(0);
      std::printf(" %+.1f", error[sigma][size]);
    }
    std::printf(" | %.2f\n", s.cleaning->noiseMm);
  }
  for (const auto& [sigma, e] : error)
    for (const char* size : sizes) {
      const bool height = std::string(size) == "stature" || std::string(size) == "crotch_height";
      const double drift = e.at(size) - error.at(0.7).at(size);
      if (!height) {
        EXPECT_LE(std::abs(e.at(size)), 9.0) << size << " at noise " << sigma;
      }
      EXPECT_LE(std::abs(drift), 1.5) << size << " at noise " << sigma << " vs 0.7";
    }
}
