#include "SegmentPlugin.h"
#include "core/Error.h"
#include "pipeline/OptionBindings.h"
#include "segment/Segmenter.h"

namespace sf::plugins {
namespace {

const OptionBindings<SegmentOptions>& bindings() {
  static const auto all = OptionBindings<SegmentOptions>()
      .number("arm_inward", &SegmentOptions::armInward, -2, 2, "",
              "Arm border: inward shift per mm of height above the armpit")
      .number("arm_backward", &SegmentOptions::armBackward, -2, 2, "",
              "Arm border: shift per mm towards the back")
      .number("arm_offset_mm", &SegmentOptions::armOffsetMm, -50, 50, "mm",
              "Arm border: lateral offset from the armpit")
      .number("leg_lateral", &SegmentOptions::legLateral, 0, 3, "",
              "Leg border: rise per mm sideways from the crotch (groin crease)")
      .number("leg_forward", &SegmentOptions::legForward, -2, 2, "",
              "Leg border: rise per mm towards the back (negative: higher in front)")
      .number("neck_forward", &SegmentOptions::neckForward, -2, 2, "",
              "Neck border: rise per mm towards the back");
  return all;
}

class SegmentStep : public Step {
public:
  StepInfo info() const override {
    return {"segment.planes", "segment", "Landmark cut planes",
            "Six parts cut at the armpits, crotch and neck by planes shaped like the "
            "anatomical borders."};
  }
  ParameterSchema parameters() const override { return bindings().schema(); }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.landmarks) throwBadUsage("segment needs landmarks");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    s.labels = segmentBody(s.bodyPoints, *s.landmarks, bindings().options(p));
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> SegmentPlugin::steps() const {
  return {std::make_shared<SegmentStep>()};
}

}  // namespace sf::plugins
