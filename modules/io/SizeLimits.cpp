#include "io/SizeLimits.h"
#include "core/Error.h"

namespace sf::io {

void checkPointCount(const std::string& path, size_t declared, size_t maxPoints,
                     size_t bytesPerPoint) {
  if (declared <= maxPoints) return;
  double megabytes = static_cast<double>(declared) * static_cast<double>(bytesPerPoint) / 1e6;
  throwBadInput(path,
                "header declares " + std::to_string(declared) + " points, which would need " +
                    std::to_string(static_cast<long long>(megabytes)) + " MB; limit is " +
                    std::to_string(maxPoints) + " points",
                "if the file is genuine, raise the limit: load step parameter max_points, "
                "e.g. shapefactor process --load.max_points=N");
}

}  // namespace sf::io
