// The studio end to end on one population scan: run all steps off the GUI
// thread, check each view shows what it should, plot a ring, drag a landmark
// and undo it, export a figure, save and reopen a project.
#include "CloudTab.h"
#include "ContoursTab.h"
#include "FigureSettings.h"
#include "GuiTestSupport.h"
#include "HeatmapTab.h"
#include "LandmarkDragger.h"
#include "MainWindow.h"
#include "MorphTab.h"
#include "ParameterForm.h"
#include "PipelineDock.h"
#include "PipelineRunner.h"
#include "ProjectFile.h"
#include "RingPlot.h"
#include "StudioSession.h"
#include "VertexFitError.h"
#include "ViewArea.h"
#include "ViewTab.h"
#include "VtkView.h"
#include "shapefactor/BodyFile.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QMouseEvent>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>
#include <algorithm>
#include <map>

using namespace sf;
using namespace sf::studio;

namespace {

// One window with one fully processed scan, shared by the tests (a run takes seconds).
class StudioWindow : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    test::ensureApplication();
    QSettings().clear();
    scanPath_ = test::sampleScanPath();
    if (scanPath_.isEmpty()) return;
    window_ = new MainWindow;
    window_->setInteractive(false);
    window_->resize(1400, 900);
    test::showAndWait(window_);
    window_->openScans({scanPath_});
    window_->runPipeline({}, {}, false);
    ranOk_ = window_->runner().waitForFinished(300000) && window_->failedRuns() == 0;
  }
  static void TearDownTestSuite() {
    delete window_;
    window_ = nullptr;
  }
  void SetUp() override {
    if (scanPath_.isEmpty()) GTEST_SKIP() << "no population scan under " SF_SHARED_DATA_DIR;
    ASSERT_TRUE(ranOk_) << window_->logText().toStdString();
  }

  static QImage showAndGrab(render::ViewKind kind) {
    window_->showView(kind);
    ViewTab* tab = window_->tab(kind);
    QTest::qWait(300);
    waitForFitError();
    return tab->view()->screenshot();
  }
  static void settle(int ms = 300) { QTest::qWait(ms); }
  // The heatmap computes the body's fit error in the background.
  static void waitForFitError() {
    QElapsedTimer clock;
    clock.start();
    while (window_->heatmapTab()->computingFitError() && clock.elapsed() < 120000) QTest::qWait(20);
  }

  static MainWindow* window_;
  static QString scanPath_;
  static bool ranOk_;
};

MainWindow* StudioWindow::window_ = nullptr;
QString StudioWindow::scanPath_;
bool StudioWindow::ranOk_ = false;

}  // namespace

TEST_F(StudioWindow, RunAllFillsEveryStepOfTheScan) {
  const ScanEntry& scan = window_->session().scan(0);
  EXPECT_EQ(scan.doneKinds.size(), pipelineKinds().size());
  EXPECT_TRUE(scan.state.mesh.has_value());
  EXPECT_TRUE(scan.state.measurements.has_value());
  EXPECT_TRUE(scan.lastError.isEmpty());
}

TEST_F(StudioWindow, TheFitErrorHeatmapShowsHowCloseTheMeshFollowsTheScan) {
  // Computed when the heatmap first asks (not by each rerun): one value per
  // mesh vertex, about the scan's noise (0.7 mm) where it has scan points.
  window_->showView(render::ViewKind::Heatmap);
  settle();
  HeatmapTab* heatmap = window_->heatmapTab();
  ASSERT_GE(heatmap->field()->findData("fit_error"), 0);
  const ScanEntry& scan = window_->session().scan(0);
  const std::vector<float>& error = scan.vertexFitError();
  ASSERT_EQ(error.size(), scan.state.mesh->vertices.size());
  std::vector<float> covered;
  for (float e : error)
    if (e > 0) covered.push_back(e);
  // Every 4th scan point is used: about one vertex in five has points nearest to it.
  ASSERT_GT(covered.size(), error.size() / 10);
  std::nth_element(covered.begin(), covered.begin() + covered.size() / 2, covered.end());
  const float median = covered[covered.size() / 2];
  EXPECT_GT(median, 0.1f);
  EXPECT_LT(median, 2.0f);
}

