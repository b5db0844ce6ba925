#include "pipeline/StepArguments.h"

#include "core/Error.h"

#include <algorithm>

namespace sf {
namespace {

bool isKind(const std::string& name) {
  const auto& kinds = pipelineKinds();
  return std::find(kinds.begin(), kinds.end(), name) != kinds.end();
}

// A step id wins over a kind of the same name (a step may be called "mesh").
const Step& resolveTarget(const std::string& target, const Pipeline& pipeline) {
  if (const Step* step = pipeline.registry().find(target)) return *step;
  if (isKind(target)) return pipeline.stepFor(target);
  return pipeline.registry().get(target);  // throws, listing the known steps
}

const ParameterSpec& findSpec(const ParameterSchema& schema, const StepArgument& arg,
                              const std::string& stepId) {
  for (const ParameterSpec& spec : schema)
    if (spec.name == arg.name) return spec;
  std::string known;
  for (const ParameterSpec& spec : schema) known += (known.empty() ? "" : ", ") + spec.name;
  throw Error(ErrorKind::BadUsage, "unknown parameter '" + arg.name + "'", {}, stepId,
              known.empty() ? "this step has no parameters" : "known: " + known);
}

}  // namespace

std::optional<StepArgument> splitStepArgument(const std::string& arg) {
  if (arg.rfind("--", 0) != 0) return std::nullopt;
  const size_t equals = arg.find('=');
  if (equals == std::string::npos) return std::nullopt;
  const std::string key = arg.substr(2, equals - 2);
  const size_t dot = key.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size()) return std::nullopt;
  return StepArgument{key.substr(0, dot), key.substr(dot + 1), arg.substr(equals + 1)};
}

std::map<std::string, ParameterSet> parseStepArguments(const std::vector<std::string>& args,
                                                       const Pipeline& pipeline) {
  std::map<std::string, ParameterSet> sets;
  for (const std::string& text : args) {
    const auto arg = splitStepArgument(text);
    if (!arg) continue;
    try {
      const Step& step = resolveTarget(arg->target, pipeline);
      const std::string stepId = step.info().id;
      const ParameterSchema schema = step.parameters();  // findSpec points into it
      const ParameterSpec& spec = findSpec(schema, *arg, stepId);
      sets[stepId].set(spec.name, parseParameterValue(spec, arg->value));
    } catch (const Error& error) {
      throw Error(error.kind(), text + ": " + error.reason(), error.file(), error.step(),
                  error.hint());
    }
  }
  return sets;
}

void setStepParameter(Pipeline& pipeline, const std::string& kind, const std::string& name,
                      const std::string& text) {
  const Step& step = pipeline.stepFor(kind);
  const ParameterSchema schema = step.parameters();
  const auto spec = std::find_if(schema.begin(), schema.end(),
                                 [&](const ParameterSpec& s) { return s.name == name; });
  if (spec == schema.end())
    throwBadUsage("the " + kind + " step " + step.info().id + " has no parameter " + name);
  ParameterSet set = pipeline.parametersFor(step.info().id);
  set.set(name, parseParameterValue(*spec, text));
  pipeline.setParameters(step.info().id, set);
}

}  // namespace sf
