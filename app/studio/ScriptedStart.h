#pragma once
// Carries out the command-line requests on a shown main window: open project
// and files, run, pick the view and camera, save a screenshot and/or figure.
#include "StudioOptions.h"

namespace sf::studio {

class MainWindow;

struct ScriptOutcome {
  bool quit = false;  // exit now with exitCode
  int exitCode = 0;   // 0 ok, 1 a scan failed or an image could not be written
};

ScriptOutcome runScriptedStart(MainWindow& window, const StudioOptions& options);

}  // namespace sf::studio
