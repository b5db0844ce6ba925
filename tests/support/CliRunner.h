#pragma once
// Test support: runs the built `shapefactor` binary as a user would.
#include <QStringList>
#include <string>

namespace sf::test {

struct CliResult {
  int exitCode = -1;
  bool crashed = false;
  std::string out, err;
};

// pluginPath empty: the binary finds the build's own plugins next to it.
CliResult runCli(const QStringList& args, const QString& pluginPath = {}, int timeoutMs = 120000);

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace sf::test
