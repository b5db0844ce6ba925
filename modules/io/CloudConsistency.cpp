#include "io/CloudConsistency.h"
#include "core/Error.h"

namespace sf::io {
namespace {
[[noreturn]] void refuse(const std::string& path, const std::string& reason) {
  throw Error(ErrorKind::BadUsage, "cannot write: " + reason, path);
}
}  // namespace

void checkWritable(const PointCloud& cloud, const std::string& path) {
  const size_t n = cloud.points.size();
  if (!cloud.normals.empty() && cloud.normals.size() != n)
    refuse(path, std::to_string(cloud.normals.size()) + " normals for " + std::to_string(n) + " points");
  for (const auto& [name, values] : cloud.extra)
    if (values.size() != n)
      refuse(path, "extra property '" + name + "' has " + std::to_string(values.size()) + " values for " +
                       std::to_string(n) + " points");
  for (size_t f = 0; f < cloud.faces.size(); ++f)
    for (int32_t index : cloud.faces[f])
      if (index < 0 || static_cast<size_t>(index) >= n)
        refuse(path, "face " + std::to_string(f) + " references vertex " + std::to_string(index) +
                         " of " + std::to_string(n));
}

}  // namespace sf::io
