// The Studio's interactive figures as a user meets them (not a test; run
// under Xvfb):
//   QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1920x1080x24" build/<dir>/bin/bench_studio
//  - BM_LandmarkDragDense320k: the crotch dropped 4 px higher or lower (in
//    turn) on the dense 320k-point scan in the cloud view of a 1400x900
//    window; one iteration lasts from the mouse release to the cloud view's
//    redraw after the rerun (segment -> slice -> resample -> mesh -> measure,
//    with the plugins, the copy of the scan's state and the views' refresh the
//    Studio does). Issue 13's target: <= 100 ms.
//  - BM_LandmarkDropToFrameDense320k: the same drop, timed to the end of the
//    first frame the window composes after the rerun (the cloud view's
//    frameSwapped), which is when the user sees the result; the one above
//    adds a forced repaint of the view after the rerun, a second whole-window
//    composite nobody waits for (kept to compare with the builds before it).
// Counter cpu_ms_all_threads: CPU of the whole process per drop (llvmpipe's
// threads included).
#include "CloudTab.h"
#include "LandmarkDragger.h"
#include "MainWindow.h"
#include "PipelineRunner.h"
#include "SurfaceFormat.h"
#include "VtkView.h"
#include "render/WindowSettings.h"
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSettings>
#include <QTimer>
#include <benchmark/benchmark.h>
#include <filesystem>
#include <sys/resource.h>

namespace {

using namespace sf;
using namespace sf::studio;

const char* kDenseScan = SF_SHARED_DATA_DIR "/bench/dense.scan.ply";

double processCpuMs() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

void waitMs(int ms) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
}

void sendMouse(VtkView* view, QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
  QMouseEvent event(type, QPointF(at), view->mapToGlobal(QPointF(at)),
                    type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
                    Qt::NoModifier);
  QApplication::sendEvent(view, &event);
}

// The dense scan processed once in a shown window, the cloud view in front.
MainWindow* denseWindow(std::string& error) {
  static MainWindow* window = nullptr;
  if (window) return window;
  if (!std::filesystem::exists(kDenseScan)) {
    error = std::string("no dense scan at ") + kDenseScan;
    return nullptr;
  }
  window = new MainWindow;
  window->setInteractive(false);
  window->resize(1400, 900);
  window->show();
  waitMs(300);
  window->openScans({QString(kDenseScan)});
  window->runPipeline({}, {}, false);
  if (!window->runner().waitForFinished(300000) || window->failedRuns() != 0) {
    error = "the dense scan did not process: " + window->logText().toStdString();
    return nullptr;
  }
  window->showView(render::ViewKind::Cloud);
  window->cloudTab()->setCameraPreset(render::CameraPreset::Front);
  waitMs(300);
  return window;
}

// Events until the rerun has ended and the window has composed a frame after
// it (the rerun's end refreshes the views before `finished`, so that frame
// shows the result).
bool waitForResultFrame(MainWindow* window, VtkView* view, int timeoutMs) {
  bool finished = false, framed = false;
  const QMetaObject::Connection onFinished = QObject::connect(
      &window->runner(), &PipelineRunner::finished, [&finished] { finished = true; });
  const QMetaObject::Connection onFrame =
      QObject::connect(view, &QOpenGLWidget::frameSwapped, [&] { framed = finished; });
  QTimer wake;  // WaitForMoreEvents returns at least this often
  wake.start(20);
  QElapsedTimer timer;
  timer.start();
  while (!framed && timer.elapsed() < timeoutMs)
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
  QObject::disconnect(onFinished);
  QObject::disconnect(onFrame);
  return framed;
}

enum class DropEnd { ForcedRepaint, FirstFrame };

void timeDrops(benchmark::State& state, DropEnd dropEnd) {
  std::string error;
  MainWindow* window = denseWindow(error);
  if (!window) {
    state.SkipWithError(error.c_str());
    return;
  }
  CloudTab* cloud = window->cloudTab();
  VtkView* view = cloud->view();
  int drop = 0;
  const double cpuStart = processCpuMs();
  for (auto _ : state) {
    state.PauseTiming();
    const std::optional<QPoint> crotch = cloud->dragger()->screenPosition("crotch");
    if (!crotch) {
      state.SkipWithError("the crotch is not on screen");
      break;
    }
    const QPoint end = *crotch + QPoint(0, drop++ % 2 ? 4 : -4);
    sendMouse(view, QEvent::MouseButtonPress, *crotch, Qt::LeftButton);
    sendMouse(view, QEvent::MouseMove, end, Qt::LeftButton);
    view->repaint();  // the drag's preview, drawn before the drop as under a hand
    waitMs(dropEnd == DropEnd::FirstFrame ? 50 : 0);  // and the press's own events, as a hand's drag lasts
    state.ResumeTiming();
    sendMouse(view, QEvent::MouseButtonRelease, end, Qt::NoButton);
    if (dropEnd == DropEnd::FirstFrame) {
      if (!waitForResultFrame(window, view, 60000)) {
        state.SkipWithError("no frame after the rerun");
        break;
      }
      continue;
    }
    if (!window->runner().waitForFinished(60000)) {
      state.SkipWithError("the rerun did not finish");
      break;
    }
    view->repaint();  // the redraw, now
  }
  state.counters["cpu_ms_all_threads"] = (processCpuMs() - cpuStart) / double(state.iterations());
  if (window->failedRuns() != 0) state.SkipWithError("a rerun failed");
}

// One frame of the cloud view in the shown window, asked for as a drop's
// result asks (update) and timed to its frameSwapped: what the window adds
// to the rerun's steps.
void BM_CloudViewFrameDense320k(benchmark::State& state) {
  std::string error;
  MainWindow* window = denseWindow(error);
  if (!window) {
    state.SkipWithError(error.c_str());
    return;
  }
  VtkView* view = window->cloudTab()->view();
  bool framed = false;
  const QMetaObject::Connection onFrame =
      QObject::connect(view, &QOpenGLWidget::frameSwapped, [&framed] { framed = true; });
  const double cpuStart = processCpuMs();
  for (auto _ : state) {
    framed = false;
    view->update();
    while (!framed) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
  }
  QObject::disconnect(onFrame);
  state.counters["cpu_ms_all_threads"] = (processCpuMs() - cpuStart) / double(state.iterations());
}

void BM_LandmarkDragDense320k(benchmark::State& state) { timeDrops(state, DropEnd::ForcedRepaint); }
void BM_LandmarkDropToFrameDense320k(benchmark::State& state) { timeDrops(state, DropEnd::FirstFrame); }
BENCHMARK(BM_LandmarkDragDense320k)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_LandmarkDropToFrameDense320k)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_CloudViewFrameDense320k)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

// BENCHMARK_MAIN with the Studio's process settings and GL format (its main()
// applies them too), settings of this process only.
int main(int argc, char** argv) {
  render::applyProcessSettings();
  qputenv("QT_QPA_PLATFORM", "xcb");
  setDefaultSurfaceFormat();
  int qtArgc = 1;
  char name[] = "bench_studio";
  char* qtArgv[] = {name, nullptr};
  QApplication app(qtArgc, qtArgv);
  QApplication::setOrganizationName("ShapeFactorBench");
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                     QDir::tempPath() + "/sf-bench-settings-" + QString::number(QCoreApplication::applicationPid()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
