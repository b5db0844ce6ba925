#include "grading/GradeRun.h"
#include "GradingTestModel.h"
#include "core/Error.h"
#include "io/ScanReader.h"
#include "grading/DelimitedText.h"
#include "grading/GradeTable.h"
#include "shapefactor/BodyFile.h"
#include "shapefactor/ModelFile.h"
#include "shapefactor/Morpher.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sf::grading {
namespace {

namespace fs = std::filesystem;
using test::gradingTestModel;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class GradeRun : public ::testing::Test {
protected:
  void SetUp() override {
    if (!gradingTestModel().model) GTEST_SKIP() << "no population data at " SF_SHARED_DATA_DIR;
    dir_ = (fs::temp_directory_path() / ("sf-grade-test-" + std::to_string(::getpid()))).string();
    fs::create_directories(dir_);
    const auto& t = gradingTestModel();
    if (!fs::exists(modelPath())) shapefactor::writeModel(modelPath(), *t.model);
    std::ofstream(dir_ + "/chart.csv") << "size;bust;stature;colour\n"
                                       << "S;" << t.bust - 30 << ";" << t.stature - 20 << ";red\n"
                                       << "M;" << t.bust << ";" << t.stature << ";\n"
                                       << "XL;" << t.bust + 100 << ";" << t.stature << ";blue\n"
                                       << "typo;50;" << t.stature << ";\n"
                                       << "gap;" << t.bust << ";;\n";
    request_.modelPath = modelPath();
    request_.tablePath = dir_ + "/chart.csv";
    request_.outDir = dir_ + "/out";
    request_.threads = 2;
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  std::string modelPath() const { return dir_ + "/model.ply"; }
  GradeSummary run() {
    std::ostringstream progress;
    return runGrade(request_, progress);
  }
  std::string dir_;
  GradeRequest request_;
};

TEST_F(GradeRun, OneCsvRowPerInputRowAndASummary) {
  const GradeSummary s = run();
  EXPECT_EQ(s.rows, 5);
  EXPECT_EQ(s.graded, 3);
  EXPECT_EQ(s.failed, 2);
  EXPECT_EQ(s.inRange, 2);
  EXPECT_EQ(s.failureReasons.at("implausible"), 1);
  EXPECT_EQ(s.failureReasons.at("missing"), 1);
  const std::string csv = readText(request_.outDir + "/grade.csv");
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header, "id,bust_requested,bust_achieved,bust_gap,stature_requested,stature_achieved,stature_gap,"
                    "max_gap,in_range,volume_l,flipped_triangles,status");
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].rfind("S,", 0), 0u);
  EXPECT_NE(rows[0].find(",1,"), std::string::npos);   // in range
  EXPECT_NE(rows[2].find(",0,"), std::string::npos);   // XL: out of range
  EXPECT_NE(rows[3].find("implausible: bust=50"), std::string::npos);
  EXPECT_NE(rows[4].find("missing: stature"), std::string::npos);
  const std::string json = readText(request_.outDir + "/grade.json");
  EXPECT_NE(json.find("\"rows_in_range\": 2"), std::string::npos);
  EXPECT_NE(json.find("\"gap_in_range\""), std::string::npos);
  EXPECT_FALSE(fs::exists(request_.outDir + "/S.body.ply"));  // --bodies none
}

// The rows of grade.csv by id.
std::map<std::string, GradeRow> csvRows(const std::string& path, const std::vector<std::string>& sizes) {
  std::map<std::string, GradeRow> rows;
  const auto records = splitRecords(readText(path), ',');
  for (size_t i = 1; i < records.size(); ++i)
    if (auto row = parseGradeCsvFields(records[i].fields, sizes)) rows[row->id] = *row;
  return rows;
}

TEST_F(GradeRun, BodiesAreWrittenPerGradedRowNamedAfterTheId) {
  request_.bodies = "ply";
  run();
  // achieved is what `measure` reads on the written file.
  const auto rows = csvRows(request_.outDir + "/grade.csv", gradingTestModel().model->sizes());
  for (const char* id : {"S", "XL"}) {
    const std::string path = request_.outDir + "/" + id + ".body.ply";
    const auto file = readBodyFile(path);
    ASSERT_TRUE(file) << path;
    const Measurements measured = shapefactor::measureBodyFile(*file, path);
    for (const auto& [size, achieved] : rows.at(id).achieved)
      EXPECT_NEAR(measured.get(size).value_or(-1), achieved, 0.002) << id << " " << size;
  }
  for (const char* id : {"S", "M", "XL"}) {
    const PointCloud body = io::readScan(request_.outDir + "/" + id + ".body.ply");
    EXPECT_EQ(body.points.size(), gradingTestModel().model->vertexCount()) << id;
    EXPECT_EQ(body.faces.size(), gradingTestModel().model->referenceMesh().faces.size());
    EXPECT_EQ(body.extra.count("part"), 1u);
  }
  EXPECT_FALSE(fs::exists(request_.outDir + "/typo.body.ply"));
  request_.bodies = "stl";
  request_.force = true;
  run();
  EXPECT_TRUE(fs::exists(request_.outDir + "/M.body.stl"));
}

