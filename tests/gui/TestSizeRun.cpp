// Model > Open size chart: the size-run tab grades a chart with the current
// model off the GUI thread (progress, cancel), shows the graded bodies side by
// side (front or side), their tape lines nested at bust, waist and hip, and a
// requested vs achieved table, and exports both figures at the exact size.
// One processed population scan and the one-size radial bust model made from
// it (the bust grows about 1:1 with the request).
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PipelineRunner.h"
#include "SizeRunTab.h"
#include "StudioSession.h"
#include "VtkView.h"
#include "core/Error.h"
#include "shapefactor/ModelFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProgressBar>
#include <QSettings>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <QTextStream>
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::studio;

namespace {

QString tempPath(const QString& name) {
  return QDir::tempPath() + "/sf-gui-sizerun-" + QString::number(QCoreApplication::applicationPid()) + "-" + name;
}

QString writeChart(const QString& name, const QString& text) {
  const QString path = tempPath(name);
  QFile file(path);
  if (file.open(QIODevice::WriteOnly)) QTextStream(&file) << text;
  return path;
}

// Runs of image columns with foreground (non-white) pixels above the bottom
// eighth (the labels): one per body of a line-up.
int foregroundColumnRuns(const QImage& image) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  int runs = 0;
  bool inside = false;
  for (int x = 0; x < rgb.width(); ++x) {
    bool any = false;
    for (int y = 0; y < rgb.height() * 7 / 8 && !any; ++y) {
      const QRgb p = rgb.pixel(x, y);
      any = qRed(p) < 230 || qGreen(p) < 230 || qBlue(p) < 230;
    }
    if (any && !inside) ++runs;
    inside = any;
  }
  return runs;
}

double cell(const QTableWidget* table, int row, const QString& header) {
  for (int c = 0; c < table->columnCount(); ++c)
    if (table->horizontalHeaderItem(c)->text() == header) return table->item(row, c)->text().toDouble();
  ADD_FAILURE() << "no column " << header.toStdString();
  return 0;
}

class SizeRun : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    test::ensureApplication();
    QSettings().clear();
    if (test::sampleScanPath().isEmpty()) return;
    window_ = new MainWindow;
    window_->setInteractive(false);
    window_->resize(1500, 950);
    test::showAndWait(window_);
    window_->openScans({test::sampleScanPath()});
    window_->runPipeline({}, {}, false);
    if (!window_->runner().waitForFinished(300000) || window_->failedRuns() > 0) return;
    const BodyState& state = window_->session().scan(0).state;
    bust_ = state.measurements->get("bust").value_or(900.0);
    modelPath_ = tempPath("model.ply");
    shapefactor::writeModel(modelPath_.toStdString(), *test::radialBustModel(state, bust_, 10));
    chart_ = writeChart("chart.csv", QString("size;bust;notes\nS;%1;small\nM;%2;\nL;%3;large\nXL;;no bust\n")
                                         .arg(bust_ - 40).arg(bust_).arg(bust_ + 40));
    ready_ = true;
  }
  static void TearDownTestSuite() {
    delete window_;
    window_ = nullptr;
    for (const QString& p : {modelPath_, QString(modelPath_).replace(".ply", ".json"), chart_}) QFile::remove(p);
  }
  void SetUp() override {
    if (test::sampleScanPath().isEmpty()) GTEST_SKIP() << "no population scan";
    ASSERT_TRUE(ready_) << window_->logText().toStdString();
  }
  // The chart graded with the model, the size-run tab shown.
  static SizeRunTab* gradedRun() {
    SizeRunTab* tab = window_->sizeRunTab();
    if (tab->hasContent() && tab->chartPath() == chart_) return tab;
    EXPECT_TRUE(window_->openModel(modelPath_));
    EXPECT_TRUE(window_->openSizeChart(chart_)) << window_->logText().toStdString();
    EXPECT_TRUE(tab->waitForRun(120000));
    QTest::qWait(400);
    return tab;
  }

  static MainWindow* window_;
  static QString modelPath_, chart_;
  static double bust_;
  static bool ready_;
};
MainWindow* SizeRun::window_ = nullptr;
QString SizeRun::modelPath_, SizeRun::chart_;
double SizeRun::bust_ = 0;
bool SizeRun::ready_ = false;

TEST_F(SizeRun, WithoutAModelTheChartIsRefusedAndTheTabSaysWhatToDo) {
  MainWindow fresh;
  fresh.setInteractive(false);
  EXPECT_FALSE(fresh.openSizeChart(chart_));
  EXPECT_TRUE(fresh.logText().contains("no model; fit or open one first")) << fresh.logText().toStdString();
  EXPECT_FALSE(fresh.sizeRunTab()->hasContent());
  auto* tabs = fresh.findChild<QTabWidget*>("views");
  ASSERT_NE(tabs, nullptr);
  EXPECT_EQ(tabs->currentWidget(), fresh.sizeRunTab()) << "the size-run tab is shown";
  EXPECT_EQ(tabs->tabText(tabs->count() - 1), "size run");
}

