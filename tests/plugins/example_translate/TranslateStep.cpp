#include "TranslateStep.h"

#include "core/Error.h"
#include "pipeline/OptionBindings.h"

namespace sf::example {

StepInfo TranslateStep::info() const {
  return {"example.translate", "align", "Translate scan",
          "Shifts every scan point by offset_mm along the chosen axis.", "1.0.0"};
}

namespace {

struct TranslateOptions {
  double offsetMm = 0.0;
  int axis = 2;  // the scan axis's column: x 0, y 1, z 2
};

// Each parameter once: its spec and the option it sets (pipeline/OptionBindings.h).
const OptionBindings<TranslateOptions>& bindings() {
  static const auto all = OptionBindings<TranslateOptions>()
      .number("offset_mm", &TranslateOptions::offsetMm, -10000.0, 10000.0, "mm",
              "Distance to move every scan point.")
      .choice("axis", &TranslateOptions::axis, {{"x", 0}, {"y", 1}, {"z", 2}}, "Scan axis to move along.");
  return all;
}

}  // namespace

ParameterSchema TranslateStep::parameters() const { return bindings().schema(); }

void TranslateStep::checkInputs(const BodyState& state) const {
  if (state.scan.empty()) throwBadUsage("no scan points to move: run a load step first");
}

void TranslateStep::execute(BodyState& state, const ParameterSet& params) const {
  const TranslateOptions o = bindings().options(params);
  for (Vec3& point : state.scan.points) point[o.axis] += float(o.offsetMm);
}

}  // namespace sf::example
