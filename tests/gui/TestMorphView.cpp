// The morph and heatmap views with a shape-factor model. The model is made
// here from the processed scan: one size (bust) whose factor moves every torso
// vertex horizontally outwards by 1/(2 pi) mm per mm, so asking for +60 mm of
// bust should give about +60 mm when the morph is measured again.
#include "GuiTestSupport.h"
#include "HeatmapTab.h"
#include "MainWindow.h"
#include "MorphTab.h"
#include "PipelineRunner.h"
#include "StudioSession.h"
#include "VtkView.h"
#include "core/Error.h"
#include "shapefactor/Model.h"
#include "shapefactor/PopulationBody.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QTest>
#include <cmath>
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::studio;

TEST(MorphView, SizeControlsMorphLiveAndReportRequestedVsAchieved) {
  test::ensureApplication();
  const QString scan = test::sampleScanPath();
  if (scan.isEmpty()) GTEST_SKIP() << "no population scan";
  MainWindow window;
  window.setInteractive(false);
  window.resize(1400, 900);
  ASSERT_TRUE(test::showAndWait(&window));
  window.openScans({scan});
  window.runPipeline({}, {}, false);
  ASSERT_TRUE(window.runner().waitForFinished(300000));
  const BodyState& state = window.session().scan(0).state;
  ASSERT_TRUE(state.mesh && state.landmarks && state.measurements);

  MorphTab* morph = window.morphTab();
  morph->setModel(test::radialBustModel(state, 900.0, 10));
  window.showView(render::ViewKind::Morph);
  QTest::qWait(300);
  ASSERT_TRUE(morph->hasModel());
  const double referenceBust = morph->achievedSizes().at("bust");
  const QImage before = morph->view()->screenshot();

  auto* spin = morph->findChild<QDoubleSpinBox*>("size_bust");
  ASSERT_NE(spin, nullptr);
  spin->setValue(960.0);  // +60 mm, beyond the population's +50
  morph->remeasure();
  QTest::qWait(300);
  const QImage after = morph->view()->screenshot();
  after.save(test::outputPath("morph_model.png"));
  const double gained = morph->achievedSizes().at("bust") - referenceBust;
  EXPECT_NEAR(gained, 60.0, 15.0) << "re-measured bust follows the request";
  ASSERT_FALSE(morph->warnings().isEmpty()) << "960 mm is outside the population's range";
  EXPECT_TRUE(morph->warnings().join(" ").contains("bust"));
  EXPECT_GT(test::foregroundShare(after), test::foregroundShare(before) * 1.01)
      << "a larger bust covers more pixels";

  const QString ply = test::outputPath("morph_export.ply");
  QFile::remove(ply);
  morph->exportMesh(ply);
  EXPECT_GT(QFile(ply).size(), 1000);
  EXPECT_THROW(morph->exportMesh(test::outputPath("morph.docx")), Error);

  HeatmapTab* heatmap = window.heatmapTab();
  heatmap->setModel(test::radialBustModel(state, 900.0, 10));
  window.showView(render::ViewKind::Heatmap);
  const int normalField = heatmap->field()->findData("normal:bust");
  ASSERT_GE(normalField, 0);
  heatmap->field()->setCurrentIndex(normalField);
  QTest::qWait(300);
  const QImage field = heatmap->view()->screenshot();
  field.save(test::outputPath("heatmap_model.png"));
  EXPECT_GT(test::foregroundShare(field), 0.04);
}
