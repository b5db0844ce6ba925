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

void CommandContext::loadPlugins() {
  if (registry_) return;
  registry_.emplace();
  report_ = PluginManager::loadDefault(*registry_);
}

}  // namespace sf::cli
