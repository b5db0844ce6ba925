// The heatmap's vertex plot and colour-map choice, the split layout and the
// linked cameras, on three processed population scans and a one-size model
// made here from the first body (bust factor moves torso vertices outwards).
#include "GuiTestSupport.h"
#include "HeatmapTab.h"
#include "MainWindow.h"
#include "PipelineRunner.h"
#include "StudioSession.h"
#include "ViewTab.h"
#include "VtkView.h"
#include "render/EyeDomeLighting.h"
#include "shapefactor/Model.h"
#include "shapefactor/PopulationBody.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QMouseEvent>
#include <QSettings>
#include <QTabWidget>
#include <QTest>
#include <cmath>
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

using namespace sf;
using namespace sf::studio;

namespace {

QStringList populationScans(int count) {
  QStringList paths;
  for (int i = 1; i <= count; ++i) {
    const QString path = QString(SF_SHARED_DATA_DIR "/population/f%1.scan.ply").arg(i, 3, 10, QChar('0'));
    if (QFileInfo::exists(path)) paths << path;
  }
  return paths;
}

// Share of pixels whose colour differs between two equally sized images.
double differingShare(const QImage& a, const QImage& b) {
  if (a.size() != b.size() || a.isNull()) return 0.0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  long differing = 0;
  for (int row = 0; row < x.height(); ++row)
    for (int col = 0; col < x.width(); ++col) {
      const QRgb p = x.pixel(col, row), q = y.pixel(col, row);
      if (std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q)) > 30)
        ++differing;
    }
  return double(differing) / double(x.width() * x.height());
}

// Points of the visible point actors: what the view draws of the cloud.
vtkIdType drawnCloudPoints(vtkRenderer* renderer) {
  vtkIdType points = 0;
  for (long long n : test::drawnPointCounts(renderer)) points += vtkIdType(n);
  return points;
}

class StudioViews : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    test::ensureApplication();
    QSettings().clear();
    scans_ = populationScans(3);
    if (scans_.size() < 3) return;
    window_ = new MainWindow;
    window_->setInteractive(false);
    window_->resize(1400, 900);
    test::showAndWait(window_);
    window_->openScans(scans_);
    window_->runPipeline({}, {}, true);
    ranOk_ = window_->runner().waitForFinished(500000) && window_->failedRuns() == 0;
    if (!ranOk_) return;
    const BodyState& first = window_->session().scan(0).state;
    model_ = test::radialBustModel(first, first.measurements->get("bust").value_or(900.0), 3);
    window_->heatmapTab()->setModel(model_);
  }
  static void TearDownTestSuite() {
    delete window_;
    window_ = nullptr;
    model_.reset();
  }
  void SetUp() override {
    if (scans_.size() < 3) GTEST_SKIP() << "needs three population scans";
    ASSERT_TRUE(ranOk_) << window_->logText().toStdString();
  }

  static MainWindow* window_;
  static QStringList scans_;
  static bool ranOk_;
  static std::shared_ptr<const shapefactor::Model> model_;
};

MainWindow* StudioViews::window_ = nullptr;
QStringList StudioViews::scans_;
bool StudioViews::ranOk_ = false;
std::shared_ptr<const shapefactor::Model> StudioViews::model_;

}  // namespace