TEST_F(SizeRun, EveryRowIsGradedAndTheTableGivesRequestedVsAchieved) {
  SizeRunTab* tab = gradedRun();
  ASSERT_EQ(tab->run().bodies.size(), 4u);
  EXPECT_EQ(tab->gradedBodies(), 3);
  const QTableWidget* table = tab->table();
  ASSERT_EQ(table->rowCount(), 4);
  EXPECT_EQ(table->item(0, 0)->text(), "S");
  for (int row = 0; row < 3; ++row) {
    const double requested = cell(table, row, "bust req."), achieved = cell(table, row, "bust ach.");
    EXPECT_NEAR(requested, bust_ + 40 * (row - 1), 0.06);
    // The model's reference is the scan's bust (taken over the breast points);
    // its morphs are measured on the mesh, a few mm less.
    EXPECT_NEAR(achieved, requested, 12.0);
    EXPECT_NEAR(cell(table, row, "bust gap"), achieved - requested, 0.11);
  }
  EXPECT_NEAR(cell(table, 2, "bust ach.") - cell(table, 0, "bust ach."), 80.0, 6.0)
      << "the radial model grows the bust about 1:1";
  EXPECT_TRUE(table->item(3, table->columnCount() - 1)->text().startsWith("missing: bust"))
      << "the bad row says why and is not drawn";
  EXPECT_TRUE(window_->logText().contains("size run " + QFileInfo(chart_).fileName())) << window_->logText().toStdString();
  EXPECT_TRUE(window_->logText().contains("3 of 4 rows graded"));
  EXPECT_TRUE(window_->logText().contains("size XL: missing: bust"));
}

TEST_F(SizeRun, TheLineupShowsTheGradedBodiesSideBySideFromTheFrontOrTheSide) {
  SizeRunTab* tab = gradedRun();
  tab->setFacing(render::CameraPreset::Front);
  QTest::qWait(300);
  const QImage front = tab->lineupView()->screenshot();
  front.save(test::outputPath("sizerun_lineup_front.png"));
  EXPECT_GT(test::foregroundShare(front), 0.03) << "the bodies are drawn (not an empty or black view)";
  EXPECT_LT(test::foregroundShare(front), 0.6);
  EXPECT_EQ(foregroundColumnRuns(front), 3) << "three bodies in one row";
  tab->setFacing(render::CameraPreset::Side);
  QTest::qWait(300);
  const QImage side = tab->lineupView()->screenshot();
  side.save(test::outputPath("sizerun_lineup_side.png"));
  EXPECT_EQ(foregroundColumnRuns(side), 3);
  EXPECT_NE(test::foregroundBox(side), test::foregroundBox(front)) << "the side view is another picture";
  tab->setFacing(render::CameraPreset::Front);
  window_->grab().save(test::outputPath("sizerun_window.png"));
}

TEST_F(SizeRun, TheContourPlotNestsTheTapeLinesOfEverySize) {
  SizeRunTab* tab = gradedRun();
  ASSERT_EQ(tab->run().girths, (std::vector<std::string>{"bust", "waist", "hip"}));
  for (const auto& body : tab->run().bodies) {
    if (!body.row.graded) continue;
    EXPECT_EQ(body.contours.size(), 3u) << body.row.id;
  }
  const QImage plot = tab->contourView()->screenshot();
  plot.save(test::outputPath("sizerun_contours.png"));
  EXPECT_GT(test::foregroundShare(plot), 0.01) << "the outlines are drawn";
  EXPECT_LT(test::foregroundShare(plot), 0.5);
}

TEST_F(SizeRun, BothFiguresExportAtTheExactSize) {
  SizeRunTab* tab = gradedRun();
  const QString lineup = tempPath("lineup.png"), contours = tempPath("contours.png");
  tab->exportLineup({1200, 500, 1, false, false}, lineup);
  tab->exportContours({900, 400, 2, false, false}, contours);
  const QImage a(lineup), b(contours);
  EXPECT_EQ(a.size(), QSize(1200, 500));
  EXPECT_EQ(b.size(), QSize(1800, 800)) << "scale 2 doubles it";
  EXPECT_EQ(foregroundColumnRuns(a), 3);
  EXPECT_GT(test::foregroundShare(b), 0.01);
  QFile::remove(lineup);
  QFile::remove(contours);
  SizeRunTab empty;
  EXPECT_THROW(empty.exportLineup({}, lineup), Error) << "nothing graded: nothing to export";
}

TEST_F(SizeRun, CancelStopsALongRunAfterTheRowBeingGraded) {
  QString text = "size,bust\n";
  for (int i = 0; i < 30; ++i) text += QString("R%1,%2\n").arg(i).arg(bust_ - 45 + 3 * i);
  const QString path = writeChart("long.csv", text);
  SizeRunTab tab;
  tab.setModel(std::make_shared<const shapefactor::Model>(shapefactor::readModel(modelPath_.toStdString())));
  tab.setClosedLoop(true);
  ASSERT_TRUE(tab.openChart(path));
  EXPECT_TRUE(tab.running());
  EXPECT_FALSE(tab.openChart(path)) << "one run at a time";
  EXPECT_FALSE(tab.progressBar()->isHidden()) << "progress is shown while grading";
  tab.cancel();
  ASSERT_TRUE(tab.waitForRun(120000));
  EXPECT_TRUE(tab.run().cancelled);
  EXPECT_LT(tab.run().bodies.size(), 30u);
  EXPECT_TRUE(tab.progressBar()->isHidden());
  QFile::remove(path);
}

}  // namespace
