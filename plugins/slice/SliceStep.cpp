#include "SlicePlugin.h"
#include "core/Error.h"
#include "slice/Slice.h"

namespace sf::plugins {
namespace {

class SliceStep : public Step {
public:
  StepInfo info() const override {
    return {"slice.slabs", "slice", "Slabs every 2 mm",
            "Per part, slabs of points every step mm along the part axis (arms: own axis or "
            "vertical)."};
  }
  ParameterSchema parameters() const override {
    const SliceOptions d;
    return {{"step_mm", ParameterType::Double, double(d.step), 0.5, 50, "mm", "Distance between slabs"},
            {"gather_mm", ParameterType::Double, double(d.gatherHalfWidth), 0, 50, "mm",
             "Half thickness of the point layer gathered per slab; 0 = half the step"},
            {"arm_slicing", ParameterType::Choice,
             std::string(d.armSlicing == ArmSlicing::LimbAxis ? "limb_axis" : "vertical"), 0, 0, "",
             "Cut arms across their own axis (better rings, docs/rings.md) or horizontally as in "
             "the paper",
             {"limb_axis", "vertical"}},
            {"reassign_at_junctions", ParameterType::Bool, d.reassignAtJunctions, 0, 0, "",
             "Slice the hip and shoulder points with the torso so rings do not cut through the "
             "body"}};
  }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.labels || !s.landmarks) throwBadUsage("slice needs part labels (run segment first)");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const auto schema = parameters();
    SliceOptions o;
    o.step = float(p.getDouble(schema, "step_mm"));
    o.gatherHalfWidth = float(p.getDouble(schema, "gather_mm"));
    o.armSlicing = p.getString(schema, "arm_slicing") == "vertical" ? ArmSlicing::Vertical
                                                                    : ArmSlicing::LimbAxis;
    o.reassignAtJunctions = p.getBool(schema, "reassign_at_junctions");
    s.contours = slice(s.bodyPoints, *s.labels, *s.landmarks, o);
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> SlicePlugin::steps() const {
  return {std::make_shared<SliceStep>()};
}

}  // namespace sf::plugins
