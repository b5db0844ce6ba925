#pragma once
// Steps that do nothing but offer one parameter of every type, one per
// pipeline kind ("<kind>.test"): what a project file is checked against in
// the project tests and the fuzz_project harness.
#include "pipeline/StepRegistry.h"
#include <memory>
#include <string>

namespace sf::test {

class SchemaStep : public Step {
public:
  explicit SchemaStep(std::string kind) : kind_(std::move(kind)) {}

  StepInfo info() const override { return {kind_ + ".test", kind_, "Test " + kind_, "for tests", "1.0"}; }
  ParameterSchema parameters() const override {
    ParameterSpec method = spec("method", ParameterType::Choice, std::string("fast"));
    method.choices = {"fast", "exact"};
    return {spec("smooth", ParameterType::Bool, true), spec("rays", ParameterType::Int, 64, 3, 512),
            spec("spacing", ParameterType::Double, 5.0, 0.5, 50.0), method,
            spec("label", ParameterType::String, std::string())};
  }

protected:
  static ParameterSpec spec(const char* name, ParameterType type, ParameterValue value,
                            double minimum = 0, double maximum = 0) {
    ParameterSpec s;
    s.name = name;
    s.type = type;
    s.defaultValue = std::move(value);
    s.minimum = minimum;
    s.maximum = maximum;
    return s;
  }
  void execute(BodyState&, const ParameterSet&) const override {}

private:
  std::string kind_;
};

inline StepRegistry schemaStepRegistry() {
  StepRegistry registry;
  for (const std::string& kind : pipelineKinds()) registry.add(std::make_shared<SchemaStep>(kind));
  return registry;
}

}  // namespace sf::test
