#include "ScanHeadStart.h"

#include "pipeline/StepArguments.h"
#include <algorithm>
#include <utility>

namespace sf::cli {
namespace {

bool isHeadKind(const std::string& kind) {
  const auto& kinds = ScanHeadStart::kinds();
  return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

// The step arguments that name a step already loaded or a kind run ahead; the
// others wait for the full pipeline (which also reports unknown ones).
std::vector<std::string> argumentsForHeadSteps(const StepRegistry& registry,
                                               const std::vector<std::string>& stepArgs) {
  std::vector<std::string> out;
  for (const std::string& text : stepArgs)
    if (const auto arg = splitStepArgument(text); arg && (registry.contains(arg->target) || isHeadKind(arg->target)))
      out.push_back(text);
  return out;
}

}  // namespace

const std::vector<std::string>& ScanHeadStart::kinds() {
  static const std::vector<std::string> kinds = {"load", "clean"};
  return kinds;
}

ScanHeadStart::~ScanHeadStart() {
  if (loading_.joinable()) loading_.join();
}

void ScanHeadStart::start(CommandContext& ctx, const std::string& scan,
                          const std::vector<std::string>& stepArgs, const std::optional<std::string>& units) {
  const StepRegistry& loaded = ctx.registryOfKinds(isHeadKind);
  // Steps and parameters are resolved before the loading thread starts: from
  // then on only it touches the registry.
  try {
    Pipeline first(loaded);
    first.addParameters(parseStepArguments(argumentsForHeadSteps(loaded, stepArgs), first));
    if (units) setStepParameter(first, "load", "units", *units);
    for (const std::string& kind : kinds()) {
      steps_.push_back(&first.stepFor(kind));
      params_.push_back(first.parametersFor(steps_.back()->info().id));
    }
  } catch (const std::exception&) {
    steps_.clear();  // the full pipeline reports it
  }
  loading_ = std::thread([this, &ctx] {
    try {
      ctx.registry();
    } catch (...) {  // rethrown by finishLoading(), on the command's thread
      loadingFailure_ = std::current_exception();
    }
  });
  if (steps_.empty()) return;
  ScanStarted started{scan, kinds().back(), {}};
  started.state.name = scanStem(scan);
  started.state.scan.sourcePath = scan;
  try {
    for (size_t i = 0; i < steps_.size(); ++i) steps_[i]->run(started.state, params_[i]);
    started_ = std::move(started);
  } catch (const std::exception&) {
    // A bad scan fails again, with its message, in the full run.
  }
}

void ScanHeadStart::finishLoading() {
  if (loading_.joinable()) loading_.join();
  if (std::exception_ptr failure = std::exchange(loadingFailure_, nullptr)) std::rethrow_exception(failure);
}

std::optional<ScanStarted> ScanHeadStart::take(const Pipeline& pipeline) {
  if (!started_) return std::nullopt;
  std::optional<ScanStarted> out = std::move(started_);
  started_.reset();
  try {
    for (size_t i = 0; i < steps_.size(); ++i) {
      const Step& step = pipeline.stepFor(kinds()[i]);
      if (&step != steps_[i] || pipeline.parametersFor(step.info().id).values() != params_[i].values())
        return std::nullopt;
    }
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return out;
}

}  // namespace sf::cli
