#pragma once
// What a figure export asks for; shared by the dialog, the scripted start and
// the tests.
#include "render/FigureExport.h"
#include <QSize>
#include <QString>

namespace sf::studio {

class ViewTab;
class VtkView;

struct FigureSettings {
  int width = 800, height = 1200;  // logical pixels
  int scale = 1;                   // 1, 2 or 4: PNG is width*scale x height*scale
  bool transparent = false;
  bool allViews = false;           // every tab with content, one PNG each
};

// Renders `tab`'s scene offscreen through render::exportFigure with the tab's
// current camera, at the exact size. Throws sf::Error.
void exportViewFigure(const ViewTab& tab, const FigureSettings& settings, const QString& pngPath);

// Renders `scene` offscreen with `view`'s current camera (widened when the
// figure is narrower than the view, so what is seen left to right stays in
// it), at the exact size. Throws sf::Error.
void exportSceneFigure(const VtkView& view, const render::SceneBuilder& scene, const FigureSettings& settings,
                       const QString& pngPath);

// For all views: <dir>/<stem>_<view>.png next to `pngPath`.
QString figurePathForView(const QString& pngPath, const QString& viewName);

}  // namespace sf::studio
