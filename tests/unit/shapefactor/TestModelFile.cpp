#include "SyntheticPopulation.h"
#include "core/Error.h"
#include "io/PlyWriter.h"
#include "io/ScanReader.h"
#include "shapefactor/ModelFile.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <unistd.h>

namespace sf::shapefactor {
namespace {

namespace fs = std::filesystem;

class ModelFileTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sf-modelfile-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    path_ = (dir_ / "model.ply").string();
    const auto pop = test::makePopulation(30, 0.5, false);
    model_ = std::make_unique<Model>(test::accumulate(pop).solve(test::plainFit(FitMode::Joint)));
    writeModel(path_, *model_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }
  // Expects readModel to fail with BadInput naming `file` and saying `what`.
  void expectBadInput(const std::string& file, const std::string& what) {
    try {
      readModel(path_);
      FAIL() << "expected an error about " << what;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }

  // Replaces the number after "key": in the sidecar by `text`.
  void setSidecarNumber(const std::string& key, const std::string& text) {
    std::string json = readText(modelSidecarPath(path_));
    const size_t at = json.find("\"" + key + "\": ");
    ASSERT_NE(at, std::string::npos) << key;
    const size_t begin = at + key.size() + 4;
    const size_t end = json.find_first_of(",\n}", begin);
    json.replace(begin, end - begin, text);
    writeText(modelSidecarPath(path_), json);
  }
  static io::ReadOptions plyOptions() {
    io::ReadOptions options;
    options.units = io::UnitsChoice::Millimetres;
    options.minPoints = 3;
    return options;
  }

  fs::path dir_;
  std::string path_;
  std::unique_ptr<Model> model_;
};

TEST_F(ModelFileTest, RoundTripKeepsEverythingMorphNeeds) {
  EXPECT_EQ(modelSidecarPath(path_), (dir_ / "model.json").string());
  const Model back = readModel(path_);
  const ModelData &a = model_->data(), &b = back.data();
  EXPECT_EQ(b.mode, a.mode);
  EXPECT_EQ(b.sizes, a.sizes);
  EXPECT_EQ(b.gRef, a.gRef);
  EXPECT_EQ(b.population.covariance, a.population.covariance);
  EXPECT_EQ(b.population.min, a.population.min);
  EXPECT_EQ(b.members, a.members);
  EXPECT_EQ(b.layout.faces, a.layout.faces);
  EXPECT_EQ(b.layout.part, a.layout.part);
  EXPECT_EQ(b.layout.ringsPerPart, a.layout.ringsPerPart);
  EXPECT_EQ(b.factors, a.factors);  // floats stored as floats: exact
  EXPECT_EQ(b.r2PerSize, a.r2PerSize);
  EXPECT_EQ(b.residualRms, a.residualRms);
  const std::map<std::string, double> request{{"bust", 950}, {"hip", 1000}};
  const MorphedBody x = model_->morph(request), y = back.morph(request);
  EXPECT_EQ(x.vertices, y.vertices);
  EXPECT_EQ(x.landmarks.neck.position, y.landmarks.neck.position);
}

TEST_F(ModelFileTest, RoundTripKeepsTheSizeCalibrationAndLevels) {
  ModelData data = model_->data();
  const size_t m = data.sizes.size();
  data.calibration.offset.assign(m, 1.25);
  data.calibration.inverseJ.assign(m * m, 0.0);
  for (size_t k = 0; k < m; ++k) data.calibration.inverseJ[k * m + k] = 0.9;
  data.calibration.quadratic.assign(m * m * m, 1e-4);
  const Model calibrated(std::move(data));
  writeModel(path_, calibrated);
  const Model back = readModel(path_);
  EXPECT_EQ(back.data().calibration.offset, calibrated.data().calibration.offset);
  EXPECT_EQ(back.data().calibration.inverseJ, calibrated.data().calibration.inverseJ);
  EXPECT_EQ(back.data().calibration.quadratic, calibrated.data().calibration.quadratic);
  const std::map<std::string, double> request{{"bust", 950}};
  const MorphedBody x = calibrated.morph(request), y = back.morph(request);
  EXPECT_EQ(x.vertices, y.vertices);
  EXPECT_EQ(x.levels, y.levels);
  EXPECT_NE(x.vertices, model_->morph(request).vertices);  // the calibration moved the inputs
}

TEST_F(ModelFileTest, PlyCarriesNamedFactorProperties) {
  const std::string ply = readText(path_);
  for (const char* property : {"property float r_bust_x", "property float r_waist_z",
                               "property float r2_hip", "property float resid_rms",
                               "property uchar part", "element face"})
    EXPECT_NE(ply.find(property), std::string::npos) << property;
}

TEST_F(ModelFileTest, TruncatedPlyIsBadInputNamingIt) {
  const std::string ply = readText(path_);
  writeText(path_, ply.substr(0, ply.size() / 2));
  expectBadInput("model.ply", "");
}

TEST_F(ModelFileTest, OtherFormatVersionIsIncompatible) {
  std::string json = readText(modelSidecarPath(path_));
  const std::string current = "\"format_version\": " + std::to_string(kModelFormatVersion);
  const size_t at = json.find(current);
  ASSERT_NE(at, std::string::npos);
  json.replace(at, current.size(), "\"format_version\": 99");
  writeText(modelSidecarPath(path_), json);
  expectBadInput("model.json", "incompatible model format version 99");
}

TEST_F(ModelFileTest, CorruptOrMissingSidecarIsBadInput) {
  writeText(modelSidecarPath(path_), "{ not json");
  expectBadInput("model.json", "corrupt model sidecar");
  fs::remove(modelSidecarPath(path_));
  expectBadInput("model.json", "cannot open");
}

TEST_F(ModelFileTest, SidecarWhoseCountContradictsItsLayoutIsRejected) {
  setSidecarNumber("vertices", "12");
  expectBadInput("model.json", "vertex count 12 does not match its ring layout");
}

TEST_F(ModelFileTest, PlyOfAnotherModelIsRejected) {
  // A valid model PLY, but smaller than the sidecar's layout.
  PointCloud cloud = io::readScan(path_, plyOptions());
  cloud.points.resize(100);
  for (auto& [name, values] : cloud.extra) values.resize(100);
  cloud.faces = {{0, 1, 2}, {1, 2, 3}};
  io::writePly(path_, cloud);
  expectBadInput("model.ply", "the model PLY has 100 vertices, its sidecar says");
}

TEST_F(ModelFileTest, ParsingFromMemoryGivesTheSameModel) {
  const Model fromMemory =
      parseModel(readText(path_), "mem.ply", readText(modelSidecarPath(path_)), "mem.json");
  EXPECT_EQ(fromMemory.data().factors, model_->data().factors);
  EXPECT_EQ(fromMemory.referenceMesh().vertices, model_->referenceMesh().vertices);
  try {
    parseModel("ply\n", "mem.ply", readText(modelSidecarPath(path_)), "mem.json");
    FAIL() << "a broken PLY must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "mem.ply");
  }
}

// Counts that size or address memory: out of range or not integers is BadInput
// (these reached int conversions and a resize(size_t(-1)) before).
TEST_F(ModelFileTest, HostileLayoutNumbersAreBadInput) {
  const std::string original = readText(modelSidecarPath(path_));
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"vertices", "-1"}, {"vertices", "1e300"}, {"rays", "1e300"}, {"rays", "-64"},
           {"rays", "2.5"}, {"rays", "2147483647"}}) {
    writeText(modelSidecarPath(path_), original);
    setSidecarNumber(key, value);
    expectBadInput("model.json", "'" + key + "' must be an integer in");
  }
}

