#include "TranslateStep.h"

#include "core/Error.h"

namespace sf::example {

StepInfo TranslateStep::info() const {
  return {"example.translate", "align", "Translate scan",
          "Shifts every scan point by offset_mm along the chosen axis.", "1.0.0"};
}

ParameterSchema TranslateStep::parameters() const {
  ParameterSpec offset;
  offset.name = "offset_mm";
  offset.type = ParameterType::Double;
  offset.defaultValue = 0.0;
  offset.minimum = -10000.0;
  offset.maximum = 10000.0;
  offset.unit = "mm";
  offset.description = "Distance to move every scan point.";

  ParameterSpec axis;
  axis.name = "axis";
  axis.type = ParameterType::Choice;
  axis.defaultValue = std::string("z");
  axis.choices = {"x", "y", "z"};
  axis.description = "Scan axis to move along.";
  return {offset, axis};
}

void TranslateStep::checkInputs(const BodyState& state) const {
  if (state.scan.empty()) throwBadUsage("no scan points to move: run a load step first");
}

void TranslateStep::execute(BodyState& state, const ParameterSet& params) const {
  const ParameterSchema schema = parameters();
  const float offset = static_cast<float>(params.getDouble(schema, "offset_mm"));
  const std::string axis = params.getString(schema, "axis");
  const int column = axis == "x" ? 0 : axis == "y" ? 1 : 2;
  for (Vec3& point : state.scan.points) point[column] += offset;
}

}  // namespace sf::example
