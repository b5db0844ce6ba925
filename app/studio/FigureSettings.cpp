#include "FigureSettings.h"

#include "ViewTab.h"
#include "VtkView.h"
#include "core/Error.h"
#include "render/FigureExport.h"
#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkSmartPointer.h>

namespace sf::studio {

void exportViewFigure(const ViewTab& tab, const FigureSettings& settings, const QString& pngPath) {
  if (!tab.hasContent())
    throwBadUsage("the " + tab.name().toStdString() + " view has nothing to export",
                  tab.missingContentText().toStdString());
  // Fresh actors from the same builder as the screen (sharing actors between
  // windows gives a black export, docs/QT6-VTK.md).
  exportSceneFigure(*tab.view(), [&tab](vtkRenderer* renderer) { tab.buildScene(renderer); }, settings, pngPath);
}

void exportSceneFigure(const VtkView& view, const render::SceneBuilder& scene, const FigureSettings& settings,
                       const QString& pngPath) {
  render::FigureOptions options;
  options.width = settings.width;
  options.height = settings.height;
  options.scale = settings.scale;
  options.transparent = settings.transparent;
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->DeepCopy(view.renderer()->GetActiveCamera());
  const double screenAspect = double(std::max(view.width(), 1)) / std::max(view.height(), 1);
  const double figureAspect = double(settings.width) / settings.height;
  if (figureAspect < screenAspect && !camera->GetParallelProjection()) {
    const double halfAngle = vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2);
    const double widened = std::atan(std::tan(halfAngle) * screenAspect / figureAspect);
    camera->SetViewAngle(std::min(120.0, 2 * vtkMath::DegreesFromRadians(widened)));
  }
  options.copyCamera = camera;
  render::exportFigure(scene, options, pngPath.toStdString());
}

QString figurePathForView(const QString& pngPath, const QString& viewName) {
  const QFileInfo info(pngPath);
  return info.dir().filePath(info.completeBaseName() + "_" + viewName + ".png");
}

}  // namespace sf::studio
