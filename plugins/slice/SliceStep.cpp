#include "SlicePlugin.h"
#include "core/Error.h"
#include "pipeline/OptionBindings.h"
#include "slice/Slice.h"

namespace sf::plugins {
namespace {

const OptionBindings<SliceOptions>& bindings() {
  static const auto all = OptionBindings<SliceOptions>()
      .number("step_mm", &SliceOptions::step, 0.5, 50, "mm", "Distance between slabs")
      .number("gather_mm", &SliceOptions::gatherHalfWidth, 0, 50, "mm",
              "Half thickness of the point layer gathered per slab; 0 = half the step")
      .choice("arm_slicing", &SliceOptions::armSlicing,
              {{"limb_axis", ArmSlicing::LimbAxis}, {"vertical", ArmSlicing::Vertical}},
              "Cut arms across their own axis (better rings, docs/rings.md) or horizontally as in "
              "the paper")
      .flag("reassign_at_junctions", &SliceOptions::reassignAtJunctions,
            "Slice the hip and shoulder points with the torso so rings do not cut through the "
            "body");
  return all;
}

class SliceStep : public Step {
public:
  StepInfo info() const override {
    return {"slice.slabs", "slice", "Slabs every 2 mm",
            "Per part, slabs of points every step mm along the part axis (arms: own axis or "
            "vertical)."};
  }
  ParameterSchema parameters() const override { return bindings().schema(); }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.labels || !s.landmarks) throwBadUsage("slice needs part labels (run segment first)");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const SliceOptions o = bindings().options(p);
    s.contours = slice(s.bodyPoints, *s.labels, *s.landmarks, o);
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> SlicePlugin::steps() const {
  return {std::make_shared<SliceStep>()};
}

}  // namespace sf::plugins