TEST_F(StudioViews, ClickedVertexIsPlottedWithOnePointPerProcessedBody) {
  HeatmapTab* heatmap = window_->heatmapTab();
  window_->showView(render::ViewKind::Heatmap);
  heatmap->field()->setCurrentIndex(heatmap->field()->findData("normal:bust"));
  QTest::qWait(300);
  ASSERT_TRUE(heatmap->hasContent());
  VtkView* view = heatmap->view();
  const QPoint centre(view->width() / 2, view->height() / 2);
  const int picked = heatmap->vertexAt(centre);
  ASSERT_GE(picked, 0) << "the body covers the view's centre";
  QTest::mouseClick(view, Qt::LeftButton, {}, centre);
  QTest::qWait(200);
  EXPECT_EQ(heatmap->selectedVertex(), picked) << "a click selects the vertex under it";
  EXPECT_EQ(heatmap->vertexPlotPointCount(), 3) << "one point per processed body";
  EXPECT_TRUE(heatmap->vertexPlotTitle().contains("R² = 0.500"))
      << heatmap->vertexPlotTitle().toStdString();
  EXPECT_TRUE(heatmap->vertexPlotTitle().contains(QString::number(picked)));
  heatmap->grab().save(test::outputPath("heatmap_vertex_plot.png"));

  // Without processed bodies: the line alone, and a note saying what to do.
  HeatmapTab alone;
  alone.setModel(model_);
  alone.selectVertex(picked);
  EXPECT_EQ(alone.vertexPlotPointCount(), 0);
  EXPECT_TRUE(alone.vertexPlotNote().contains("Process the population"));
  EXPECT_TRUE(alone.vertexPlotTitle().contains("R²"));
}

