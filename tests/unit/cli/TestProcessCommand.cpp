// `shapefactor process` as a user runs it: outputs, report, batch behaviour.
#include "CliRunner.h"
#include "io/PlyWriter.h"
#include "io/ScanReader.h"
#include "phantom/PhantomScan.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using sf::test::contains;
using sf::test::runCli;

namespace {

class ProcessCommand : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("sf-process-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    sf::ScanOptions o;
    o.yawDeg = 40;
    o.seed = 3;
    scan_ = sf::makePhantomScan(sf::PhantomSizes{}, o);
    sf::io::writePly((dir_ / "good.scan.ply").string(), scan_.cloud);
    o.metres = true;
    o.yUp = true;
    sf::io::writePly((dir_ / "metres.scan.ply").string(), sf::makePhantomScan(sf::PhantomSizes{}, o).cloud);
    std::ofstream(dir_ / "garbage.ply") << "ply\nformat binary_little_endian 1.0\nelement vertex 900\n"
                                           "property float x\nproperty float y\nproperty float z\nend_header\n";
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static QString path(const std::string& name) { return QString::fromStdString((dir_ / name).string()); }
  static QJsonObject report(const std::string& name) {
    std::ifstream in(dir_ / name);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
  }

  static fs::path dir_;
  static sf::PhantomScan scan_;
};
fs::path ProcessCommand::dir_;
sf::PhantomScan ProcessCommand::scan_;

}  // namespace

TEST_F(ProcessCommand, WritesBodyReportAndPartsAndGoesOnPastABadScan) {
  const auto r = runCli({"process", path("good.scan.ply"), path("garbage.ply"), "--out", path("out"),
                         "--labels"});
  ASSERT_FALSE(r.crashed);
  EXPECT_EQ(r.exitCode, 3) << "bad data in the batch: exit 3\n" << r.err;
  EXPECT_TRUE(contains(r.err, "garbage.ply")) << r.err;
  EXPECT_TRUE(contains(r.err, "1 of 2 scans failed")) << r.err;

  const QJsonObject rep = report("out/good.scan.report.json");
  for (const char* key : {"landmarks", "scan_to_body", "units", "measurements", "levels", "parts",
                          "quality", "timings_ms"})
    EXPECT_TRUE(rep.contains(key)) << key;
  EXPECT_EQ(rep["units"].toString(), "mm");
  // Landmarks are in the scan's own frame: compare with the phantom's truth.
  const QJsonArray crotch = rep["landmarks"].toObject()["crotch"].toArray();
  const sf::Vec3 found(float(crotch[0].toDouble()), float(crotch[1].toDouble()), float(crotch[2].toDouble()));
  EXPECT_LT((found - scan_.truth.landmarksScan.crotch.position).norm(), 20.f);
  EXPECT_NEAR(rep["measurements"].toObject()["stature"].toDouble(),
              scan_.truth.measurements.get("stature").value(), 5.0);

  const sf::PointCloud body = sf::io::readScan(path("out/good.scan.body.ply").toStdString());
  EXPECT_EQ(int(body.size()), rep["mesh"].toObject()["vertices"].toInt());
  EXPECT_EQ(body.extraTypes.at("part"), "uchar");
  EXPECT_EQ(fs::file_size(dir_ / "out/good.scan.parts"), scan_.cloud.size());
  EXPECT_FALSE(fs::exists(dir_ / "out/garbage.report.json"));
}

TEST_F(ProcessCommand, SkipsFinishedScansUnlessForced) {
  const QStringList args{"process", path("good.scan.ply"), "--out", path("skip")};
  ASSERT_EQ(runCli(args).exitCode, 0);
  const auto again = runCli(args);
  EXPECT_EQ(again.exitCode, 0);
  EXPECT_TRUE(contains(again.err, "skipped")) << again.err;
  const auto forced = runCli(QStringList(args) << "--force");
  EXPECT_TRUE(contains(forced.err, "done")) << forced.err;
}

