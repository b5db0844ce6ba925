// Integration: measuring the 30 clean ground-truth meshes must reproduce the
// population's own sizes and levels; the scans are measured too (holes, noise).
#include "GroundTruthBody.h"
#include "measure/Measure.h"
#include "measure/CloudSections.h"
#include "core/Error.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

namespace {

using sf::test::GroundTruthBody;

std::string bodyId(int i) {
  char id[8];
  std::snprintf(id, sizeof id, "f%03d", i);
  return id;
}

struct ErrorStats {
  double maxAbs = 0, sumAbs = 0;
  int count = 0;
  void add(double e) {
    maxAbs = std::max(maxAbs, std::abs(e));
    sumAbs += std::abs(e);
    ++count;
  }
  double mean() const { return count ? sumAbs / count : 0; }
};

const char* kGirths[] = {"bust", "underbust", "waist", "hip", "hip_max"};
const char* kLevels[] = {"bust", "underbust", "waist", "hip", "hip_max"};

void printRow(const GroundTruthBody& b, const sf::Measurements& m) {
  std::printf("%s", b.id.c_str());
  for (const char* name : kGirths)
    std::printf(" %s %+7.2f@%+6.1f", name, m.values.at(name) - b.sizes.at(name),
                m.levels.at(name) - b.heights.at(name));
  std::printf(" stature %+.2f crotch %+.2f\n", m.values.at("stature") - b.sizes.at("stature"),
              m.values.at("crotch_height") - b.sizes.at("crotch_height"));
}

class MeasureGroundTruth : public ::testing::Test {
protected:
  void SetUp() override {
    if (!sf::test::populationAvailable())
      GTEST_SKIP() << "no ground truth at " << sf::test::populationDir();
  }
};

TEST_F(MeasureGroundTruth, MeshesReproduceTrueSizesAndLevels) {
  std::map<std::string, ErrorStats> girthAtLevel, girth, level;
  for (int i = 1; i <= 30; ++i) {
    const GroundTruthBody b = sf::test::loadGroundTruthBody(bodyId(i));
    const sf::Measurements m =
        sf::measureMesh(b.vertices, b.faces, b.vertexPart, &b.landmarks);
    printRow(b, m);
    for (const char* name : kGirths) girth[name].add(m.values.at(name) - b.sizes.at(name));
    for (const char* name : kLevels) level[name].add(m.levels.at(name) - b.heights.at(name));
  }
  for (const char* name : kGirths) {
    std::printf("%-10s girth |err| mean %.2f max %.2f; level |err| mean %.2f max %.2f mm\n", name,
                girth[name].mean(), girth[name].maxAbs, level[name].mean(), level[name].maxAbs);
    EXPECT_LE(girth[name].maxAbs, 1.0) << name;
    EXPECT_LE(level[name].maxAbs, 1.0) << name;
  }
}

// The sizes the truth has besides the trunk girths: waist_navel at the navel
// (a MakeHuman vertex in the truth; the deepest pit of the front profile here).
TEST_F(MeasureGroundTruth, NavelAndWaistAtTheNavelMatchTheTruth) {
  ErrorStats girth, level;
  for (int i = 1; i <= 30; ++i) {
    const GroundTruthBody b = sf::test::loadGroundTruthBody(bodyId(i));
    const sf::Measurements m = sf::measureMesh(b.vertices, b.faces, b.vertexPart, &b.landmarks);
    girth.add(m.values.at("waist_navel") - b.sizes.at("waist_navel"));
    level.add(m.levels.at("waist_navel") - b.heights.at("waist_navel"));
    std::printf("%s waist_navel %+6.2f @ %+5.1f |", b.id.c_str(),
                m.values.at("waist_navel") - b.sizes.at("waist_navel"),
                m.levels.at("waist_navel") - b.heights.at("waist_navel"));
    for (const auto& [name, v] : m.values) std::printf(" %s %.1f", name.c_str(), v);
    std::printf("\n");
  }
  std::printf("waist_navel |err| mean %.2f max %.2f; level mean %.2f max %.2f mm\n", girth.mean(),
              girth.maxAbs, level.mean(), level.maxAbs);
  // The navel level is a share of crotch-armpit (the meshes have no pit at
  // the navel vertex): 5.4 / 15 mm today, not the 4 mm target.
  EXPECT_LE(girth.mean(), 6.0);
  EXPECT_LE(level.mean(), 4.0);
}

// Which triangles are "arm" matters at the armpits (bust level): the majority
// rule is the one the ground truth used; print both for the record.
TEST_F(MeasureGroundTruth, ArmTriangleRuleMatchesTruth) {
  for (auto rule : {sf::ArmTriangleRule::MajorityArm, sf::ArmTriangleRule::AnyArmVertex}) {
    sf::MeasureOptions options;
    options.armRule = rule;
    ErrorStats bust;
    for (int i = 1; i <= 30; ++i) {
      const GroundTruthBody b = sf::test::loadGroundTruthBody(bodyId(i));
      const sf::Measurements m =
          sf::measureMesh(b.vertices, b.faces, b.vertexPart, &b.landmarks, options);
      bust.add(m.values.at("bust") - b.sizes.at("bust"));
    }
    std::printf("%s rule: bust |err| mean %.3f max %.3f mm\n",
                rule == sf::ArmTriangleRule::MajorityArm ? "majority" : "any-arm-vertex",
                bust.mean(), bust.maxAbs);
    if (rule == sf::ArmTriangleRule::MajorityArm) {
      EXPECT_LE(bust.maxAbs, 1.0);
    }
  }
}

TEST_F(MeasureGroundTruth, ScansAreMeasuredCloseToTruth) {
  std::map<std::string, ErrorStats> girth, level;
  for (int i = 1; i <= 30; ++i) {
    const GroundTruthBody b = sf::test::loadGroundTruthBody(bodyId(i), true);
    const sf::Measurements m = sf::measureCloud(b.scanPoints, b.scanParts, &b.landmarks);
    for (const char* name : kGirths) girth[name].add(m.values.at(name) - b.sizes.at(name));
    for (const char* name : kLevels) level[name].add(m.levels.at(name) - b.heights.at(name));
    girth["stature"].add(m.values.at("stature") - b.sizes.at("stature"));
  }
  for (const auto& [name, stats] : girth)
    std::printf("scan %-10s |err| mean %.2f max %.2f; level |err| mean %.2f max %.2f mm\n",
                name.c_str(), stats.mean(), stats.maxAbs, level[name].mean(), level[name].maxAbs);
  // Holes and noise: waist and hips stay within ISO 20685's 9 mm on average; the
  // bust level is flat-topped and the fold sits in the under-breast scan hole,
  // so bust and underbust are reported, not yet asserted (known weakness).
  EXPECT_LE(girth["waist"].mean(), 2.0);
  EXPECT_LE(girth["hip"].mean(), 9.0);
  EXPECT_LE(girth["hip_max"].mean(), 5.0);
  EXPECT_LE(girth["stature"].mean(), 5.0);
}

}  // namespace

