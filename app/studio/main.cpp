// shapefactor-studio: the Qt6/VTK workstation (docs/user-guide.md).
#include "MainWindow.h"
#include "ScriptedStart.h"
#include "StudioOptions.h"
#include "SurfaceFormat.h"
#include "render/WindowSettings.h"

#include <QApplication>
#include <QTextStream>
#include <QTimer>

int main(int argc, char** argv) {
  sf::render::applyProcessSettings();  // the same as bench_render measures with
  // VTK needs its GL format before the application exists (docs/QT6-VTK.md).
  sf::studio::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("ShapeFactor");
  QApplication::setApplicationName("studio");
  QApplication::setApplicationVersion(SF_VERSION);

  const sf::studio::StudioOptions options = sf::studio::StudioOptions::parse(app.arguments());
  if (options.help) {
    QTextStream(stdout) << sf::studio::StudioOptions::usage();
    return 0;
  }
  if (!options.error.isEmpty()) {
    QTextStream(stderr) << "shapefactor-studio: " << options.error << "\n"
                        << sf::studio::StudioOptions::usage();
    return 2;
  }
  sf::studio::MainWindow window;
  if (options.windowSize.isValid()) window.resize(options.windowSize);
  window.show();
  const sf::studio::ScriptOutcome outcome = sf::studio::runScriptedStart(window, options);
  if (outcome.quit) return outcome.exitCode;
  return app.exec();
}