TEST_F(ModelFileTest, PartLabelsOutOfRangeAndNonFiniteFactorsAreBadInput) {
  const PointCloud good = io::readScan(path_, plyOptions());
  PointCloud cloud = good;
  cloud.extra["part"][5] = 9.f;
  io::writePly(path_, cloud);
  expectBadInput("model.ply", "'part' property holds 9");
  cloud = good;
  cloud.extra["r2"][7] = std::nanf("");
  io::writePly(path_, cloud);
  expectBadInput("model.ply", "property 'r2' holds a value that is not a number");
}

// The fuzz_model seeds (scripts/make-fuzz-seeds.py) must stay valid models, or
// the fuzzer starts from inputs the parser refuses at the first check.
TEST(ModelFileSeeds, FuzzSeedsAreValidModels) {
  const fs::path folder = fs::path(SF_TEST_SOURCE_DIR) / "fuzz" / "corpus" / "model";
  const std::string separator = "\n--- model.ply ---\n";  // as in tests/fuzz/FuzzModel.cpp
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    const size_t cut = bytes.find(separator);
    ASSERT_NE(cut, std::string::npos) << entry.path();
    const Model model = parseModel(std::string_view(bytes).substr(cut + separator.size()), "seed.ply",
                                   std::string_view(bytes).substr(0, cut), entry.path().string());
    EXPECT_EQ(model.vertexCount(), 30u);
    EXPECT_EQ(model.morph({{"bust", 950}}).vertices.size(), 30u);
    ++seeds;
  }
  EXPECT_GE(seeds, 2);
}

TEST_F(ModelFileTest, PlyWithoutFactorsIsRejected) {
  // A body mesh is a valid PLY, but not a model.
  PointCloud cloud;
  cloud.points = model_->referenceMesh().vertices;
  cloud.faces = model_->referenceMesh().faces;
  cloud.extra["part"] = std::vector<float>(cloud.points.size(), 1.f);
  cloud.extraTypes["part"] = "uchar";
  io::writePly(path_, cloud);
  expectBadInput("model.ply", "no vertex property 'r_bust_x'");
}

TEST_F(ModelFileTest, TheBustRingDeficitTravelsAndOldModelsKeepTheirs) {
  // Morphs are measured as the model's sizes were: a model fit before the
  // deficit travelled took its sizes without it.
  EXPECT_EQ(readModel(path_).data().bustRingDeficit, kBustRingDeficitMm);
  std::string json = readText(modelSidecarPath(path_));
  const size_t at = json.find("\"bust_ring_deficit_mm\"");
  ASSERT_NE(at, std::string::npos);
  json.erase(at, json.find('\n', at) - at + 1);  // a sidecar written before it travelled
  writeText(modelSidecarPath(path_), json);
  EXPECT_EQ(readModel(path_).data().bustRingDeficit, 0.0);
  writeModel(path_, *model_);
  setSidecarNumber("bust_ring_deficit_mm", "-3");
  expectBadInput("model.json", "bust_ring_deficit_mm");
}

}  // namespace
}  // namespace sf::shapefactor