TEST_F(StudioWindow, TheFitErrorIsComputedInTheBackgroundAndAStaleOneIsDropped) {
  // In split views a landmark drop refreshes the heatmap too: the GUI must
  // not wait for the fit error (hundreds of ms on a dense scan).
  ScanEntry& scan = window_->session().scan(0);
  const std::vector<float> expected = vertexFitError(scan.state);
  scan.forgetVertexFitError();  // as a rerun does
  window_->viewArea().refresh(true);
  window_->showView(render::ViewKind::Heatmap);
  HeatmapTab* heatmap = window_->heatmapTab();
  heatmap->field()->setCurrentIndex(heatmap->field()->findData("fit_error"));
  ASSERT_TRUE(heatmap->computingFitError()) << "showing the view waited for the fit error";
  EXPECT_FALSE(heatmap->hasContent());
  EXPECT_TRUE(heatmap->missingContentText().startsWith("Computing")) << heatmap->missingContentText().toStdString();

  // The state changes while it is computed: that result is not kept, the new state's is.
  scan.forgetVertexFitError();
  const uint64_t stamp = scan.stateStamp();
  window_->viewArea().refresh(true);
  waitForFitError();
  ASSERT_NE(scan.knownVertexFitError(), nullptr);
  EXPECT_EQ(scan.stateStamp(), stamp);
  EXPECT_EQ(*scan.knownVertexFitError(), expected);
  EXPECT_TRUE(heatmap->hasContent());
  settle();
  EXPECT_GT(test::foregroundShare(heatmap->view()->screenshot(), Qt::white), 0.04) << "the field is not drawn";
}

TEST_F(StudioWindow, ARunAsShortAsALandmarkDropShowsNoProgress) {
  // Each progress update repaints the window (llvmpipe composes it whole):
  // the first 0.3 s of a run show none, a longer run shows where it is.
  auto* dock = window_->findChild<PipelineDock*>();
  ASSERT_NE(dock, nullptr);
  auto* bar = dock->findChild<QProgressBar*>();
  ASSERT_NE(bar, nullptr);
  dock->setRunning(true);
  dock->showProgress(0, 1, "segment", 4, 9);
  EXPECT_EQ(bar->value(), 0);
  QTest::qWait(350);
  dock->showProgress(0, 1, "resample", 6, 9);
  EXPECT_EQ(bar->value(), 6);
  dock->setRunning(false);
  EXPECT_EQ(bar->value(), 0);
}

// Counts the widgets a run's start would change (the pipeline dock's and
// the log's) painted while the dock is in the run's quiet start, until the
// run ends. The rest of the window may be exposed or composed again with the
// drag's last frame at any time under a loaded Xvfb, so it is not counted.
class QuietPaintCounter : public QObject {
public:
  QuietPaintCounter(std::vector<QWidget*> watched, const PipelineDock* dock, const PipelineRunner& runner)
      : watched_(std::move(watched)), dock_(dock) {
    qApp->installEventFilter(this);
    connect(&runner, &PipelineRunner::finished, this, [this] { qApp->removeEventFilter(this); });
  }
  ~QuietPaintCounter() override { qApp->removeEventFilter(this); }
  QStringList painted;

protected:
  bool eventFilter(QObject* object, QEvent* event) override {
    auto* widget = qobject_cast<QWidget*>(object);
    if (event->type() != QEvent::Paint || !widget || !dock_->quiet()) return false;
    for (const QWidget* w : watched_)
      if (w == widget || w->isAncestorOf(widget))
        painted << QString(object->metaObject()->className()) + " " + object->objectName();
    return false;
  }

private:
  std::vector<QWidget*> watched_;
  const PipelineDock* dock_;
};