TEST_F(StudioViews, DepthShadingToggleShadesTheCloud) {
  ViewTab* tab = window_->tab(render::ViewKind::Cloud);
  window_->showView(render::ViewKind::Cloud);
  auto* toggle = tab->findChild<QCheckBox*>("cloudDepthShading");
  ASSERT_NE(toggle, nullptr);
  toggle->setChecked(false);
  QTest::qWait(300);
  const QImage plain = tab->view()->screenshot();
  toggle->setChecked(true);
  QTest::qWait(300);
  EXPECT_TRUE(render::eyeDomeLightingOn(tab->view()->renderer()));
  const QImage shaded = tab->view()->screenshot();
  shaded.save(test::outputPath("cloud_depth_shading.png"));
  EXPECT_GT(differingShare(plain, shaded), 0.02) << "the points are shaded";
  // While the camera moves the shading stays (it is the CPU's, a few ms a
  // frame) and every point stays drawn. The drag starts beside the body, away from the landmark spheres.
  VtkView* view = tab->view();
  const vtkIdType stillPoints = drawnCloudPoints(view->renderer());
  EXPECT_GT(stillPoints, 10000);
  const QPointF start(view->width() / 8.0, view->height() / 2.0), end = start + QPointF(60, 0);
  QMouseEvent press(QEvent::MouseButtonPress, start, view->mapToGlobal(start), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view, &press);
  QMouseEvent move(QEvent::MouseMove, end, view->mapToGlobal(end), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  EXPECT_TRUE(view->cameraMoving());
  EXPECT_TRUE(render::eyeDomeLightingOn(view->renderer())) << "the depth shading was dropped while moving";
  EXPECT_EQ(drawnCloudPoints(view->renderer()), stillPoints) << "the cloud thinned while moving";
  QMouseEvent release(QEvent::MouseButtonRelease, end, view->mapToGlobal(end), Qt::LeftButton,
                      Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(view, &release);
  QTest::qWait(200);
  EXPECT_FALSE(view->cameraMoving());
  EXPECT_TRUE(render::eyeDomeLightingOn(view->renderer()));
  toggle->setChecked(false);
  QTest::qWait(300);
  EXPECT_FALSE(render::eyeDomeLightingOn(tab->view()->renderer()));
}

TEST_F(StudioViews, ColourMapChoiceChangesTheRenderedColours) {
  HeatmapTab* heatmap = window_->heatmapTab();
  window_->showView(render::ViewKind::Heatmap);
  heatmap->field()->setCurrentIndex(heatmap->field()->findData("magnitude:bust"));
  heatmap->colorMapChoice()->setCurrentIndex(0);
  QTest::qWait(300);
  EXPECT_EQ(heatmap->colorMapKind(), render::ColorMapKind::Viridis) << "unsigned field default";
  const QImage viridis = heatmap->view()->screenshot();
  heatmap->colorMapChoice()->setCurrentIndex(
      heatmap->colorMapChoice()->findData(int(render::ColorMapKind::Diverging)));
  QTest::qWait(300);
  EXPECT_EQ(heatmap->colorMapKind(), render::ColorMapKind::Diverging);
  const QImage diverging = heatmap->view()->screenshot();
  diverging.save(test::outputPath("heatmap_diverging.png"));
  EXPECT_GT(differingShare(viridis, diverging), 0.03) << "the body's colours change";
  heatmap->colorMapChoice()->setCurrentIndex(0);
}

TEST_F(StudioViews, SplitModeShowsAllFourViewsAndIsRemembered) {
  window_->setSplitViews(true);
  QTest::qWait(800);
  EXPECT_TRUE(QSettings().value("window/split").toBool());
  for (render::ViewKind kind : {render::ViewKind::Cloud, render::ViewKind::Contours,
                                render::ViewKind::Heatmap, render::ViewKind::Morph}) {
    ViewTab* tab = window_->tab(kind);
    ASSERT_TRUE(tab->isVisible()) << tab->name().toStdString();
    const QImage image = tab->view()->screenshot();
    image.save(test::outputPath("split_" + tab->name() + ".png"));
    EXPECT_GT(test::foregroundShare(image), 0.01) << tab->name().toStdString() << " draws its scene";
  }
  window_->setSplitViews(false);
  QTest::qWait(500);
  EXPECT_FALSE(QSettings().value("window/split").toBool());
  auto* tabs = window_->findChild<QTabWidget*>("views");
  ASSERT_NE(tabs, nullptr);
  EXPECT_EQ(tabs->count(), 5) << "the four views and the size run";
  window_->showView(render::ViewKind::Cloud);
  QTest::qWait(300);
  EXPECT_GT(test::foregroundShare(window_->tab(render::ViewKind::Cloud)->view()->screenshot()), 0.01)
      << "back in a tab, the view still draws";
}

TEST_F(StudioViews, LinkedCamerasFollowTheViewThatMoved) {
  VtkView* cloud = window_->tab(render::ViewKind::Cloud)->view();
  VtkView* heatmap = window_->tab(render::ViewKind::Heatmap)->view();
  const auto position = [](VtkView* v) {
    double p[3];
    v->renderer()->GetActiveCamera()->GetPosition(p);
    return Vec3d(p[0], p[1], p[2]);
  };
  window_->setCamerasLinked(false);
  const Vec3d before = position(heatmap);
  cloud->renderer()->GetActiveCamera()->Azimuth(70);
  cloud->notifyCameraChanged();
  EXPECT_LT((position(heatmap) - before).norm(), 1e-6) << "unlinked: the other view stays";

  window_->setCamerasLinked(true);
  EXPECT_TRUE(QSettings().value("window/linkCameras").toBool());
  cloud->renderer()->GetActiveCamera()->Azimuth(40);
  cloud->notifyCameraChanged();
  EXPECT_LT((position(heatmap) - position(cloud)).norm(), 1e-6) << "linked: copied";

  // A real drag in the heatmap view moves the cloud view's camera too.
  window_->showView(render::ViewKind::Heatmap);
  QTest::qWait(300);
  const Vec3d cloudBefore = position(cloud);
  const QPoint start(heatmap->width() / 2, heatmap->height() / 2);
  const QPointF global = heatmap->mapToGlobal(QPointF(start));
  QMouseEvent press(QEvent::MouseButtonPress, QPointF(start), global, Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(heatmap, &press);
  for (int step = 1; step <= 5; ++step) {
    const QPointF at(start.x() + 20.0 * step, start.y());
    QMouseEvent move(QEvent::MouseMove, at, heatmap->mapToGlobal(at), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(heatmap, &move);
    QTest::qWait(30);
  }
  const QPointF end(start.x() + 100.0, start.y());
  QMouseEvent release(QEvent::MouseButtonRelease, end, heatmap->mapToGlobal(end), Qt::LeftButton,
                      Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(heatmap, &release);
  QTest::qWait(200);
  EXPECT_GT((position(cloud) - cloudBefore).norm(), 1.0) << "the drag reached the linked view";
  EXPECT_LT((position(heatmap) - position(cloud)).norm(), 1e-6);
  window_->setCamerasLinked(false);
}
