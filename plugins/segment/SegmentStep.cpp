#include "SegmentPlugin.h"
#include "core/Error.h"
#include "segment/Segmenter.h"

namespace sf::plugins {
namespace {

class SegmentStep : public Step {
public:
  StepInfo info() const override {
    return {"segment.planes", "segment", "Landmark cut planes",
            "Six parts cut at the armpits, crotch and neck by planes shaped like the "
            "anatomical borders."};
  }
  ParameterSchema parameters() const override {
    const SegmentOptions d;
    return {{"arm_inward", ParameterType::Double, d.armInward, -2, 2, "",
             "Arm border: inward shift per mm of height above the armpit"},
            {"arm_backward", ParameterType::Double, d.armBackward, -2, 2, "",
             "Arm border: shift per mm towards the back"},
            {"arm_offset_mm", ParameterType::Double, d.armOffsetMm, -50, 50, "mm",
             "Arm border: lateral offset from the armpit"},
            {"leg_lateral", ParameterType::Double, d.legLateral, 0, 3, "",
             "Leg border: rise per mm sideways from the crotch (groin crease)"},
            {"leg_forward", ParameterType::Double, d.legForward, -2, 2, "",
             "Leg border: rise per mm towards the back (negative: higher in front)"},
            {"neck_forward", ParameterType::Double, d.neckForward, -2, 2, "",
             "Neck border: rise per mm towards the back"}};
  }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.landmarks) throwBadUsage("segment needs landmarks");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const auto schema = parameters();
    SegmentOptions o;
    o.armInward = p.getDouble(schema, "arm_inward");
    o.armBackward = p.getDouble(schema, "arm_backward");
    o.armOffsetMm = p.getDouble(schema, "arm_offset_mm");
    o.legLateral = p.getDouble(schema, "leg_lateral");
    o.legForward = p.getDouble(schema, "leg_forward");
    o.neckForward = p.getDouble(schema, "neck_forward");
    s.labels = segmentBody(s.bodyPoints, *s.landmarks, o);
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> SegmentPlugin::steps() const {
  return {std::make_shared<SegmentStep>()};
}

}  // namespace sf::plugins