// A model fit before the bust's ring deficit travelled (0 mm) writes morph
// files that say so: `measure` of one reads the bust the morph reported, not
// 5.5 mm more.
TEST_F(GradeRun, AMorphFileCarriesItsModelsBustRingDeficit) {
  shapefactor::ModelData old = gradingTestModel().model->data();
  old.bustRingDeficit = 0.0;
  const shapefactor::Model model(std::move(old));
  const shapefactor::MorphedBody body = model.morph({});
  const std::string path = dir_ + "/old-model-morph.body.ply";
  shapefactor::writeMorphFile(path, model, body);
  const Measurements fromFile = shapefactor::measureBodyFile(*readBodyFile(path), path);
  EXPECT_NEAR(*fromFile.get("bust"), *shapefactor::measureMorph(model, body).get("bust"), 0.002);
}

TEST_F(GradeRun, ASecondRunResumesAndForceRegrades) {
  request_.bodies = "ply";
  const GradeSummary first = run();
  EXPECT_EQ(first.resumed, 0);
  const std::string csv = readText(request_.outDir + "/grade.csv");
  const auto written = fs::last_write_time(request_.outDir + "/M.body.ply");

  const GradeSummary again = run();
  EXPECT_EQ(again.resumed, 5);
  EXPECT_EQ(readText(request_.outDir + "/grade.csv"), csv);
  EXPECT_EQ(fs::last_write_time(request_.outDir + "/M.body.ply"), written);

  fs::remove(request_.outDir + "/M.body.ply");  // a lost body is made again
  EXPECT_EQ(run().resumed, 4);
  EXPECT_TRUE(fs::exists(request_.outDir + "/M.body.ply"));

  request_.force = true;
  EXPECT_EQ(run().resumed, 0);
  EXPECT_EQ(readText(request_.outDir + "/grade.csv"), csv);
}

TEST_F(GradeRun, AKilledRunKeepsItsFinishedRowsOnly) {
  run();
  const std::string csv = readText(request_.outDir + "/grade.csv");
  // Cut the journal in the middle of its last row, as a kill during the write would.
  const std::string journal = request_.outDir + "/.grade-state";
  std::string text = readText(journal);
  text.resize(text.size() - 10);
  std::ofstream(journal, std::ios::binary | std::ios::trunc) << text;
  fs::remove(request_.outDir + "/grade.csv");
  EXPECT_EQ(run().resumed, 4);
  EXPECT_EQ(readText(request_.outDir + "/grade.csv"), csv);
}

TEST_F(GradeRun, OtherOptionsOrAnEditedTableRegradeEverything) {
  run();
  request_.closedLoop = true;
  EXPECT_EQ(run().resumed, 0);
  std::ofstream(request_.tablePath, std::ios::app) << "XS;" << gradingTestModel().bust - 40 << ";1600;\n";
  fs::last_write_time(request_.tablePath, fs::last_write_time(request_.tablePath) + std::chrono::seconds(2));
  const GradeSummary s = run();
  EXPECT_EQ(s.resumed, 0);
  EXPECT_EQ(s.rows, 6);
}

TEST_F(GradeRun, SizesWithoutAColumnArePredictedAndListed) {
  std::ofstream(request_.tablePath) << "id,bust,chest\nA," << gradingTestModel().bust + 10 << ",1\n";
  request_.columns = dir_ + "/map.json";
  std::ofstream(request_.columns) << R"({"chest": "underbust"})";
  const GradeSummary s = run();
  EXPECT_EQ(s.graded, 1);
  const std::string json = readText(request_.outDir + "/grade.json");
  EXPECT_NE(json.find("\"predicted_sizes\": [\n        \"stature\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"ignored_columns\": [\n        \"chest\""), std::string::npos) << json;
}

TEST_F(GradeRun, ImpossibleOptionsAreBadUsage) {
  request_.bodies = "fbx";
  try {
    run();
    FAIL() << "accepted --bodies fbx";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadUsage);
  }
}

}  // namespace
}  // namespace sf::grading