TEST_F(ProcessCommand, MetresAndYUpScansAreUnderstood) {
  const auto r = runCli({"process", path("metres.scan.ply"), "--out", path("m")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonObject rep = report("m/metres.scan.report.json");
  EXPECT_EQ(rep["units"].toString(), "m");
  EXPECT_NEAR(rep["measurements"].toObject()["stature"].toDouble(), 1650.0, 5.0);
}

TEST_F(ProcessCommand, ManualLandmarksFileOverridesDetection) {
  const sf::Landmarks& t = scan_.truth.landmarksScan;
  auto json = [](const sf::Vec3& p) { return QJsonArray{p.x(), p.y(), p.z()}; };
  const QJsonObject lm{{"left_armpit", json(t.leftArmpit.position)},
                       {"right_armpit", json(t.rightArmpit.position)},
                       {"crotch", json(t.crotch.position)}};
  std::ofstream(dir_ / "manual.json") << QJsonDocument(QJsonObject{{"landmarks", lm}}).toJson().toStdString();
  const auto r = runCli({"process", path("good.scan.ply"), "--out", path("manual"),
                         "--landmarks-file", path("manual.json")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonObject rep = report("manual/good.scan.report.json");
  EXPECT_TRUE(rep["landmark_confidence"].toObject()["manual"].toBool());
  const QJsonArray crotch = rep["landmarks"].toObject()["crotch"].toArray();
  EXPECT_NEAR(crotch[2].toDouble(), t.crotch.position.z(), 0.01);
}

// One number per size: a body file processed with another bust ring deficit
// says so, and `measure` of it reads the report's bust.
TEST_F(ProcessCommand, MeasureReadsTheBustABodyWasProcessedWith) {
  auto bust = [](const QJsonObject& o) { return o["measurements"].toObject()["bust"].toDouble(); };
  ASSERT_EQ(runCli({"process", path("good.scan.ply"), "--out", path("deficit-default")}).exitCode, 0);
  const auto r = runCli({"process", path("good.scan.ply"), "--out", path("deficit-2"),
                         "--measure.bust_ring_deficit=2"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const double reported = bust(report("deficit-2/good.scan.report.json"));
  EXPECT_NEAR(reported, bust(report("deficit-default/good.scan.report.json")) - 3.5, 0.01);
  const auto m = runCli({"measure", path("deficit-2/good.scan.body.ply"), "--json"});
  ASSERT_EQ(m.exitCode, 0) << m.err;
  EXPECT_NEAR(bust(QJsonDocument::fromJson(QByteArray::fromStdString(m.out)).object()), reported, 0.01);
}

// Parameters of the first steps and of the later ones all reach their step.
TEST_F(ProcessCommand, StepParametersReachTheFirstStepsAndTheLaterOnes) {
  ASSERT_EQ(runCli({"process", path("good.scan.ply"), "--out", path("plain")}).exitCode, 0);
  const auto r = runCli({"process", path("good.scan.ply"), "--out", path("tuned"),
                         "--clean.min_neighbours=0", "--measure.density=1.56"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonObject plain = report("plain/good.scan.report.json"), tuned = report("tuned/good.scan.report.json");
  const int strays = plain["removed"].toObject()["outliers"].toInt();
  EXPECT_GT(strays, 0) << "the phantom scan has stray points";
  EXPECT_EQ(tuned["removed"].toObject()["outliers"].toInt(), 0) << "min_neighbours=0 keeps every stray point";
  const auto mass = [](const QJsonObject& rep) { return rep["measurements"].toObject()["body_mass_kg"].toDouble(); };
  EXPECT_GT(mass(plain), 20.0);
  EXPECT_NEAR(mass(tuned), 1.5 * mass(plain), 0.01 * mass(plain)) << "1.5 times the default density";
  const auto bad = runCli({"process", path("good.scan.ply"), "--out", path("bad"), "--clean.no_such=1"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(contains(bad.err, "no_such")) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "good.scan.report.json"));
}

TEST_F(ProcessCommand, UsageErrorsExit2) {
  EXPECT_EQ(runCli({"process", path("good.scan.ply")}).exitCode, 2) << "no --out";
  EXPECT_EQ(runCli({"process", "--out", path("x")}).exitCode, 2) << "no scan";
  EXPECT_EQ(runCli({"process", path("good.scan.ply"), "--out", path("x"), "--units", "inch"}).exitCode, 2);
}
