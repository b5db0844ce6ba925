#include "render/WindowSettings.h"

#include "render/VtkData.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <malloc.h>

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

void applyProcessSettings() {
  mallopt(M_MMAP_MAX, 0);              // large blocks from the heap too, not fresh mmap pages
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // keep up to 1 GB of free heap for reuse
}

}  // namespace sf::render
