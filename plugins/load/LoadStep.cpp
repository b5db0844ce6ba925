#include "LoadPlugin.h"
#include "core/Error.h"
#include "io/ScanReader.h"
#include "io/SurfaceSampler.h"

namespace sf::plugins {
namespace {

class LoadStep : public Step {
public:
  StepInfo info() const override {
    return {"load.file", "load", "Load scan file",
            "Reads PLY, OBJ, STL, XYZ/CSV/TXT or PCD in millimetres, centimetres or metres; "
            "samples mesh scans evenly by area."};
  }
  ParameterSchema parameters() const override {
    return {{"units", ParameterType::Choice, std::string("auto"), 0, 0, "",
             "Units of the file: auto detects them from the height of a standing body",
             {"auto", "mm", "cm", "m"}},
            {"min_points", ParameterType::Int, 300, 1, 1e9, "points",
             "Fewer points than this cannot be a body scan"},
            {"max_points", ParameterType::Int, 50'000'000, 1000, 2e9, "points",
             "Refuse files declaring more points (memory bound)"},
            {"mesh_points_per_cm2", ParameterType::Double, 10.0, 0, 1000, "points/cm2",
             "A mesh scan (faces) is sampled evenly by area at this density (10: the spacing of "
             "a 150k-point body scan); 0 keeps its vertices as the points"}};
  }

protected:
  void checkInputs(const BodyState& s) const override {
    if (s.scan.sourcePath.empty()) throwBadUsage("no scan file given to load");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const auto schema = parameters();
    io::ReadOptions opts;
    const std::string units = p.getString(schema, "units");
    opts.units = units == "mm"   ? io::UnitsChoice::Millimetres
                 : units == "cm" ? io::UnitsChoice::Centimetres
                 : units == "m"  ? io::UnitsChoice::Metres
                                 : io::UnitsChoice::Auto;
    opts.minPoints = size_t(p.getInt(schema, "min_points"));
    opts.maxPoints = size_t(p.getInt(schema, "max_points"));
    s.scan = io::readScan(s.scan.sourcePath, opts);
    s.sampleOfInputVertex.clear();
    const double density = p.getDouble(schema, "mesh_points_per_cm2");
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
