#include "io/CloudValidation.h"
#include "core/Error.h"

namespace sf::io {
namespace {

void checkFinite(const PointCloud& cloud, const std::string& path) {
  size_t bad = 0, first = 0;
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    if (cloud.points[i].allFinite()) continue;
    if (bad++ == 0) first = i;
  }
  if (bad > 0)
    throwBadInput(path, std::to_string(bad) + " points have NaN or infinite coordinates (first: point " +
                            std::to_string(first) + ")",
                  "clean the scan in its scanner software");
}

void checkFaces(const PointCloud& cloud, const std::string& path) {
  const auto n = static_cast<int64_t>(cloud.points.size());
  for (size_t f = 0; f < cloud.faces.size(); ++f) {
    for (int32_t index : cloud.faces[f]) {
      if (index >= 0 && index < n) continue;
      throwBadInput(path, "face index out of range: triangle " + std::to_string(f) +
                              " references vertex " + std::to_string(index) + " but there are " +
                              std::to_string(n) + " vertices");
    }
  }
}

void checkLengths(const PointCloud& cloud, const std::string& path) {
  if (!cloud.normals.empty() && cloud.normals.size() != cloud.points.size())
    throwBadInput(path, "the number of normals differs from the number of points");
  for (const auto& [name, values] : cloud.extra)
    if (values.size() != cloud.points.size())
      throwBadInput(path, "extra property '" + name + "' has the wrong number of values");
}

}  // namespace

void validateCloud(const PointCloud& cloud, const std::string& path, const ReadOptions& opts) {
  if (cloud.points.size() < opts.minPoints)
    throwBadInput(path, "only " + std::to_string(cloud.points.size()) + " points; at least " +
                            std::to_string(opts.minPoints) + " are needed for a body scan");
  checkLengths(cloud, path);
  checkFinite(cloud, path);
  checkFaces(cloud, path);
}

}  // namespace sf::io
