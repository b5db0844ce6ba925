#include "ResamplePlugin.h"
#include "core/Error.h"
#include "resample/Resample.h"

namespace sf::plugins {
namespace {

class ResampleStep : public Step {
public:
  StepInfo info() const override {
    return {"resample.polar", "resample", "Polar rings (72 rays)",
            "Per slab, rays every 360/N degrees from a body-fixed direction; empty rays filled "
            "and flagged; ring quality."};
  }
  ParameterSchema parameters() const override {
    const ResampleOptions d;
    return {{"rays", ParameterType::Int, d.rays, 8, 720, "rays",
             "Samples per ring (72 = every 5 degrees)"},
            {"window_deg", ParameterType::Double, double(d.windowDeg), 0.5, 45, "deg",
             "Half width of the angular window gathered for each ray"},
            {"star_gap_mm", ParameterType::Double, double(d.starGapMm), 1, 200, "mm",
             "A radius gap this large inside a sector means a second surface"},
            {"outlier_mm", ParameterType::Double, double(d.outlierMm), 1, 200, "mm",
             "Radius this far from its neighbours' median is an outlier"},
            {"smooth_iterations", ParameterType::Int, d.smoothIterations, 0, 20, "",
             "[1 2 1] smoothing passes across neighbouring rings"}};
  }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.contours) throwBadUsage("resample needs slabs (run slice first)");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const auto schema = parameters();
    ResampleOptions o;
    o.rays = p.getInt(schema, "rays");
    o.windowDeg = float(p.getDouble(schema, "window_deg"));
    o.starGapMm = float(p.getDouble(schema, "star_gap_mm"));
    o.outlierMm = float(p.getDouble(schema, "outlier_mm"));
    o.smoothIterations = p.getInt(schema, "smooth_iterations");
    // A rerun (a landmark drag) keeps the rings of the parts it did not change.
    s.rings = resample(*s.contours, s.bodyPoints, o, s.rings ? &*s.rings : nullptr);
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> ResamplePlugin::steps() const {
  return {std::make_shared<ResampleStep>()};
}

}  // namespace sf::plugins
