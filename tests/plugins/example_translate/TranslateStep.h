#pragma once
// The example step: shifts every point of the loaded scan by offset_mm along
// one axis. Small on purpose: it shows the whole Step contract.
#include "pipeline/Step.h"

namespace sf::example {

class TranslateStep : public Step {
public:
  StepInfo info() const override;
  ParameterSchema parameters() const override;

protected:
  void checkInputs(const BodyState& state) const override;
  void execute(BodyState& state, const ParameterSet& params) const override;
};

}  // namespace sf::example
