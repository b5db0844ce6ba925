#pragma once
// What the plugin manager did: where it looked and what it made of each file.
// Shown by `shapefactor plugins` and the studio's plugin dialog.
#include <string>
#include <vector>

namespace sf {

struct PluginReport {
  struct Entry {
    std::string file;    // absolute path of the .so
    std::string status;  // "loaded" | "duplicate" | "incompatible" | "broken"
    std::string reason;  // empty when loaded
    std::vector<std::string> stepIds;  // registered steps (loaded) or refused ones (duplicate)
    std::string pluginId;  // from info.json, when it could be read
    std::string version;   // from info.json, when it could be read
  };
  std::vector<std::string> searched;  // directories in search order (missing ones too)
  std::vector<Entry> entries;         // one per file, plus one per refused duplicate step

  size_t count(const std::string& status) const {
    size_t n = 0;
    for (const Entry& entry : entries) n += entry.status == status;
    return n;
  }
};

}  // namespace sf
