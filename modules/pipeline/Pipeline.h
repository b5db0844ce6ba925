#pragma once
// Runs the pipeline slots (pipelineKinds()) in order on one body: for each kind
// the chosen step (default: the first registered for that kind) with its
// parameter set.
#include "pipeline/BodyState.h"
#include "pipeline/Parameter.h"
#include "pipeline/StepRegistry.h"
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sf {

// Called before each step with its kind, its 0-based index in this run and
// the number of steps in this run; return false to cancel (PipelineCancelled).
using PipelineProgress = std::function<bool(const std::string& kind, int index, int total)>;

class Pipeline {
public:
  explicit Pipeline(const StepRegistry& registry) : registry_(registry) {}

  // Uses step `stepId` for `kind`. Throws sf::Error (BadUsage) when the step is
  // unknown or belongs to another kind.
  void choose(const std::string& kind, const std::string& stepId);
  // The step that runs for `kind`; throws sf::Error (BadUsage) if there is none.
  const Step& stepFor(const std::string& kind) const;

  void setParameters(const std::string& stepId, const ParameterSet& params);
  // Adds the values of `sets` (step id -> values) to those already set.
  void addParameters(const std::map<std::string, ParameterSet>& sets);
  const ParameterSet& parametersFor(const std::string& stepId) const;

  // The kinds from `from` to `to` inclusive (empty = first / last); throws
  // sf::Error (BadUsage) for an unknown kind or from after to.
  static std::vector<std::string> kindRange(const std::string& from = {},
                                            const std::string& to = {});

  // Runs the steps of kindRange(from, to) in order. Errors propagate with the
  // step named (Step::run); a cancel throws PipelineCancelled.
  void run(BodyState& state, const std::string& from = {}, const std::string& to = {},
           const PipelineProgress& progress = {}) const;

  const StepRegistry& registry() const { return registry_; }

private:
  const StepRegistry& registry_;
  std::map<std::string, std::string> chosen_;     // kind -> step id
  std::map<std::string, ParameterSet> params_;    // step id -> values
};

}  // namespace sf
