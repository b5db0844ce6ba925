#include "render/WindowSettings.h"

#include "core/HeapReuse.h"
#include "render/VtkData.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace sf::render {

void applyWindowSettings(vtkRenderWindow* window, vtkRenderer* renderer) {
  requireInput(window, "the render window");
  window->SetMultiSamples(0);  // also gives identical pixels run to run, for baselines
  window->PointSmoothingOff();
  window->LineSmoothingOff();
  window->PolygonSmoothingOff();
  if (!renderer) return;
  renderer->UseFXAAOff();
  renderer->UseDepthPeelingOff();
}

void applyProcessSettings() { keepFreedHeapForReuse(); }

}  // namespace sf::render
