// Model > Fit model from population and Save model as, through the main
// window's dialog-free entry points, on four processed population scans.
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "MorphTab.h"
#include "PipelineRunner.h"
#include "PopulationFit.h"
#include "StudioSession.h"
#include "shapefactor/ModelFile.h"
#include "shapefactor/Morpher.h"

#include <QCoreApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QMenuBar>
#include <QSettings>
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::studio;

namespace {

class ModelMenu : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    test::ensureApplication();
    QSettings().clear();
    for (int i = 1; i <= 4; ++i) {
      const QString path = QString(SF_SHARED_DATA_DIR "/population/f%1.scan.ply").arg(i, 3, 10, QChar('0'));
      if (QFileInfo::exists(path)) scans_ << path;
    }
    if (scans_.size() < 4) return;
    window_ = new MainWindow;
    window_->setInteractive(false);
    window_->openScans(scans_);
    window_->runPipeline({}, {}, true);
    ranOk_ = window_->runner().waitForFinished(500000) && window_->failedRuns() == 0;
  }
  static void TearDownTestSuite() {
    delete window_;
    window_ = nullptr;
  }
  void SetUp() override {
    if (scans_.size() < 4) GTEST_SKIP() << "needs four population scans";
    ASSERT_TRUE(ranOk_) << window_->logText().toStdString();
  }
  static MainWindow* window_;
  static QStringList scans_;
  static bool ranOk_;
};
MainWindow* ModelMenu::window_ = nullptr;
QStringList ModelMenu::scans_;
bool ModelMenu::ranOk_ = false;

TEST_F(ModelMenu, TheMenuOffersFitOpenSaveAndSizeCharts) {
  QStringList actions;
  for (QAction* menu : window_->menuBar()->actions())
    if (menu->text() == "&Model")
      for (QAction* a : menu->menu()->actions()) actions << a->text();
  EXPECT_EQ(actions, (QStringList{"&Fit model from population…", "&Evaluate (leave-one-out)…", "&Open model…",
                                  "&Save model as…", "", "Open si&ze chart…"}));
}

TEST_F(ModelMenu, FitsTheProcessedScansAndShowsTheModel) {
  EXPECT_EQ(suggestedFitSizes(window_->session()), (std::vector<std::string>{"bust", "waist", "hip", "stature"}));
  ASSERT_TRUE(window_->fitModel({"bust", "stature"})) << window_->logText().toStdString();
  ASSERT_TRUE(window_->model());
  EXPECT_EQ(window_->model()->sizes(), (std::vector<std::string>{"bust", "stature"}));
  EXPECT_EQ(window_->model()->data().members.size(), 4u);
  EXPECT_TRUE(window_->morphTab()->hasModel());
  EXPECT_TRUE(window_->logText().contains("fitted a model on 4 processed scans, sizes bust,stature"));
  // A morph of the fitted model grows with the bust asked for.
  const auto small = window_->model()->morph({{"bust", 850}}), large = window_->model()->morph({{"bust", 950}});
  EXPECT_GT(shapefactor::measureMorph(*window_->model(), large).get("bust").value_or(0),
            shapefactor::measureMorph(*window_->model(), small).get("bust").value_or(0) + 50);
}

// The paper's second driver: weight. A slider in kg morphs the body, and the
// achieved mass follows the request.
TEST_F(ModelMenu, TheMassSliderMorphsTheBodyInKilograms) {
  ASSERT_TRUE(window_->fitModel({"stature", "body_mass_kg"})) << window_->logText().toStdString();
  MorphTab* tab = window_->morphTab();
  auto* spin = tab->findChild<QDoubleSpinBox*>("size_body_mass_kg");
  ASSERT_TRUE(spin);
  EXPECT_EQ(spin->suffix(), " kg");
  EXPECT_EQ(tab->findChild<QDoubleSpinBox*>("size_stature")->suffix(), " mm");
  const double reference = window_->model()->data().gRef[1];
  const double request = std::min(spin->maximum(), reference + 3.0);
  ASSERT_TRUE(tab->setRequestedSize("body_mass_kg", request));
  tab->remeasure();
  EXPECT_NEAR(tab->achievedSizes().at("body_mass_kg"), request, 0.5);
  EXPECT_GT(tab->achievedSizes().at("body_mass_kg"), reference + 1.0);
}

TEST_F(ModelMenu, AFitThatCannotBeMadeSaysWhy) {
  EXPECT_FALSE(window_->fitModel({"bust", "waist", "hip", "stature"}));  // 4 sizes need 6 scans
  EXPECT_TRUE(window_->logText().contains("needs at least 6 processed scans for 4 sizes; 4 are processed"))
      << window_->logText().toStdString();
  EXPECT_FALSE(window_->fitModel({"bust", "no_such_size"}));
  EXPECT_TRUE(window_->logText().contains("has no measured size 'no_such_size'"));
  EXPECT_EQ(parseSizeList(" bust, waist ,,hip"), (std::vector<std::string>{"bust", "waist", "hip"}));
}

TEST_F(ModelMenu, LeaveOneOutRunsOffTheGuiThreadAndLogsItsErrors) {
  ASSERT_TRUE(window_->evaluateModel({"bust"}));
  EXPECT_FALSE(window_->evaluateModel({"bust"})) << "one evaluation at a time";
  ASSERT_TRUE(window_->waitForEvaluation(300000));
  const QString log = window_->logText();
  EXPECT_TRUE(log.contains("leave-one-out on 4 scans: mean vertex error")) << log.toStdString();
  EXPECT_TRUE(log.contains("mean |achieved - target| bust")) << log.toStdString();
  const auto bodies = processedBodies(window_->session());
  ASSERT_EQ(bodies.size(), 4u);
  EXPECT_EQ(bodies[3].name, "f004.scan.ply");
  EXPECT_EQ(bodies[3].mesh.vertices.size(), window_->session().scan(3).state.mesh->vertices.size());
  ASSERT_TRUE(window_->evaluateModel({"bust", "hip"}));  // needs 5 scans
  ASSERT_TRUE(window_->waitForEvaluation(60000));
  EXPECT_TRUE(window_->logText().contains("needs at least 5 processed scans for 2 sizes"));
}

TEST_F(ModelMenu, SavedModelReadsBackWithItsSizes) {
  ASSERT_TRUE(window_->fitModel({"bust", "hip"}));
  const QString path = QDir::tempPath() + "/sf-gui-model-" + QString::number(QCoreApplication::applicationPid()) + ".ply";
  ASSERT_TRUE(window_->saveModel(path)) << window_->logText().toStdString();
  const shapefactor::Model back = shapefactor::readModel(path.toStdString());
  EXPECT_EQ(back.sizes(), (std::vector<std::string>{"bust", "hip"}));
  EXPECT_EQ(back.vertexCount(), window_->model()->vertexCount());
  QFile::remove(path);
  QFile::remove(QString(path).replace(".ply", ".json"));
}

}  // namespace
