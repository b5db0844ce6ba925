#include "core/Error.h"

namespace sf {
namespace {
std::string compose(const std::string& file, const std::string& step, const std::string& reason,
                    const std::string& hint) {
  std::string text;
  if (!file.empty()) text += file + ": ";
  if (!step.empty()) text += step + ": ";
  text += reason;
  if (!hint.empty()) text += " (" + hint + ")";
  return text;
}
}  // namespace

Error::Error(ErrorKind kind, std::string reason, std::string file, std::string step,
             std::string hint)
    : std::runtime_error(compose(file, step, reason, hint)),
      kind_(kind), reason_(std::move(reason)), file_(std::move(file)), step_(std::move(step)),
      hint_(std::move(hint)) {}

Error Error::withFile(const std::string& file) const {
  return Error(kind_, reason_, file, step_, hint_);
}

Error Error::withStep(const std::string& step) const {
  return Error(kind_, reason_, file_, step, hint_);
}

int Error::exitCode() const {
  switch (kind_) {
    case ErrorKind::BadUsage: return 2;
    case ErrorKind::BadInput: return 3;
    case ErrorKind::Internal: return 1;
  }
  return 1;
}

void throwBadInput(const std::string& file, const std::string& reason, const std::string& hint) {
  throw Error(ErrorKind::BadInput, reason, file, {}, hint);
}

void throwBadUsage(const std::string& reason, const std::string& hint) {
  throw Error(ErrorKind::BadUsage, reason, {}, {}, hint);
}

}  // namespace sf
