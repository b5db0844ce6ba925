#pragma once
// Finds step plugins (Qt plugins implementing sf::StepPlugin), checks them and
// registers their steps. A broken, incompatible or duplicate plugin becomes a
// report entry; loading never throws because of a bad file.
#include "pipeline/PluginReport.h"
#include "pipeline/StepRegistry.h"
#include <functional>
#include <memory>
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

// Loads plugins in rounds, so a command can run its first steps while the
// other plugins load (OpenCV's libraries, the landmark step's, take ~20 ms):
// loadKinds() examines only the files whose info.json kind it is given and
// leaves the others for a later round; loadRest() examines all that are left.
// One scanner for all rounds, so duplicates are found across them. A round may
// run on another thread as long as nothing else uses the registry meanwhile
// (the plugin objects are moved to the application's thread).
class PluginLoader {
public:
  using KindFilter = std::function<bool(const std::string& kind)>;
  PluginLoader(StepRegistry& registry, std::vector<std::string> directories);
  ~PluginLoader();

  void loadKinds(const KindFilter& wanted);
  void loadRest() { loadKinds({}); }
  const PluginReport& report() const;

private:
  class Scanner;
  std::vector<std::string> directories_;
  std::unique_ptr<Scanner> scanner_;
};

}  // namespace sf
