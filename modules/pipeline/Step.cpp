#include "pipeline/Step.h"

#include "core/Error.h"

#include <chrono>

namespace sf {

void Step::run(BodyState& state, const ParameterSet& params) const {
  const std::string id = info().id;
  try {
    params.validate(parameters(), id);
    checkInputs(state);
    const auto start = std::chrono::steady_clock::now();
    execute(state, params);
    const std::chrono::duration<double, std::milli> elapsed =
        std::chrono::steady_clock::now() - start;
    state.timingsMs[id] = elapsed.count();
  } catch (const Error& error) {
    if (error.step().empty()) throw error.withStep(id);
    throw;
  } catch (const std::exception& error) {
    // A step's bug or resource failure must surface as a message, not an abort.
    throw Error(ErrorKind::Internal, error.what(), {}, id);
  }
}

const std::vector<std::string>& pipelineKinds() {
  static const std::vector<std::string> kinds = {"load",  "clean", "align",    "landmarks", "segment",
                                                 "slice", "resample", "mesh",      "measure"};
  return kinds;
}

}  // namespace sf
