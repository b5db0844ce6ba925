// Varied stances through the real pipeline (issue 10): arms abducted 10-50
// degrees from vertical and feet 0-35 cm apart. Phantoms over that grid and
// the ten public stance scans (../shared/data/stances) must reach the clean
// scans' figures: crotch/armpit median <= 8 mm, parts, bust/waist/hip mean
// <= 4 mm and max <= 9 mm, stature <= 3 mm (docs/landmarks.md, "Stances").
#include "GroundTruth.h"
#include "PipelineRunner.h"
#include "phantom/PhantomScan.h"
#include "report/BodyReport.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <thread>

namespace {

struct Figures {
  std::string name;
  double crotch = 0, left = 0, right = 0;  // 3D distance to the true landmark, mm
  double parts = 0;                         // share of body points with the true part
  std::map<std::string, double> sizeError;  // found - true, mm
  std::string error;                        // the pipeline's error, if it stopped
  sf::Vec3 crotchOff, leftOff, rightOff;    // found - true in the body frame (x her left, y back, z up)
};

const char* const kSizes[] = {"stature", "bust", "waist", "hip", "crotch_height"};

double partsAgreement(const std::vector<uint8_t>& found, const std::vector<uint8_t>& truth) {
  size_t same = 0;
  for (size_t i = 0; i < found.size() && i < truth.size(); ++i) same += found[i] == truth[i];
  return truth.empty() ? 0 : double(same) / double(truth.size());
}

double distance(const sf::BodyState& s, const sf::Landmark& found, const sf::Vec3& trueScanMm) {
  return double((s.frame->toScan(found.position) - trueScanMm).norm());
}

sf::Vec3 offset(const sf::BodyState& s, const sf::Landmark& found, const sf::Vec3& trueScanMm) {
  const Eigen::Matrix3f r = s.frame->scanToBody.topLeftCorner<3, 3>().cast<float>();
  return r * (s.frame->toScan(found.position) - trueScanMm);
}

// The landmark figures of a body whose truth is given in scan mm.
void landmarkFigures(const sf::BodyState& s, const sf::Vec3& crotch, const sf::Vec3& left,
                     const sf::Vec3& right, Figures& f) {
  f.crotch = distance(s, s.landmarks->crotch, crotch);
  f.left = distance(s, s.landmarks->leftArmpit, left);
  f.right = distance(s, s.landmarks->rightArmpit, right);
  f.crotchOff = offset(s, s.landmarks->crotch, crotch);
  f.leftOff = offset(s, s.landmarks->leftArmpit, left);
  f.rightOff = offset(s, s.landmarks->rightArmpit, right);
}

std::string phantomName(double armDeg, double feetMm) {
  char name[64];
  std::snprintf(name, sizeof name, "arms %2.0f deg, feet %3.0f mm", armDeg, feetMm);
  return name;
}

// One phantom in arm angle and stance, scanned like the public set (150k
// points, 0.7 mm noise, scanner holes) in a turned scanner frame.
Figures phantomFigures(sf::test::PipelineRunner& runner, double armDeg, std::optional<double> feetMm) {
  sf::ScanOptions o;
  o.shape.armAbductionDeg = armDeg;
  o.shape.stanceWidthMm = feetMm;
  o.yawDeg = 30;
  o.seed = 7;
  const sf::PhantomScan scan = sf::makePhantomScan(sf::PhantomSizes{}, o);
  sf::BodyState s;
  s.name = "phantom";
  s.scan = scan.cloud;
  runner.pipeline().run(s, "clean");
  const sf::Landmarks& t = scan.truth.landmarksScan;
  Figures f;
  f.name = feetMm ? phantomName(armDeg, *feetMm) : "default shape";
  landmarkFigures(s, t.crotch.position, t.leftArmpit.position, t.rightArmpit.position, f);
  f.parts = partsAgreement(sf::partsPerInputPoint(s), scan.truth.labels.labels);
  for (const char* size : kSizes)
    f.sizeError[size] = s.measurements->get(size).value_or(0) - scan.truth.measurements.get(size).value_or(0);
  return f;
}

Figures publicFigures(const sf::test::PipelineRunner& runner, const std::string& id) {
  const sf::test::GroundTruth gt = sf::test::loadGroundTruth(id, sf::test::stancesDir());
  const sf::BodyState s = runner.run(sf::test::stancesDir() + "/" + id + ".scan.ply");
  Figures f;
  f.name = id;
  landmarkFigures(s, gt.landmarksScanMm.at("crotch"), gt.landmarksScanMm.at("armpit_left"),
                  gt.landmarksScanMm.at("armpit_right"), f);
  f.parts = partsAgreement(sf::partsPerInputPoint(s), gt.parts);
  for (const char* size : kSizes)
    f.sizeError[size] = s.measurements->get(size).value_or(0) - gt.measurements.at(size);
  return f;
}

// Runs `count` evaluations on two threads (the machine's cores), keeping
// order; a body the pipeline refuses keeps its error.
std::vector<Figures> runAll(size_t count, const std::function<Figures(size_t)>& evaluate,
                            const std::function<std::string(size_t)>& nameOf) {
  std::vector<Figures> out(count);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < count; i = next++) {
      try {
        out[i] = evaluate(i);
      } catch (const std::exception& e) {
        out[i].name = nameOf(i);
        out[i].error = e.what();
      }
    }
  };
  std::thread helper(work);
  work();
  helper.join();
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct GirthBound {
  double mean = 4.0, max = 9.0;  // the issue's figures (ISO 20685), mm
};
using GirthBounds = std::map<std::string, GirthBound>;
const GirthBounds kIssueBounds = {{"bust", {}}, {"waist", {}}, {"hip", {}}};

