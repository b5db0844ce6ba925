#include "LoadPlugin.h"
#include "core/Error.h"
#include "io/ScanReader.h"
#include "io/SurfaceSampler.h"
#include "pipeline/OptionBindings.h"

namespace sf::plugins {
namespace {

// The reader's options and the sampling density of mesh scans.
struct LoadOptions {
  io::ReadOptions read;
  double meshPointsPerCm2 = 10.0;  // the spacing of a 150k-point body scan
};

const OptionBindings<LoadOptions>& bindings() {
  using O = LoadOptions;
  static const auto all = OptionBindings<O>()
      .choice("units", [](O& o) -> io::UnitsChoice& { return o.read.units; },
              {{"auto", io::UnitsChoice::Auto}, {"mm", io::UnitsChoice::Millimetres},
               {"cm", io::UnitsChoice::Centimetres}, {"m", io::UnitsChoice::Metres}},
              "Units of the file: auto detects them from the height of a standing body")
      .number("min_points", [](O& o) -> size_t& { return o.read.minPoints; }, 1, 1e9, "points",
              "Fewer points than this cannot be a body scan")
      .number("max_points", [](O& o) -> size_t& { return o.read.maxPoints; }, 1000, 2e9, "points",
              "Refuse files declaring more points (memory bound)")
      .number("mesh_points_per_cm2", &O::meshPointsPerCm2, 0, 1000, "points/cm2",
              "A mesh scan (faces) is sampled evenly by area at this density (10: the spacing of "
              "a 150k-point body scan); 0 keeps its vertices as the points");
  return all;
}

class LoadStep : public Step {
public:
  StepInfo info() const override {
    return {"load.file", "load", "Load scan file",
            "Reads PLY, OBJ, STL, XYZ/CSV/TXT or PCD in millimetres, centimetres or metres; "
            "samples mesh scans evenly by area."};
  }
  ParameterSchema parameters() const override { return bindings().schema(); }

protected:
  void checkInputs(const BodyState& s) const override {
    if (s.scan.sourcePath.empty()) throwBadUsage("no scan file given to load");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const LoadOptions o = bindings().options(p);
    const io::ReadOptions& opts = o.read;
    s.scan = io::readScan(s.scan.sourcePath, opts);
    s.sampleOfInputVertex.clear();
    const double density = o.meshPointsPerCm2;
    if (!s.scan.faces.empty() && density > 0) {
      // The vertices' density follows the triangulation, not the surface.
      io::SurfaceSampling sampled = io::sampleSurface(s.scan, density, opts.maxPoints);
      s.scan = std::move(sampled.cloud);
      s.sampleOfInputVertex = std::move(sampled.sampleOfVertex);
    }
    if (opts.units == io::UnitsChoice::Auto && s.scan.sourceUnits != Units::Millimetres)
      s.warnings.push_back(std::string("assumed the scan is in ") + unitsName(s.scan.sourceUnits) +
                           " (from the body's height); pass --units to override");
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> LoadPlugin::steps() const {
  return {std::make_shared<LoadStep>()};
}

}  // namespace sf::plugins
