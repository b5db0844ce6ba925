#include "pipeline/Pipeline.h"

#include "core/Error.h"
#include "pipeline/PipelineCancelled.h"

#include <algorithm>

namespace sf {
namespace {

int kindIndex(const std::string& kind) {
  const auto& kinds = pipelineKinds();
  auto it = std::find(kinds.begin(), kinds.end(), kind);
  if (it == kinds.end()) {
    std::string list;
    for (const std::string& k : kinds) list += (list.empty() ? "" : ", ") + k;
    throwBadUsage("unknown pipeline step kind '" + kind + "'", "one of " + list);
  }
  return static_cast<int>(it - kinds.begin());
}

}  // namespace

void Pipeline::choose(const std::string& kind, const std::string& stepId) {
  kindIndex(kind);
  const Step& step = registry_.get(stepId);
  const std::string actual = step.info().kind;
  if (actual != kind)
    throwBadUsage("step '" + stepId + "' is a " + actual + " step, not a " + kind + " step");
  chosen_[kind] = stepId;
}

const Step& Pipeline::stepFor(const std::string& kind) const {
  kindIndex(kind);
  if (auto it = chosen_.find(kind); it != chosen_.end()) return registry_.get(it->second);
  const auto candidates = registry_.ofKind(kind);
  if (candidates.empty())
    throwBadUsage("no " + kind + " step is available",
                  "install a plugin for it; `shapefactor plugins` shows what was found");
  return *candidates.front();
}

void Pipeline::setParameters(const std::string& stepId, const ParameterSet& params) {
  params_[stepId] = params;
}

void Pipeline::addParameters(const std::map<std::string, ParameterSet>& sets) {
  for (const auto& [stepId, set] : sets)
    for (const auto& [name, value] : set.values()) params_[stepId].set(name, value);
}

const ParameterSet& Pipeline::parametersFor(const std::string& stepId) const {
  static const ParameterSet kEmpty;
  auto it = params_.find(stepId);
  return it == params_.end() ? kEmpty : it->second;
}

std::vector<std::string> Pipeline::kindRange(const std::string& from, const std::string& to) {
  const auto& kinds = pipelineKinds();
  const int first = from.empty() ? 0 : kindIndex(from);
  const int last = to.empty() ? static_cast<int>(kinds.size()) - 1 : kindIndex(to);
  if (first > last)
    throwBadUsage("the pipeline cannot run from '" + from + "' to '" + to + "'",
                  from + " comes after " + to);
  return {kinds.begin() + first, kinds.begin() + last + 1};
}

void Pipeline::run(BodyState& state, const std::string& from, const std::string& to,
                   const PipelineProgress& progress) const {
  const std::vector<std::string> kinds = kindRange(from, to);
  std::vector<const Step*> steps;  // resolve all first: a missing slot fails before any work
  for (const std::string& kind : kinds) steps.push_back(&stepFor(kind));
  const int total = static_cast<int>(steps.size());
  for (int i = 0; i < total; ++i) {
    if (progress && !progress(kinds[i], i, total)) throw PipelineCancelled(kinds[i]);
    steps[i]->run(state, parametersFor(steps[i]->info().id));
  }
}

}  // namespace sf
