#pragma once
// The studio's command line (scriptable start):
//   shapefactor-studio [FILES... | FOLDER] [--project P] [--model M] [--size-chart CSV] [--run] [--view NAME]
//                      [--camera front|side|back|iso] [--window WxH]
//                      [--screenshot PNG] [--figure PNG] [--quit]
#include <QSize>
#include <QStringList>

namespace sf::studio {

struct StudioOptions {
  QStringList files;   // scans to open
  QString project;     // project file to open first
  QString model;       // shape-factor model (shapefactor fit) to open
  QString sizeChart;   // size chart graded with the model in the size-run tab
  bool run = false;    // run all steps on every scan, then continue
  QString view;        // cloud | contours | heatmap | morph
  QString camera;      // camera preset for the shown view
  QSize windowSize;    // main window size; invalid = remembered/default
  QString screenshot;  // PNG of the whole main window
  QString figure;      // PNG of the shown view through the figure export (800x1200)
  bool quit = false;   // exit after the above (code 1 if a scan failed)
  bool help = false;
  QString error;       // non-empty: bad usage, shown and exit code 2

  static StudioOptions parse(const QStringList& arguments);  // arguments[0] is the program
  static QString usage();
};

}  // namespace sf::studio
