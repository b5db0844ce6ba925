// `shapefactor render FILE --view ... --png OUT`: publication figures offscreen.
// The drawing lives in a library of its own (RenderFigure.cpp, built with the
// render module when SF_BUILD_GUI is on), opened here on first use: VTK and
// the GUI libraries cost ~100 ms to load, which every other command saves.
#include "Command.h"
#include "core/Error.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLibrary>

namespace sf::cli {
namespace {

const char* const kHelp =
    "usage: shapefactor render FILE --view cloud|contours|heatmap|morph --png OUT [options]\n"
    "  FILE                    a scan (run through the pipeline) or, for heatmap/morph, a\n"
    "                          body mesh (.body.ply; its sibling .report.json gives the frame)\n"
    "  --png OUT               the figure (written atomically)\n"
    "  --size WxH              logical size in pixels (default 800x1200)\n"
    "  --scale K               1..8: the PNG is K times the size, text included\n"
    "  --camera front|side|back|iso   (default front; body frame, subject faces -Y)\n"
    "  --transparent           RGBA PNG, background alpha 0\n"
    "  --colour-by part|height|distance   cloud colouring (default part)\n"
    "  --removed               cloud: also the points the clean step removed (floor,\n"
    "                          stray points, objects), in grey\n"
    "  --no-names              cloud: landmark spheres without their captions\n"
    "  --field NAME            heatmap: a per-vertex property of the mesh or model file\n"
    "                          (e.g. resid_rms, r2, part), or 'height'; with --size-name:\n"
    "                          factor (|r|, default), factor_normal (signed), r2\n"
    "  --size-name SIZE        heatmap of a model file (shapefactor fit): the size, e.g. bust\n"
    "  --report JSON           body mesh: report with scan_to_body (default: sibling)\n"
    "  --highlight PART:RING   contours: e.g. torso:120\n"
    "  --bench [--frames N]    also render N frames rotating the camera, print fps\n"
    "Exit code: 0 done, 2 bad usage, 3 bad input data, 1 other failures.\n";

using RenderEntry = int (*)(CommandContext&);

#ifdef SF_RENDER_LIBRARY
// Next to the binary in the build and the install tree alike (bin/ ../lib/shapefactor/).
QString renderLibraryPath() {
  return QCoreApplication::applicationDirPath() + QStringLiteral("/" SF_RENDER_LIBRARY);
}

RenderEntry loadRenderEntry() {
  static QLibrary library(renderLibraryPath());
  if (!library.isLoaded() && !library.load())
    throw Error(ErrorKind::Internal, "cannot load the rendering library: " +
                                         library.errorString().toStdString(),
                QFileInfo(library.fileName()).absoluteFilePath().toStdString(), {},
                "reinstall shapefactor; the library comes with it");
  auto entry = reinterpret_cast<RenderEntry>(library.resolve("sf_cli_render"));
  if (!entry)
    throw Error(ErrorKind::Internal, "the rendering library has no entry point sf_cli_render",
                library.fileName().toStdString());
  return entry;
}
#endif

class RenderCommand : public Command {
public:
  std::string name() const override { return "render"; }
  std::string summary() const override {
    return "figures (PNG) of the cloud, contours, heatmap or morph views, offscreen";
  }
  std::string help() const override { return kHelp; }

  int run(CommandContext& ctx) const override {
#ifdef SF_RENDER_LIBRARY
    return loadRenderEntry()(ctx);
#else
    throwBadUsage("this shapefactor was built without rendering (SF_BUILD_GUI=OFF)");
#endif
  }
};

}  // namespace

std::unique_ptr<Command> makeRenderCommand() { return std::make_unique<RenderCommand>(); }

}  // namespace sf::cli