TEST_F(StudioWindow, ALandmarkDropRepaintsNothingBeforeItsResult) {
  // Under llvmpipe each repaint composes the whole window: a rerun's start
  // (the run buttons, the log line of the move) waits for its result.
  window_->showView(render::ViewKind::Cloud);
  CloudTab* cloud = window_->cloudTab();
  cloud->setCameraPreset(render::CameraPreset::Front);
  settle();
  auto* dock = window_->findChild<PipelineDock*>();
  ASSERT_NE(dock, nullptr);
  QPushButton* runAll = nullptr;
  for (QPushButton* button : dock->findChildren<QPushButton*>())
    if (button->text() == "Run all") runAll = button;
  ASSERT_NE(runAll, nullptr);
  const std::optional<QPoint> start = cloud->dragger()->screenPosition("crotch");
  ASSERT_TRUE(start.has_value());
  const QPoint end = *start + QPoint(0, -3);
  VtkView* view = cloud->view();
  QTest::mousePress(view, Qt::LeftButton, {}, *start);
  QMouseEvent move(QEvent::MouseMove, QPointF(end), view->mapToGlobal(QPointF(end)), Qt::NoButton,
                   Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  view->repaint();  // the drag's preview, before the drop
  settle(50);  // a hand's drag lasts longer than the events of its press
  auto* log = window_->findChild<QPlainTextEdit*>("log");
  ASSERT_NE(log, nullptr);
  QuietPaintCounter counter({dock, log}, dock, window_->runner());
  QTest::mouseRelease(view, Qt::LeftButton, {}, end);
  ASSERT_TRUE(window_->runner().busy());
  EXPECT_TRUE(dock->quiet());
  EXPECT_TRUE(runAll->isEnabled()) << "the buttons change only if the run outlasts its quiet start";
  EXPECT_FALSE(log->toPlainText().endsWith("mm")) << "the move's line waits for the result";
  EXPECT_TRUE(window_->logText().contains("moved crotch")) << "yet it is in the log";
  ASSERT_TRUE(window_->runner().waitForFinished(300000));
  EXPECT_TRUE(counter.painted.isEmpty()) << counter.painted.join(", ").toStdString();
  EXPECT_FALSE(dock->quiet());
  EXPECT_TRUE(log->toPlainText().contains("moved crotch")) << log->toPlainText().toStdString();
  EXPECT_TRUE(log->toPlainText().endsWith("ran 5 step(s)")) << log->toPlainText().toStdString();
  window_->undoStack().undo();
  ASSERT_TRUE(window_->runner().waitForFinished(300000));
}

TEST_F(StudioWindow, EveryViewShowsItsScene) {
  struct Expect {
    render::ViewKind kind;
    double minShare, maxShare;
  };
  // A standing body in a 3:4-ish view covers a tall narrow band of pixels.
  for (const Expect& e : {Expect{render::ViewKind::Cloud, 0.04, 0.6},
                          Expect{render::ViewKind::Contours, 0.03, 0.6},
                          Expect{render::ViewKind::Heatmap, 0.04, 0.6},
                          Expect{render::ViewKind::Morph, 0.04, 0.6}}) {
    const QImage image = showAndGrab(e.kind);
    const QString name = render::viewKindName(e.kind);
    image.save(test::outputPath("view_" + name + ".png"));
    const double share = test::foregroundShare(image, Qt::white);
    const double black = 1.0 - test::foregroundShare(image, Qt::black, 30);
    EXPECT_GT(share, e.minShare) << name.toStdString() << " view looks empty";
    EXPECT_LT(share, e.maxShare) << name.toStdString() << " view is flooded";
    EXPECT_LT(black, 0.2) << name.toStdString() << " view is black";
  }
}

TEST_F(StudioWindow, ViewsFollowTheirCameraPresets) {
  // The cloud without landmark names: nothing but the body in the image.
  window_->showView(render::ViewKind::Cloud);
  ViewTab* tab = window_->currentTab();
  auto* names = tab->findChild<QCheckBox*>("cloudNames");
  ASSERT_NE(names, nullptr);
  names->setChecked(false);
  tab->setCameraPreset(render::CameraPreset::Front);
  const QImage front = tab->view()->screenshot();
  tab->setCameraPreset(render::CameraPreset::Side);
  const QImage side = tab->view()->screenshot();
  side.save(test::outputPath("cloud_side.png"));
  // With the arms out, a body is much wider than deep: its front silhouette
  // has a wider bounding box (relative to its height) than its side one.
  const QRectF frontBox = test::foregroundBox(front), sideBox = test::foregroundBox(side);
  ASSERT_GT(frontBox.height(), 0);
  ASSERT_GT(sideBox.height(), 0);
  EXPECT_GT(frontBox.width() / frontBox.height(), 1.5 * sideBox.width() / sideBox.height());
  tab->setCameraPreset(render::CameraPreset::Front);
  names->setChecked(true);
}

TEST_F(StudioWindow, ClickedRingIsPlottedWithAllItsRays) {
  window_->showView(render::ViewKind::Contours);
  ContoursTab* contours = window_->contoursTab();
  settle();
  // Click where the torso is: the middle of the view.
  VtkView* view = contours->view();
  const QPoint centre(view->width() / 2, view->height() / 2);
  std::optional<render::RingRef> ring;
  for (int dy = 0; dy < 80 && !ring; dy += 4) ring = contours->ringAt(centre + QPoint(0, dy));
  ASSERT_TRUE(ring.has_value()) << "no ring under the centre of the contours view";
  QTest::mouseClick(view, Qt::LeftButton, {}, contours->view()->mapFromGlobal(view->mapToGlobal(centre)));
  contours->selectRing(*ring);
  EXPECT_EQ(contours->plot()->samplePointCount(), 72);
  EXPECT_EQ(contours->plot()->filledPointCount() + contours->plot()->measuredPointCount(), 72);
  EXPECT_TRUE(contours->plot()->curveClosed()) << "gap between the last ray and ray 0";
  settle(200);  // the chart lays its title out on the next event loop pass
  contours->plot()->grab().save(test::outputPath("ring_plot.png"));
}

TEST_F(StudioWindow, WorstRingsTableSelectsTheRingInTheView) {
  window_->showView(render::ViewKind::Contours);
  ContoursTab* contours = window_->contoursTab();
  QTableWidget* table = contours->worstRings();
  ASSERT_GT(table->rowCount(), 5);
  // Rows are sorted worst first.
  EXPECT_GE(table->item(0, 3)->text().toDouble(), table->item(4, 3)->text().toDouble());
  table->selectRow(2);
  ASSERT_TRUE(contours->selectedRing().has_value());
  EXPECT_EQ(contours->selectedRing()->index, table->item(2, 1)->text().toInt());
  EXPECT_EQ(contours->plot()->samplePointCount(), 72);
}

TEST_F(StudioWindow, DraggingALandmarkRerunsAndUndoRestoresIt) {
  window_->showView(render::ViewKind::Cloud);
  CloudTab* cloud = window_->cloudTab();
  cloud->setCameraPreset(render::CameraPreset::Front);
  settle();
  const Vec3 detected = window_->session().scan(0).state.landmarks->crotch.position;
  const std::optional<QPoint> start = cloud->dragger()->screenPosition("crotch");
  ASSERT_TRUE(start.has_value());
  ASSERT_EQ(cloud->dragger()->landmarkNear(*start), "crotch");
  const QPoint end = *start + QPoint(0, -25);  // 25 px up
  VtkView* view = cloud->view();
  QTest::mousePress(view, Qt::LeftButton, {}, *start);
  for (int step = 1; step <= 5; ++step) {
    const QPointF p = *start + (end - *start) * step / 5.0;
    QMouseEvent move(QEvent::MouseMove, p, view->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(view, &move);
  }
  QTest::mouseRelease(view, Qt::LeftButton, {}, end);
  ASSERT_EQ(window_->undoStack().count(), 1);
  ASSERT_TRUE(window_->runner().waitForFinished(300000));
  const ScanEntry& scan = window_->session().scan(0);
  const Vec3 moved = scan.state.landmarks->crotch.position;
  EXPECT_GT(moved.z() - detected.z(), 10.f) << "dragging up raises the crotch";
  EXPECT_TRUE(scan.state.landmarks->crotch.manual);
  EXPECT_EQ(scan.doneKinds.size(), pipelineKinds().size()) << "later steps reran";
  EXPECT_TRUE(scan.manualLandmarks.count("crotch"));

  window_->undoStack().undo();
  ASSERT_TRUE(window_->runner().waitForFinished(300000));
  const Vec3 restored = window_->session().scan(0).state.landmarks->crotch.position;
  EXPECT_LT((restored - detected).norm(), 1e-3f);
  EXPECT_FALSE(window_->session().scan(0).state.landmarks->crotch.manual);
  EXPECT_EQ(window_->session().scan(0).manualLandmarks.count("crotch"), 0u);
  window_->undoStack().redo();
  ASSERT_TRUE(window_->runner().waitForFinished(300000));
  EXPECT_LT((window_->session().scan(0).state.landmarks->crotch.position - moved).norm(), 1e-3f);
  window_->undoStack().undo();
  ASSERT_TRUE(window_->runner().waitForFinished(300000));
}

// The landmarks the measure step finds are shown and draggable too: moving an
// acromion outwards reruns the measure step alone and widens the shoulders.
TEST_F(StudioWindow, DraggingAnAcromionRemeasuresTheShoulders) {
  window_->showView(render::ViewKind::Cloud);
  CloudTab* cloud = window_->cloudTab();
  cloud->setCameraPreset(render::CameraPreset::Front);
  settle();
  for (const char* name : {"left_acromion", "right_acromion", "cervicale", "left_wrist", "right_wrist",
                           "left_knee", "right_knee", "left_ankle", "right_ankle", "navel"})
    EXPECT_TRUE(cloud->dragger()->screenPosition(name).has_value()) << name << " is shown";
  const double shoulders = *window_->session().scan(0).state.measurements->get("shoulder_width");
  const QPoint start = *cloud->dragger()->screenPosition("left_acromion");
  const QPoint other = *cloud->dragger()->screenPosition("right_acromion");
  ASSERT_EQ(cloud->dragger()->landmarkNear(start), "left_acromion");
  const QPoint end = start + QPoint(start.x() > other.x() ? 12 : -12, 0);  // away from the other one
  VtkView* view = cloud->view();
  QTest::mousePress(view, Qt::LeftButton, {}, start);
  QMouseEvent move(QEvent::MouseMove, QPointF(end), view->mapToGlobal(QPointF(end)), Qt::NoButton,
                   Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  QTest::mouseRelease(view, Qt::LeftButton, {}, end);
  ASSERT_TRUE(window_->runner().waitForFinished(300000));
  const ScanEntry& scan = window_->session().scan(0);
  EXPECT_TRUE(scan.state.landmarks->leftAcromion.manual);
  EXPECT_GT(*scan.state.measurements->get("shoulder_width"), shoulders + 5.0);
  // The exported body carries the placed acromion: `measure` of it reads the Studio's numbers.
  const QString exported = test::outputPath("placed_acromion.body.ply");
  window_->showView(render::ViewKind::Morph);  // the tab follows the current scan once shown
  window_->morphTab()->exportMesh(exported);
  const std::optional<BodyFile> file = readBodyFile(exported.toStdString());
  ASSERT_TRUE(file);
  const Measurements remeasured = shapefactor::measureBodyFile(*file, exported.toStdString());
  for (const auto& [name, value] : scan.state.measurements->values)
    EXPECT_NEAR(*remeasured.get(name), value, 0.5) << name;
  EXPECT_TRUE(window_->logText().contains(": ran 1 step(s)")) << "the measure step alone: "
                                                            << window_->logText().toStdString();
  window_->undoStack().undo();
  ASSERT_TRUE(window_->runner().waitForFinished(300000));
  EXPECT_NEAR(*window_->session().scan(0).state.measurements->get("shoulder_width"), shoulders, 1e-6);
  EXPECT_FALSE(window_->session().scan(0).state.landmarks->leftAcromion.manual);
}

TEST_F(StudioWindow, SizesPanelListsEverySizeTheMeasureStepGave) {
  auto* table = window_->findChild<QTableWidget*>("sizesTable");
  ASSERT_NE(table, nullptr);
  const Measurements& m = *window_->session().scan(0).state.measurements;
  ASSERT_GE(m.values.size(), 25u);
  ASSERT_EQ(table->rowCount(), int(m.values.size()));
  std::map<std::string, std::pair<double, std::string>> shown;  // name -> value, unit
  for (int r = 0; r < table->rowCount(); ++r)
    shown[table->item(r, 0)->text().toStdString()] = {table->item(r, 1)->text().toDouble(),
                                                      table->item(r, 2)->text().toStdString()};
  for (const auto& [name, value] : m.values) {
    ASSERT_TRUE(shown.count(name)) << name;
    EXPECT_NEAR(shown[name].first, value, 0.051) << name;
  }
  EXPECT_EQ(shown["body_volume_l"].second, "L");
  EXPECT_EQ(shown["body_mass_kg"].second, "kg");
  EXPECT_EQ(shown["bust"].second, "mm");
}

TEST_F(StudioWindow, FigureExportWritesTheExactPixelSize) {
  window_->showView(render::ViewKind::Morph);
  FigureSettings settings;
  settings.width = 300;
  settings.height = 400;
  settings.scale = 2;
  settings.transparent = true;
  const QString path = test::outputPath("figure_morph.png");
  QFile::remove(path);
  const QStringList written = window_->exportFigures(settings, path);
  ASSERT_EQ(written.size(), 1) << window_->logText().toStdString();
  const QImage image(path);
  EXPECT_EQ(image.width(), 600);
  EXPECT_EQ(image.height(), 800);
  EXPECT_TRUE(image.hasAlphaChannel());
  EXPECT_EQ(qAlpha(image.pixel(2, 2)), 0) << "the corner is background: transparent";
  EXPECT_EQ(qAlpha(image.pixel(300, 400)), 255) << "the body in the middle is opaque";

  settings.allViews = true;
  settings.scale = 1;
  settings.transparent = false;
  const QStringList all = window_->exportFigures(settings, test::outputPath("figure.png"));
  EXPECT_EQ(all.size(), 4);
  for (const QString& file : all) EXPECT_EQ(QImage(file).size(), QSize(300, 400)) << file.toStdString();
}

TEST_F(StudioWindow, ParameterFormFollowsTheSchemaAndStoresValues) {
  PipelineDock& dock = window_->pipelineDock();
  dock.selectKind("load");
  ParameterForm* form = dock.form();
  auto* units = form->findChild<QComboBox*>("units");
  auto* minPoints = form->findChild<QSpinBox*>("min_points");
  ASSERT_NE(units, nullptr);
  ASSERT_NE(minPoints, nullptr);
  EXPECT_EQ(units->count(), 4);
  EXPECT_TRUE(minPoints->suffix().contains("points"));
  EXPECT_FALSE(minPoints->toolTip().isEmpty());
  minPoints->setValue(500);
  const std::string id = window_->session().chosenStep("load");
  const ParameterSet& stored = window_->session().pipeline().parametersFor(id);
  ASSERT_TRUE(stored.has("min_points"));
  EXPECT_EQ(std::get<int>(stored.values().at("min_points")), 500);
  minPoints->setValue(300);
}

TEST_F(StudioWindow, ProjectRoundTripKeepsScansParametersAndLandmarkEdits) {
  StudioSession& session = window_->session();
  session.setManualLandmark(0, "neck", Vec3(1, 2, 1500));
  const QString path = test::outputPath("roundtrip.sfproj");
  ASSERT_TRUE(window_->saveProjectAs(path));

  StudioSession other;
  loadProject(other, path);
  ASSERT_EQ(other.scanCount(), 1);
  EXPECT_EQ(other.scan(0).path, session.scan(0).path);
  ASSERT_TRUE(other.scan(0).manualLandmarks.count("neck"));
  EXPECT_FLOAT_EQ(other.scan(0).manualLandmarks.at("neck").z(), 1500.f);
  for (const std::string& kind : pipelineKinds())
    EXPECT_EQ(other.chosenStep(kind), session.chosenStep(kind));
  session.scan(0).manualLandmarks.erase("neck");
}

TEST_F(StudioWindow, ABrokenProjectIsReportedAndChangesNothing) {
  const QString path = test::outputPath("broken.sfproj");
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write(R"({"format":"shapefactor-studio-project","version":1,
                 "steps":{"landmarks":"no.such.step"},"scans":[]})");
  file.close();
  const int before = window_->session().scanCount();
  EXPECT_FALSE(window_->openProject(path) && window_->session().scanCount() != before);
  EXPECT_EQ(window_->session().scanCount(), before);
  EXPECT_TRUE(window_->logText().contains("no.such.step"));
}

TEST(StudioErrors, AFailingStepGoesToTheLogAndTheAppStaysUsable) {
  test::ensureApplication();
  const QString bad = test::outputPath("not_a_body.xyz");
  QFile file(bad);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  for (int i = 0; i < 400; ++i) file.write(QByteArray::number(i % 7) + " 0 0\n");
  file.close();
  MainWindow window;
  window.setInteractive(false);
  window.openScans({bad});
  ASSERT_EQ(window.session().scanCount(), 1);
  window.runPipeline({}, {}, false);
  ASSERT_TRUE(window.runner().waitForFinished(120000));
  EXPECT_EQ(window.failedRuns(), 1);
  EXPECT_TRUE(window.logText().contains("ERROR"));
  // The same line as `shapefactor process` gives: the file and the reason.
  EXPECT_TRUE(window.logText().contains("not_a_body.xyz")) << window.logText().toStdString();
  EXPECT_TRUE(window.logText().contains("cannot tell the units")) << window.logText().toStdString();
  EXPECT_FALSE(window.session().scan(0).lastError.isEmpty());
  // Still usable: a second run starts and ends.
  window.runPipeline({}, {}, false);
  EXPECT_TRUE(window.runner().waitForFinished(120000));
}

TEST(StudioErrors, CancelStopsARunBetweenSteps) {
  test::ensureApplication();
  const QString scan = test::sampleScanPath();
  if (scan.isEmpty()) GTEST_SKIP();
  MainWindow window;
  window.setInteractive(false);
  window.openScans({scan});
  window.runPipeline({}, {}, false);
  window.runner().cancel();
  ASSERT_TRUE(window.runner().waitForFinished(120000));
  EXPECT_LT(window.session().scan(0).doneKinds.size(), pipelineKinds().size());
}
