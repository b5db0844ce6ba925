#pragma once
// Test support: the real step plugins of this build, loaded from disk, run on
// a scan file (the same path `shapefactor process` takes).
#include "pipeline/BodyState.h"
#include "pipeline/Pipeline.h"
#include "pipeline/StepRegistry.h"
#include <memory>
#include <string>

namespace sf::test {

class PipelineRunner {
public:
  PipelineRunner();  // loads SF_BINARY_DIR/lib/shapefactor/plugins; fails the test if empty
  BodyState run(const std::string& scanPath, const std::string& toKind = {}) const;
  Pipeline& pipeline() { return *pipeline_; }
  const StepRegistry& registry() const { return registry_; }

private:
  StepRegistry registry_;
  std::unique_ptr<Pipeline> pipeline_;
};

}  // namespace sf::test
