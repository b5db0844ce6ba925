#pragma once
// Step parameters from the command line: --<step-id-or-kind>.<param>=<value>,
// e.g. --landmarks.silhouette.threshold=3 or --landmarks.threshold=3 (the kind
// names the step the pipeline uses for it). The parameter is the part after the
// last dot, so step ids may contain dots.
#include "pipeline/Parameter.h"
#include "pipeline/Pipeline.h"
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sf {

struct StepArgument {
  std::string target;  // step id or kind
  std::string name;    // parameter name
  std::string value;   // unparsed text
};

// Splits "--a.b.c=v" into {"a.b", "c", "v"}; nullopt when `arg` does not have
// that shape (e.g. "--out=x.ply", "--json", "file.ply").
std::optional<StepArgument> splitStepArgument(const std::string& arg);

// Parses every argument with splitStepArgument's shape (others are ignored),
// resolving kinds through `pipeline` and values through the step's schema.
// Returns step id -> values. Throws sf::Error (BadUsage) naming the argument for
// an unknown step/kind, unknown parameter or unparsable value.
std::map<std::string, ParameterSet> parseStepArguments(const std::vector<std::string>& args,
                                                       const Pipeline& pipeline);

// Sets parameter `name` of the step the pipeline uses for `kind` from its text
// (validated against the step's schema). Throws sf::Error (BadUsage) when that
// step has no such parameter or the text does not parse.
void setStepParameter(Pipeline& pipeline, const std::string& kind, const std::string& name,
                      const std::string& text);

}  // namespace sf
