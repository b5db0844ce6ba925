#pragma once
// Thrown by Pipeline::run when the progress callback asks to stop. It is an
// sf::Error so every caller that reports errors also reports a cancellation.
#include "core/Error.h"
#include <string>

namespace sf {

class PipelineCancelled : public Error {
public:
  explicit PipelineCancelled(const std::string& kind)
      : Error(ErrorKind::Internal, "cancelled before the " + kind + " step"), kind_(kind) {}
  const std::string& kind() const { return kind_; }  // the slot that did not run

private:
  std::string kind_;
};

}  // namespace sf
