#include "Command.h"

#include "pipeline/PluginManager.h"

namespace sf::cli {

StepRegistry& CommandContext::registry() {
  loadPlugins();
  return *registry_;
}

const PluginReport& CommandContext::pluginReport() {
  loadPlugins();
  return report_;
}

StepRegistry& CommandContext::registryOfKinds(const PluginLoader::KindFilter& wanted) {
  startLoading();
  if (!allLoaded_) loader_->loadKinds(wanted);
  return *registry_;
}

void CommandContext::startLoading() {
  if (loader_) return;
  registry_.emplace();
  loader_ = std::make_unique<PluginLoader>(*registry_, PluginManager::defaultSearchPaths());
}

void CommandContext::loadPlugins() {
  startLoading();
  if (allLoaded_) return;
  loader_->loadRest();
  report_ = loader_->report();
  allLoaded_ = true;
}

}  // namespace sf::cli
