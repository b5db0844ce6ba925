#pragma once
// Offscreen rendering of a scene into an image or PNG at an exact size. The
// scene is built by a callback that adds FRESH actors to the offscreen
// renderer (actors must not be shared with an on-screen window).
#include "render/RgbaImage.h"
#include "render/ViewKind.h"
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>

class vtkCamera;
class vtkRenderer;
class vtkRenderWindow;

namespace sf::render {

using SceneBuilder = std::function<void(vtkRenderer*)>;

struct FigureOptions {
  int width = 800, height = 1200;  // logical size in pixels
  int scale = 1;                   // 1..8: the PNG is (width*scale) x (height*scale); text,
                                   // points and lines are scaled too
  bool transparent = false;        // RGBA with alpha 0 where nothing is drawn
  std::array<double, 3> background{1.0, 1.0, 1.0};
  CameraPreset camera = CameraPreset::Front;
  vtkCamera* copyCamera = nullptr; // if set, copied instead of the preset (e.g. the GUI's view)
};

// An offscreen window with one renderer, reusable for many frames (benchmarks,
// batch figures). Needs an X display (Xvfb) with Debian's VTK.
class OffscreenView {
public:
  OffscreenView(int width, int height, bool transparent = false,
                std::array<double, 3> background = {1.0, 1.0, 1.0});
  ~OffscreenView();
  OffscreenView(const OffscreenView&) = delete;
  OffscreenView& operator=(const OffscreenView&) = delete;

  vtkRenderer* renderer() const;
  vtkRenderWindow* window() const;
  void setDpi(int dpi);
  void render();
  RgbaImage capture();  // renders, then reads back the RGBA pixels

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Builds the scene offscreen, sets the camera and returns the pixels. Throws
// BadUsage for a size outside 16..16384 per side or a scale outside 1..8, and
// Internal if VTK cannot render (e.g. no display).
RgbaImage renderFigure(const SceneBuilder& scene, const FigureOptions& options);

// renderFigure, then writePng (atomic).
void exportFigure(const SceneBuilder& scene, const FigureOptions& options,
                  const std::string& pngPath);

}  // namespace sf::render
