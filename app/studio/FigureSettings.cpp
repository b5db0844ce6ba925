#include "FigureSettings.h"

#include "ViewTab.h"
#include "VtkView.h"
#include "core/Error.h"
#include "render/FigureExport.h"
#include <QDir>
#include <QFileInfo>

namespace sf::studio {

void exportViewFigure(const ViewTab& tab, const FigureSettings& settings, const QString& pngPath) {
  if (!tab.hasContent())
    throwBadUsage("the " + tab.name().toStdString() + " view has nothing to export",
                  tab.missingContentText().toStdString());
  render::FigureOptions options;
  options.width = settings.width;
  options.height = settings.height;
  options.scale = settings.scale;
  options.transparent = settings.transparent;
  options.copyCamera = tab.view()->renderer()->GetActiveCamera();
  // Fresh actors from the same builder as the screen (sharing actors between
  // windows gives a black export, docs/QT6-VTK.md).
  render::exportFigure([&tab](vtkRenderer* renderer) { tab.buildScene(renderer); }, options,
                       pngPath.toStdString());
}

QString figurePathForView(const QString& pngPath, const QString& viewName) {
  const QFileInfo info(pngPath);
  return info.dir().filePath(info.completeBaseName() + "_" + viewName + ".png");
}

}  // namespace sf::studio
