#pragma once
// A pipeline step (PCL's template method): run() checks inputs and parameters,
// times the step, then calls execute(). Steps are pure functions of the body
// state they read plus their parameters.
#include "pipeline/BodyState.h"
#include "pipeline/Parameter.h"
#include <string>

namespace sf {

struct StepInfo {
  std::string id;           // unique plugin-step id, e.g. "landmarks.silhouette"
  std::string kind;         // the pipeline slot: load, align, landmarks, segment,
                            // slice, resample, mesh, measure
  std::string name;         // human-readable
  std::string description;  // one paragraph
  std::string version = "1.0";
};

class Step {
public:
  virtual ~Step() = default;
  virtual StepInfo info() const = 0;
  virtual ParameterSchema parameters() const { return {}; }

  // Validates parameters and required inputs, runs execute(), records the wall
  // time in state.timingsMs[info().id]. Errors are rethrown with the step named.
  void run(BodyState& state, const ParameterSet& params) const;

protected:
  // Throws sf::Error (BadUsage) naming the step if a required input is missing.
  virtual void checkInputs(const BodyState& state) const {}
  virtual void execute(BodyState& state, const ParameterSet& params) const = 0;
};

// The order of the pipeline slots.
const std::vector<std::string>& pipelineKinds();

}  // namespace sf
