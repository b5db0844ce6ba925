// `shapefactor grade` as a user runs it: the 30 public scans processed and
// fitted (bust, hip, stature), then the first 40 women of ANSUR II graded
// with --columns ansur, open and closed loop, with body files.
#include "CliRunner.h"
#include "io/ScanReader.h"
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sf {
namespace {

namespace fs = std::filesystem;
using test::runCli;

const QString kData = SF_SHARED_DATA_DIR;
constexpr int kRows = 40;

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string f; std::getline(cells, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

QJsonObject readJson(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return QJsonDocument::fromJson(QByteArray::fromStdString(text.str())).object();
}

struct GradeAnsur : ::testing::Test {
  static void SetUpTestSuite() {
    dir_ = (fs::temp_directory_path() / ("sf-grade-ansur-" + std::to_string(::getpid()))).string();
    fs::create_directories(dir_ + "/bodies");
    QStringList process = {"process"};
    for (int i = 1; i <= 30; ++i) process << kData + QString::asprintf("/population/f%03d.scan.ply", i);
    process << "--out" << QString::fromStdString(dir_ + "/bodies");
    const auto processed = runCli(process, {}, 600000);
    ASSERT_EQ(processed.exitCode, 0) << processed.err;
    QStringList fit = {"fit"};
    for (int i = 1; i <= 30; ++i) fit << QString::fromStdString(dir_) + QString::asprintf("/bodies/f%03d.scan.body.ply", i);
    fit << "--sizes" << "bust,hip,stature" << "--out" << QString::fromStdString(model());
    const auto fitted = runCli(fit, {}, 300000);
    ASSERT_EQ(fitted.exitCode, 0) << fitted.err;
    // The header and the first kRows women of the table.
    std::ifstream in(kData.toStdString() + "/ansur/ANSUR_II_FEMALE.csv");
    std::ofstream out(table());
    std::string line;
    for (int i = 0; i <= kRows && std::getline(in, line); ++i) out << line << "\n";
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  static std::string model() { return dir_ + "/model.ply"; }
  static std::string table() { return dir_ + "/ansur.csv"; }
  static test::CliResult grade(const std::string& out, QStringList extra) {
    QStringList args = {"grade", QString::fromStdString(model()), "--table", QString::fromStdString(table()),
                        "--columns", "ansur", "--out", QString::fromStdString(out)};
    return runCli(args + extra, {}, 300000);
  }
  // Worst max_gap over the rows in the population's range; checks the table's shape.
  static double worstInRangeGap(const std::string& csvPath, int& inRange) {
    const auto rows = readCsv(csvPath);
    EXPECT_EQ(rows.size(), size_t(kRows + 1));
    const auto& header = rows.front();
    const size_t maxGap = size_t(std::find(header.begin(), header.end(), "max_gap") - header.begin());
    const size_t range = size_t(std::find(header.begin(), header.end(), "in_range") - header.begin());
    double worst = 0;
    inRange = 0;
    for (size_t r = 1; r < rows.size(); ++r) {
      if (rows[r].size() <= range || rows[r][range] != "1") continue;
      ++inRange;
      worst = std::max(worst, std::stod(rows[r][maxGap]));
    }
    return worst;
  }
  static std::string dir_;
};
std::string GradeAnsur::dir_;

// ctest runs every TEST in a process of its own, each processing the 30 scans
// again (minutes under ASan): the three checks share one test.
void openLoopWithBodyFiles(const std::string& dir) {
  const std::string out = dir + "/open";
  const auto r = GradeAnsur::grade(out, {"--bodies", "ply"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  int inRange = 0;
  const double worst = GradeAnsur::worstInRangeGap(out + "/grade.csv", inRange);
  std::printf("open loop: %d of %d ANSUR rows in range, worst gap %.2f mm\n", inRange, kRows, worst);
  EXPECT_GE(inRange, kRows / 2);
  EXPECT_LE(worst, 2.0);  // the issue figure; docs/grading.md has the figures of the whole table
  const QJsonObject summary = readJson(out + "/grade.json");
  EXPECT_EQ(summary["rows"].toInt(), kRows);
  EXPECT_EQ(summary["graded"].toInt(), kRows);
  EXPECT_EQ(summary["columns"].toObject()["bust"].toString(), "chestcircumference");
  // achieved is what `shapefactor measure` reads on the written body file.
  const auto measured = runCli({"measure", QString::fromStdString(out + "/10037.body.ply"), "--json"}, {}, 60000);
  ASSERT_EQ(measured.exitCode, 0) << measured.err;
  const QJsonObject values =
      QJsonDocument::fromJson(QByteArray::fromStdString(measured.out)).object()["measurements"].toObject();
  const auto rows = readCsv(out + "/grade.csv");
  const auto& header = rows.front();
  for (const char* size : {"bust", "hip", "stature"}) {
    const size_t column = size_t(std::find(header.begin(), header.end(), std::string(size) + "_achieved") - header.begin());
    ASSERT_LT(column, header.size()) << size;
    EXPECT_NEAR(values[size].toDouble(-1), std::stod(rows[1][column]), 0.01) << size;  // row 1: SubjectId 10037
  }
  const PointCloud body = io::readScan(out + "/10037.body.ply");  // the table's first SubjectId
  EXPECT_GT(body.points.size(), 100000u);
  EXPECT_EQ(body.extra.count("part"), 1u);
}

void closedLoopMeetsInRangeRequestsToHalfAMillimetre(const std::string& dir) {
  const std::string out = dir + "/closed";
  const auto r = GradeAnsur::grade(out, {"--closed-loop", "--threads", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  int inRange = 0;
  const double worst = GradeAnsur::worstInRangeGap(out + "/grade.csv", inRange);
  std::printf("closed loop: %d rows in range, worst gap %.3f mm\n", inRange, worst);
  EXPECT_LE(worst, 0.5);
  EXPECT_FALSE(fs::exists(out + "/10037.body.ply"));  // --bodies none is the default
  const auto again = GradeAnsur::grade(out, {"--closed-loop"});
  EXPECT_EQ(again.exitCode, 0);
  EXPECT_EQ(readJson(out + "/grade.json")["resumed"].toInt(), kRows);
}

void noGradableRowIsExit3AndBadOptionsExit2(const std::string& dir) {
  const std::string bad = dir + "/bad.csv";
  std::ofstream(bad) << "id,bust,hip\na,50,1000\nb,,1000\nc,abc,1000\n";
  const auto r = runCli({"grade", QString::fromStdString(GradeAnsur::model()), "--table", QString::fromStdString(bad), "--out",
                         QString::fromStdString(dir + "/bad")}, {}, 60000);
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/bad/grade.csv"));  // the reasons are written all the same
  EXPECT_EQ(GradeAnsur::grade(dir + "/x", {"--bodies", "fbx"}).exitCode, 2);
  EXPECT_EQ(GradeAnsur::grade(dir + "/x", {"--threads", "0"}).exitCode, 2);
  EXPECT_EQ(runCli({"grade", QString::fromStdString(GradeAnsur::model())}, {}, 60000).exitCode, 2);
}

TEST_F(GradeAnsur, FortyWomenOpenLoopClosedLoopAndExitCodes) {
  {
    SCOPED_TRACE("open loop with PLY bodies");
    openLoopWithBodyFiles(dir_);
  }
  {
    SCOPED_TRACE("closed loop");
    closedLoopMeetsInRangeRequestsToHalfAMillimetre(dir_);
  }
  {
    SCOPED_TRACE("exit codes");
    noGradableRowIsExit3AndBadOptionsExit2(dir_);
  }
}

}  // namespace
}  // namespace sf
