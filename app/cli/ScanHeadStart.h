#pragma once
// `process` runs the first scan's load and clean steps while the other step
// plugins load (the landmark step's OpenCV and the libraries it drags in take
// about 20 ms, most of what loading the nine plugins costs). The head start is
// used only if the full pipeline, once configured, runs those same steps with
// the same parameters; otherwise the scan is processed from the start.
#include "Command.h"
#include "ScanBatch.h"
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace sf::cli {

class ScanHeadStart {
public:
  // The kinds run ahead (the first ones of pipelineKinds()).
  static const std::vector<std::string>& kinds();

  ScanHeadStart() = default;
  ScanHeadStart(const ScanHeadStart&) = delete;
  ScanHeadStart& operator=(const ScanHeadStart&) = delete;
  ~ScanHeadStart();  // waits for the plugins (a loading failure is dropped here)

  // Loads the plugins of kinds(), the rest on a thread, and meanwhile runs
  // those steps on `scan` with the parameters of `stepArgs` and `units` that
  // concern them. Never throws for the scan's or the arguments' problems: the
  // full run meets them again and reports them.
  void start(CommandContext& ctx, const std::string& scan, const std::vector<std::string>& stepArgs,
             const std::optional<std::string>& units);
  // Waits until every plugin is loaded; after it, the context's registry is
  // free to use. Rethrows what the loading threw.
  void finishLoading();
  // The first scan's state when `pipeline` would run the same steps with the
  // same parameters (nullopt otherwise). Call after finishLoading().
  std::optional<ScanStarted> take(const Pipeline& pipeline);

private:
  std::thread loading_;
  std::exception_ptr loadingFailure_;
  std::vector<const Step*> steps_;
  std::vector<ParameterSet> params_;
  std::optional<ScanStarted> started_;
};

}  // namespace sf::cli
