#pragma once
// The arguments of one subcommand, consumed as the command reads them; finish()
// rejects whatever is left, so a typo is an error and never silently ignored.
#include <optional>
#include <string>
#include <vector>

namespace sf::cli {

class ArgumentList {
public:
  ArgumentList(std::vector<std::string> args, std::string command)
      : args_(std::move(args)), used_(args_.size(), false), command_(std::move(command)) {}

  // True if the flag (e.g. "--json") is present.
  bool flag(const std::string& name);
  // The value of "--name VALUE" or "--name=VALUE"; the last one wins.
  std::optional<std::string> option(const std::string& name);
  // Every value of a repeatable option ("--set a=1 --set b=2").
  std::vector<std::string> options(const std::string& name);
  // Every "--<step-or-kind>.<param>=value" argument (pipeline/StepArguments.h).
  std::vector<std::string> stepArguments();
  // The arguments that do not start with "--" (files, model names).
  std::vector<std::string> positionals();

  // Throws sf::Error (BadUsage) naming the first unused argument.
  void finish() const;
  const std::vector<std::string>& all() const { return args_; }

private:
  std::vector<std::string> args_;
  std::vector<bool> used_;
  std::string command_;
};

}  // namespace sf::cli
