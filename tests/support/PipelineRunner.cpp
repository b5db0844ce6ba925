#include "PipelineRunner.h"
#include "core/Error.h"
#include "pipeline/PluginManager.h"

namespace sf::test {

PipelineRunner::PipelineRunner() {
  const std::string dir = std::string(SF_BINARY_DIR) + "/lib/shapefactor/plugins";
  PluginManager::load({dir}, registry_);
  for (const std::string& kind : pipelineKinds())
    if (registry_.ofKind(kind).empty())
      throw Error(ErrorKind::Internal, "no plugin for step " + kind + " in " + dir);
  pipeline_ = std::make_unique<Pipeline>(registry_);
}

BodyState PipelineRunner::run(const std::string& scanPath, const std::string& toKind) const {
  BodyState state;
  state.scan.sourcePath = scanPath;
  pipeline_->run(state, {}, toKind);
  return state;
}

}  // namespace sf::test
