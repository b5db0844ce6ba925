#pragma once
// Typed errors: what went wrong, in which file or step, why, and what to do.
// The CLI maps the kind to its exit code (DESIGN.md: 2 usage, 3 data, 1 other);
// the GUI shows message() in a dialog and the log panel.
#include <stdexcept>
#include <string>

namespace sf {

enum class ErrorKind {
  BadUsage,  // the caller asked for something impossible (flag, parameter)
  BadInput,  // a file or its content cannot be used
  Internal,  // a bug or an environment failure (disk full, plugin broken)
};

class Error : public std::runtime_error {
public:
  Error(ErrorKind kind, std::string reason, std::string file = {}, std::string step = {},
        std::string hint = {});

  ErrorKind kind() const { return kind_; }
  const std::string& reason() const { return reason_; }
  const std::string& file() const { return file_; }
  const std::string& step() const { return step_; }
  const std::string& hint() const { return hint_; }

  // One line for humans: "<file>: <step>: <reason> (<hint>)".
  std::string message() const { return what(); }

  // A copy naming a file (used when a low-level reader throws without it).
  Error withFile(const std::string& file) const;
  Error withStep(const std::string& step) const;

  int exitCode() const;

private:
  ErrorKind kind_;
  std::string reason_, file_, step_, hint_;
};

// Shorthands for the common cases.
[[noreturn]] void throwBadInput(const std::string& file, const std::string& reason,
                                const std::string& hint = {});
[[noreturn]] void throwBadUsage(const std::string& reason, const std::string& hint = {});

}  // namespace sf
