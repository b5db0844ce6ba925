#include "ArgumentList.h"

#include "core/Error.h"
#include "pipeline/StepArguments.h"

namespace sf::cli {

bool ArgumentList::flag(const std::string& name) {
  bool found = false;
  for (size_t i = 0; i < args_.size(); ++i)
    if (!used_[i] && args_[i] == name) found = used_[i] = true;
  return found;
}

std::optional<std::string> ArgumentList::option(const std::string& name) {
  const std::vector<std::string> values = options(name);
  if (values.empty()) return std::nullopt;
  return values.back();
}

std::vector<std::string> ArgumentList::options(const std::string& name) {
  std::vector<std::string> values;
  const std::string prefix = name + "=";
  for (size_t i = 0; i < args_.size(); ++i) {
    if (used_[i]) continue;
    if (args_[i].rfind(prefix, 0) == 0) {
      used_[i] = true;
      values.push_back(args_[i].substr(prefix.size()));
    } else if (args_[i] == name) {
      if (i + 1 >= args_.size())
        throwBadUsage(command_ + ": " + name + " needs a value",
                      "see shapefactor help " + command_);
      used_[i] = used_[i + 1] = true;
      values.push_back(args_[++i]);
    }
  }
  return values;
}

std::vector<std::string> ArgumentList::stepArguments() {
  std::vector<std::string> values;
  for (size_t i = 0; i < args_.size(); ++i)
    if (!used_[i] && splitStepArgument(args_[i])) {
      used_[i] = true;
      values.push_back(args_[i]);
    }
  return values;
}

std::vector<std::string> ArgumentList::positionals() {
  std::vector<std::string> values;
  for (size_t i = 0; i < args_.size(); ++i)
    if (!used_[i] && args_[i].rfind("--", 0) != 0) {
      used_[i] = true;
      values.push_back(args_[i]);
    }
  return values;
}

void ArgumentList::finish() const {
  for (size_t i = 0; i < args_.size(); ++i) {
    if (used_[i]) continue;
    const bool isOption = args_[i].rfind("-", 0) == 0;
    throwBadUsage(command_ + ": " + (isOption ? "unknown option '" : "unexpected argument '") +
                      args_[i] + "'",
                  "see shapefactor help " + command_);
  }
}

}  // namespace sf::cli
