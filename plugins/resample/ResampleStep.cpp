#include "ResamplePlugin.h"
#include "core/Error.h"
#include "pipeline/OptionBindings.h"
#include "resample/Resample.h"

namespace sf::plugins {
namespace {

const OptionBindings<ResampleOptions>& bindings() {
  static const auto all = OptionBindings<ResampleOptions>()
      .number("rays", &ResampleOptions::rays, 8, 720, "rays", "Samples per ring (72 = every 5 degrees)")
      .number("window_deg", &ResampleOptions::windowDeg, 0.5, 45, "deg",
              "Half width of the angular window gathered for each ray")
      .number("star_gap_mm", &ResampleOptions::starGapMm, 1, 200, "mm",
              "A radius gap this large inside a sector means a second surface")
      .number("outlier_mm", &ResampleOptions::outlierMm, 1, 200, "mm",
              "Radius this far from its neighbours' median is an outlier")
      .number("smooth_iterations", &ResampleOptions::smoothIterations, 0, 20, "",
              "[1 2 1] smoothing passes across neighbouring rings");
  return all;
}

class ResampleStep : public Step {
public:
  StepInfo info() const override {
    return {"resample.polar", "resample", "Polar rings (72 rays)",
            "Per slab, rays every 360/N degrees from a body-fixed direction; empty rays filled "
            "and flagged; ring quality."};
  }
  ParameterSchema parameters() const override { return bindings().schema(); }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.contours) throwBadUsage("resample needs slabs (run slice first)");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const ResampleOptions o = bindings().options(p);
    // A rerun (a landmark drag) keeps the rings of the parts it did not change.
    s.rings = resample(*s.contours, s.bodyPoints, o, s.rings ? &*s.rings : nullptr);
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> ResamplePlugin::steps() const {
  return {std::make_shared<ResampleStep>()};
}

}  // namespace sf::plugins
