#pragma once
// The interface of one `shapefactor <name>` subcommand and what it is given.
#include "ArgumentList.h"
#include "pipeline/PluginReport.h"
#include "pipeline/StepRegistry.h"
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

namespace sf::cli {

// Everything a subcommand may use; plugins are loaded on first use only, so
// commands that do not need steps start instantly.
class CommandContext {
public:
  CommandContext(ArgumentList args, std::ostream& out, std::ostream& err)
      : args_(std::move(args)), out_(out), err_(err) {}

  ArgumentList& args() { return args_; }  // the arguments after the subcommand name
  std::ostream& out() { return out_; }
  std::ostream& err() { return err_; }

  // Loads the plugins from PluginManager::defaultSearchPaths() once.
  StepRegistry& registry();
  const PluginReport& pluginReport();

private:
  void loadPlugins();

  ArgumentList args_;
  std::ostream& out_;
  std::ostream& err_;
  std::optional<StepRegistry> registry_;
  PluginReport report_;
};

class Command {
public:
  virtual ~Command() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;  // one line for `shapefactor --help`
  virtual std::string help() const = 0;     // usage and options for `help <name>`
  // Returns the exit code. Throws sf::Error for failures (main maps the kind to
  // the exit code); call args().finish() once all options are read.
  virtual int run(CommandContext& context) const = 0;
};

}  // namespace sf::cli