// Prints every body and the summary, and checks the issue's figures; the
// share of points with their true part must reach meanParts on average and
// worstParts on every body.
void checkFigures(const char* set, const std::vector<Figures>& all, double meanPartsBound,
                  double worstPartsBound, const GirthBounds& girths = kIssueBounds) {
  std::vector<double> crotch, left, right;
  std::map<std::string, std::vector<double>> errors;
  double worstParts = 1, meanParts = 0;
  for (const Figures& f : all) {
    if (!f.error.empty()) {
      ADD_FAILURE() << set << " " << f.name << ": " << f.error;
      continue;
    }
    std::printf("[%s] %s | crotch %5.1f L %5.1f R %5.1f | parts %.2f%% | stature %+.1f bust %+.1f "
                "waist %+.1f hip %+.1f crotch_h %+.1f\n",
                set, f.name.c_str(), f.crotch, f.left, f.right, 100 * f.parts, f.sizeError.at("stature"),
                f.sizeError.at("bust"), f.sizeError.at("waist"), f.sizeError.at("hip"),
                f.sizeError.at("crotch_height"));
    auto xyz = [](const sf::Vec3& v) {
      char t[48];
      std::snprintf(t, sizeof t, "(%+.0f %+.0f %+.0f)", v.x(), v.y(), v.z());
      return std::string(t);
    };
    std::printf("[%s] %s | found - true (x y z): crotch %s L %s R %s\n", set, f.name.c_str(),
                xyz(f.crotchOff).c_str(), xyz(f.leftOff).c_str(), xyz(f.rightOff).c_str());
    crotch.push_back(f.crotch);
    left.push_back(f.left);
    right.push_back(f.right);
    worstParts = std::min(worstParts, f.parts);
    meanParts += f.parts;
    for (const auto& [size, e] : f.sizeError) errors[size].push_back(e);
  }
  meanParts /= double(std::max<size_t>(1, crotch.size()));
  std::printf("[%s] median crotch %.1f L %.1f R %.1f mm | parts mean %.2f%% worst %.2f%%\n", set,
              median(crotch), median(left), median(right), 100 * meanParts, 100 * worstParts);
  EXPECT_LE(median(crotch), 8.0);
  EXPECT_LE(median(left), 8.0);
  EXPECT_LE(median(right), 8.0);
  EXPECT_GE(meanParts, meanPartsBound);
  EXPECT_GE(worstParts, worstPartsBound);
  for (const auto& [size, v] : errors) {
    double sum = 0, worst = 0;
    for (double e : v) sum += std::abs(e), worst = std::max(worst, std::abs(e));
    const double mean = sum / double(v.size());
    std::printf("[%s] %-13s mean |err| %.2f max %.2f mm\n", set, size.c_str(), mean, worst);
    if (size == "stature") {
      EXPECT_LE(mean, 3.0);
    }
    if (const auto bound = girths.find(size); bound != girths.end()) {
      EXPECT_LE(mean, bound->second.mean) << size;
      EXPECT_LE(worst, bound->second.max) << size;
    }
  }
}

}  // namespace

// Every arm angle with every stance: 5 x 3 phantoms (about 8 s each on one core).
TEST(Stances, PhantomsOverArmAnglesAndStanceWidths) {
  const std::vector<double> arms = {10, 20, 30, 40, 50}, feet = {0, 150, 350};
  sf::test::PipelineRunner runner;
  const std::vector<Figures> all = runAll(
      arms.size() * feet.size(),
      [&](size_t i) { return phantomFigures(runner, arms[i / feet.size()], feet[i % feet.size()]); },
      [&](size_t i) { return phantomName(arms[i / feet.size()], feet[i % feet.size()]); });
  // The phantom's part borders are where its pieces meet, not skinning
  // borders: its default shape (arms 24 degrees, legs 4) is the reference.
  const Figures reference = phantomFigures(runner, 24.0, std::nullopt);
  std::printf("[phantom] reference: %s parts %.2f%%\n", reference.name.c_str(), 100 * reference.parts);
  checkFigures("phantom", all, reference.parts - 0.005, reference.parts - 0.015);
}

TEST(Stances, PublicStanceScans) {
  std::vector<std::string> ids;
  for (int i = 1; i <= 10; ++i) {
    char id[8];
    std::snprintf(id, sizeof id, "s%03d", i);
    ids.push_back(id);
  }
  const sf::test::PipelineRunner runner;
  const std::vector<Figures> all =
      runAll(ids.size(), [&](size_t i) { return publicFigures(runner, ids[i]); },
             [&](size_t i) { return ids[i]; });
  // The public population's figure (docs/landmarks.md): 98.21 %, worst 97.85 %.
  // The bust (s005's breasts are flat to 1 mm over 20 mm) and the hip (s002)
  // reach the issue's figures with their levels on the plateaus
  // (docs/measurements.md "Levels on flat profiles").
  const GirthBounds girths = kIssueBounds;
  checkFigures("stances", all, 0.978, 0.975, girths);
}