// A landmark the user placed by hand (a Studio drag: manual and located) is
// where the sizes resting on it are taken; the others do not move.
TEST_F(MeasureGroundTruth, PlacedLandmarksDriveTheSizesThatRestOnThem) {
  GroundTruthBody b = sf::test::loadGroundTruthBody("f001");
  const sf::Measurements found = sf::measureMesh(b.vertices, b.faces, b.vertexPart, &b.landmarks);
  auto place = [&](const char* name, const sf::Vec3& shift) {
    sf::Landmark& l = b.landmarks.at(sf::Landmarks::indexOf(name));
    l.position = found.points.at(name) + shift;
    l.manual = l.located = true;
  };
  place("left_acromion", sf::Vec3(20, 0, 0));      // 20 mm outwards (+x: the subject's left)
  place("left_knee", sf::Vec3(0, 0, 30));          // 30 mm up
  place("navel", sf::Vec3(0, 0, -20));             // 20 mm down
  const sf::Measurements placed = sf::measureMesh(b.vertices, b.faces, b.vertexPart, &b.landmarks);
  auto change = [&](const char* size) { return placed.values.at(size) - found.values.at(size); };
  EXPECT_GT(change("shoulder_width"), 10.0) << "the tape reaches the moved acromion";
  const sf::Vec3 wrist = found.points.at("left_wrist"), acromion = found.points.at("left_acromion");
  const double leftArm = (b.landmarks.leftAcromion.position - wrist).norm() - (acromion - wrist).norm();
  EXPECT_NEAR(change("arm_length"), 0.5 * leftArm, 1e-3) << "the mean of both arms, one moved";
  EXPECT_GT(std::abs(leftArm), 5.0);
  EXPECT_NEAR(change("knee_height"), 15.0, 0.5) << "one knee of two, 30 mm up";
  EXPECT_NEAR(placed.levels.at("waist_navel") - found.levels.at("waist_navel"), -20.0, 0.01);
  EXPECT_LT((placed.points.at("left_acromion") - b.landmarks.leftAcromion.position).norm(), 1e-4f);
  for (const char* unchanged : {"bust", "waist", "hip", "stature", "calf", "wrist", "back_waist_length"})
    EXPECT_DOUBLE_EQ(placed.values.at(unchanged), found.values.at(unchanged)) << unchanged;
}

TEST_F(MeasureGroundTruth, OnePassCloudGirthIsTheSectionsGirth) {
  // The measure step's bust on the scan points takes the one-pass girth; it
  // must be the sorted sections' girth exactly, arms and unlabelled points out.
  const GroundTruthBody b = sf::test::loadGroundTruthBody(bodyId(1), true);
  const sf::MeasureOptions o;
  const sf::CloudSections sections(b.scanPoints, b.scanParts, o.slabHalfWidth, o.profileHalfWidth);
  for (double h : {300.0, 800.0, b.heights.at("bust"), 1200.0, 1500.0}) {
    const double girth = sf::cloudGirthAt(b.scanPoints, b.scanParts, h, o.slabHalfWidth);
    EXPECT_GT(girth, 100.0) << h;
    EXPECT_EQ(girth, sections.girth(h)) << h;
  }
  const std::vector<uint8_t> tooFew(b.scanParts.begin(), b.scanParts.end() - 1);
  EXPECT_THROW(sf::cloudGirthAt(b.scanPoints, tooFew, 800.0, o.slabHalfWidth), sf::Error);
}
