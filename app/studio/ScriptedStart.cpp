#include "ScriptedStart.h"

#include "MainWindow.h"
#include "PipelineRunner.h"
#include "SizeRunTab.h"
#include "StudioSession.h"
#include "ViewTab.h"
#include "VtkView.h"
#include "core/Error.h"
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

// PNG_lineup.png and PNG_contours.png at the export dialogs' default sizes.
bool exportSizeRunFigures(const SizeRunTab& sizeRun, const QString& png) {
  try {
    const QSize lineup = SizeRunTab::lineupFigureSize(), contours = SizeRunTab::contourFigureSize();
    sizeRun.exportLineup({lineup.width(), lineup.height()}, figurePathForView(png, "lineup"));
    sizeRun.exportContours({contours.width(), contours.height()}, figurePathForView(png, "contours"));
  } catch (const Error& e) {
    printError(QString::fromStdString(e.message()));
    return false;
  }
  return true;
}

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
  const bool sizeRun = !options.sizeChart.isEmpty();
  if (sizeRun && (!window.openSizeChart(options.sizeChart) || !window.sizeRunTab()->waitForRun(3600 * 1000) ||
                  !window.sizeRunTab()->hasContent()))
    outcome.exitCode = 1;
  if (!options.camera.isEmpty() && sizeRun)
    window.sizeRunTab()->setFacing(*render::parseCameraPreset(options.camera.toStdString()));
  else if (!options.camera.isEmpty())
    if (ViewTab* tab = window.currentTab())
      tab->setCameraPreset(*render::parseCameraPreset(options.camera.toStdString()));
  settle(500);
  if (!options.screenshot.isEmpty()) {
    window.currentTab()->completeContent();  // a screenshot shows what the view computes in the background
    window.currentTab()->view()->requestRender();
    settle(300);
    if (!window.grab().save(options.screenshot)) {
      printError("cannot write " + options.screenshot);
      outcome.exitCode = 1;
    }
  }
  if (!options.figure.isEmpty() && sizeRun) {
    if (!exportSizeRunFigures(*window.sizeRunTab(), options.figure)) outcome.exitCode = 1;
  } else if (!options.figure.isEmpty() && window.exportFigures({}, options.figure).isEmpty()) {
    outcome.exitCode = 1;
  }
  if (options.quit && outcome.exitCode != 0) {
    const QStringList lines = window.logText().split('\n');
    for (const QString& line : lines)
      if (line.contains("ERROR")) printError(line);
  }
  return outcome;
}

}  // namespace sf::studio
