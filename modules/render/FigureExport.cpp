#include "render/FigureExport.h"

#include "core/Error.h"
#include "render/Camera.h"
#include "render/WindowSettings.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <X11/Xlib.h>
#include <chrono>
#include <cstdlib>
#include <thread>

namespace sf::render {

struct OffscreenView::Impl {
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
};

namespace {

// Debian's VTK renders through GLX only: without a display it would abort.
void requireDisplay() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw Error(ErrorKind::Internal, "rendering needs an X display (none in $DISPLAY)", {},
                "render", "run under xvfb-run -a -s \"-screen 0 1920x1080x24\"");
}

// Every offscreen window shares one X connection, opened once and kept for the
// process. VTK would open and close one per window, and an Xvfb whose last
// client has gone resets and refuses the next connection for a moment: a run
// that renders several figures in a row aborted in vtkXOpenGLRenderWindow.
// Figures are rendered from one thread at a time (the connection is not
// made thread-safe with XInitThreads).
// The same reset happens when another process's last window goes as this one
// connects (ctest runs the figure tests side by side): retry for two seconds.
Display* openDisplay() {
  for (int attempt = 0; attempt < 40; ++attempt) {
    if (Display* display = XOpenDisplay(nullptr)) return display;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return nullptr;
}

void* sharedDisplayId() {
  static Display* const display = openDisplay();  // closed at exit
  if (!display)
    throw Error(ErrorKind::Internal, "cannot connect to the X display $DISPLAY", {}, "render",
                "run under xvfb-run -a -s \"-screen 0 1920x1080x24\"");
  return display;
}

void checkSize(int width, int height, int scale) {
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    throwBadUsage("render: figure size " + std::to_string(width) + "x" + std::to_string(height) +
                  " is outside 16..16384 per side");
  if (scale < 1 || scale > 8) throwBadUsage("render: scale must be 1..8, not " + std::to_string(scale));
  if (double(width) * scale > 16384 || double(height) * scale > 16384)
    throwBadUsage("render: scaled figure exceeds 16384 pixels per side");
}

// Points and lines are sized in pixels: scale them with the figure so a 2x
// export looks like the 1x one, only sharper.
void scalePixelSizes(vtkRenderer* renderer, int scale) {
  if (scale == 1) return;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor()) {
    vtkProperty* p = actor->GetProperty();
    p->SetPointSize(p->GetPointSize() * scale);
    p->SetLineWidth(p->GetLineWidth() * scale);
  }
}

}  // namespace

OffscreenView::OffscreenView(int width, int height, bool transparent,
                             std::array<double, 3> background)
    : impl_(std::make_unique<Impl>()) {
  requireDisplay();
  vtkRenderWindow* w = impl_->window;
  w->SetDisplayId(sharedDisplayId());
  w->SetOffScreenRendering(1);
  w->SetAlphaBitPlanes(transparent ? 1 : 0);
  w->SetSize(width, height);
  w->AddRenderer(impl_->renderer);
  applyWindowSettings(w, impl_->renderer);
  impl_->renderer->SetBackground(background[0], background[1], background[2]);
  impl_->renderer->SetBackgroundAlpha(transparent ? 0.0 : 1.0);
}

OffscreenView::~OffscreenView() { impl_->window->Finalize(); }

vtkRenderer* OffscreenView::renderer() const { return impl_->renderer; }
vtkRenderWindow* OffscreenView::window() const { return impl_->window; }
void OffscreenView::setDpi(int dpi) { impl_->window->SetDPI(dpi); }
void OffscreenView::render() { impl_->window->Render(); }

RgbaImage OffscreenView::capture() {
  render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(impl_->window);
  grab->SetInputBufferTypeToRGBA();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* data = grab->GetOutput();
  int dims[3] = {0, 0, 0};
  data->GetDimensions(dims);
  if (dims[0] <= 0 || dims[1] <= 0 || data->GetNumberOfScalarComponents() != 4)
    throw Error(ErrorKind::Internal, "offscreen rendering returned no image", {}, "render");
  RgbaImage image{dims[0], dims[1], {}};
  image.pixels.resize(size_t(dims[0]) * dims[1] * 4);
  const auto* in = static_cast<const uint8_t*>(data->GetScalarPointer());
  const size_t row = size_t(dims[0]) * 4;
  for (int y = 0; y < dims[1]; ++y)  // bottom-up in VTK, top-down here
    std::copy_n(in + size_t(dims[1] - 1 - y) * row, row, &image.pixels[size_t(y) * row]);
  return image;
}

RgbaImage renderFigure(const SceneBuilder& scene, const FigureOptions& options) {
  checkSize(options.width, options.height, options.scale);
  if (!scene) throwBadUsage("render: no scene to render");
  OffscreenView view(options.width * options.scale, options.height * options.scale,
                     options.transparent, options.background);
  view.setDpi(72 * options.scale);
  scene(view.renderer());
  scalePixelSizes(view.renderer(), options.scale);
  if (options.copyCamera) {
    view.renderer()->GetActiveCamera()->DeepCopy(options.copyCamera);
    view.renderer()->ResetCameraClippingRange();
  } else {
    applyCamera(view.renderer(), options.camera);
  }
  return view.capture();
}

void exportFigure(const SceneBuilder& scene, const FigureOptions& options,
                  const std::string& pngPath) {
  writePng(renderFigure(scene, options), pngPath);
}

}  // namespace sf::render
