#pragma once
// Finds step plugins (Qt plugins implementing sf::StepPlugin), checks them and
// registers their steps. A broken, incompatible or duplicate plugin becomes a
// report entry; loading never throws because of a bad file.
#include "pipeline/PluginReport.h"
#include "pipeline/StepRegistry.h"
#include <string>
#include <vector>

namespace sf {

class PluginManager {
public:
  // In order: each entry of $SHAPEFACTOR_PLUGIN_PATH (colon-separated),
  // <executable dir>/../lib/shapefactor/plugins, the install plugin dir.
  // Duplicated directories are listed once.
  static std::vector<std::string> defaultSearchPaths();

  // Scans each directory's *.so files (name order) and registers their steps
  // in `registry`. Missing directories are recorded in `searched` and skipped.
  static PluginReport load(const std::vector<std::string>& directories, StepRegistry& registry);
  static PluginReport loadDefault(StepRegistry& registry) {
    return load(defaultSearchPaths(), registry);
  }
};

}  // namespace sf
