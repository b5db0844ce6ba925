#include "SurfaceFormat.h"
#include "VtkView.h"

#include <QApplication>

int main(int argc, char** argv) {
  sf::studio::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  sf::studio::VtkView view;
  view.resize(800, 600);
  view.show();
  return app.exec();
}
