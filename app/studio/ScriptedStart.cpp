#include "ScriptedStart.h"

#include "MainWindow.h"
#include "PipelineRunner.h"
#include "StudioSession.h"
#include "ViewTab.h"
#include "VtkView.h"
#include <QApplication>
#include <QElapsedTimer>
#include <QPixmap>
#include <QTextStream>

namespace sf::studio {
namespace {

// Lets pending paints and resizes happen (the views draw asynchronously).
void settle(int ms) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 20);
}

void printError(const QString& text) { QTextStream(stderr) << "shapefactor-studio: " << text << "\n"; }

}  // namespace

ScriptOutcome runScriptedStart(MainWindow& window, const StudioOptions& options) {
  ScriptOutcome outcome;
  outcome.quit = options.quit;
  if (options.quit) window.setInteractive(false);
  if (!options.project.isEmpty() && !window.openProject(options.project)) outcome.exitCode = 1;
  if (!options.model.isEmpty() && !window.openModel(options.model)) outcome.exitCode = 1;
  if (!options.files.isEmpty()) window.openScans(options.files);
  if (!options.view.isEmpty()) window.showView(*render::parseViewKind(options.view.toStdString()));
  settle(300);
  if (options.run) {
    window.runPipeline({}, {}, true);
    window.runner().waitForFinished();
    if (window.failedRuns() > 0) outcome.exitCode = 1;
  }
  if (!options.view.isEmpty()) window.showView(*render::parseViewKind(options.view.toStdString()));
  if (!options.camera.isEmpty())
    if (ViewTab* tab = window.currentTab())
      tab->setCameraPreset(*render::parseCameraPreset(options.camera.toStdString()));
  settle(500);
  if (!options.screenshot.isEmpty()) {
    if (ViewTab* tab = window.currentTab()) tab->view()->requestRender();
    settle(300);
    if (!window.grab().save(options.screenshot)) {
      printError("cannot write " + options.screenshot);
      outcome.exitCode = 1;
    }
  }
  if (!options.figure.isEmpty() && window.exportFigures({}, options.figure).isEmpty())
    outcome.exitCode = 1;
  if (options.quit && outcome.exitCode != 0) {
    const QStringList lines = window.logText().split('\n');
    for (const QString& line : lines)
      if (line.contains("ERROR")) printError(line);
  }
  return outcome;
}

}  // namespace sf::studio
