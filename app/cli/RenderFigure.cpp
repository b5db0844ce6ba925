// The VTK half of `shapefactor render` (CommandRender.cpp holds its help):
// a library of its own, opened only by that command, so that process, measure,
// fit and the others start without loading VTK and the GUI libraries.
#include "Command.h"
#include "RenderInputs.h"
#include "core/Error.h"
#include "render/Camera.h"
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ostream>

namespace sf::cli {
namespace {

std::pair<int, int> parseSize(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throwBadUsage("--size must look like 800x1200, not '" + text + "'");
  return {w, h};
}

int parsePositive(const std::string& text, const char* option) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end || v < 1 || v > 100000)
    throwBadUsage(std::string(option) + " needs a positive whole number, not '" + text + "'");
  return int(v);
}

render::CloudColoring parseColouring(const std::string& text) {
  if (text == "part") return render::CloudColoring::Part;
  if (text == "height") return render::CloudColoring::Height;
  if (text == "distance") return render::CloudColoring::Distance;
  throwBadUsage("--colour-by must be part, height or distance, not '" + text + "'");
}

int parseIndex(const std::string& text) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end || v < 0 || v > 100000)
    throwBadUsage("--highlight needs a ring index >= 0, not '" + text + "'");
  return int(v);
}

render::RingRef parseRing(const std::string& text) {
  const size_t colon = text.find(':');
  for (int p = 0; p < kPartCount && colon != std::string::npos; ++p)
    if (text.compare(0, colon, kPartNames[p]) == 0)
      return {Part(p), parseIndex(text.substr(colon + 1))};
  throwBadUsage("--highlight needs PART:RING (e.g. torso:120), not '" + text + "'");
}

RenderRequest readRequest(ArgumentList& args) {
  RenderRequest r;
  const auto view = args.option("--view");
  const auto png = args.option("--png");
  if (auto size = args.option("--size")) std::tie(r.figure.width, r.figure.height) = parseSize(*size);
  if (auto scale = args.option("--scale")) r.figure.scale = parsePositive(*scale, "--scale");
  if (auto camera = args.option("--camera")) {
    const auto preset = render::parseCameraPreset(*camera);
    if (!preset) throwBadUsage("--camera must be front, side, back or iso, not '" + *camera + "'");
    r.figure.camera = *preset;
  }
  r.figure.transparent = args.flag("--transparent");
  r.showRemoved = args.flag("--removed");
  r.showLandmarkNames = !args.flag("--no-names");
  if (auto by = args.option("--colour-by")) r.colourBy = parseColouring(*by);
  if (auto by = args.option("--color-by")) r.colourBy = parseColouring(*by);
  r.field = args.option("--field").value_or("");
  r.sizeName = args.option("--size-name").value_or("");
  r.reportPath = args.option("--report").value_or("");
  if (auto ring = args.option("--highlight")) r.highlight = parseRing(*ring);
  const bool bench = args.flag("--bench");
  const auto frames = args.option("--frames");
  if (bench) r.benchFrames = frames ? parsePositive(*frames, "--frames") : 36;
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (files.size() != 1) throwBadUsage("render needs exactly one FILE");
  if (!view) throwBadUsage("render needs --view cloud|contours|heatmap|morph");
  const auto kind = render::parseViewKind(*view);
  if (!kind) throwBadUsage("--view must be cloud, contours, heatmap or morph, not '" + *view + "'");
  if (!png) throwBadUsage("render needs --png OUT");
  r.file = files.front();
  r.view = *kind;
  r.png = *png;
  return r;
}

// Rotates the camera in steps of 10 degrees, rendering each frame; prints the
// median frame rate (interactive speed, not a test).
void runBench(const RenderScene& scene, std::ostream& out) {
  const render::FigureOptions& f = scene.request().figure;
  render::OffscreenView view(f.width, f.height);
  scene.builder()(view.renderer());
  render::applyCamera(view.renderer(), f.camera);
  view.render();  // first frame uploads the data: not counted
  std::vector<double> seconds;
  for (int i = 0; i < scene.request().benchFrames; ++i) {
    view.renderer()->GetActiveCamera()->Azimuth(10);
    const auto start = std::chrono::steady_clock::now();
    view.render();
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(seconds.begin(), seconds.begin() + long(seconds.size() / 2), seconds.end());
  const double median = seconds[seconds.size() / 2];
  out << "bench: " << seconds.size() << " frames " << f.width << "x" << f.height
      << ", median " << median * 1000 << " ms/frame = " << 1.0 / median << " fps\n";
}

}  // namespace
}  // namespace sf::cli

// Resolved by name (CommandRender.cpp); returns the exit code, throws sf::Error.
extern "C" __attribute__((visibility("default"))) int sf_cli_render(sf::cli::CommandContext& ctx) {
  using namespace sf::cli;
  const RenderScene scene(readRequest(ctx.args()), ctx);
  sf::render::exportFigure(scene.builder(), scene.request().figure, scene.request().png);
  ctx.err() << "wrote " << scene.request().png << "\n";
  if (scene.request().benchFrames > 0) runBench(scene, ctx.out());
  return 0;
}
