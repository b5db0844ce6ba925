#include "measure/Measure.h"
#include "measure/BodyMeasurer.h"
#include "measure/CloudSections.h"

namespace sf {

Measurements measureMesh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                         const std::vector<uint8_t>& vertexPart, const Landmarks* landmarks,
                         const MeasureOptions& options) {
  const MeshSections body(vertices, faces, vertexPart, options.armRule);
  return BodyMeasurer(body, options).measure(landmarks);
}

Measurements measureCloud(const std::vector<Vec3>& points, const std::vector<uint8_t>& labels,
                          const Landmarks* landmarks, const MeasureOptions& options) {
  const CloudSections body(points, labels, options.slabHalfWidth, options.profileHalfWidth);
  MeasureOptions cloudOptions = options;
  cloudOptions.profileSmoothing = options.cloudProfileSmoothing;
  return BodyMeasurer(body, cloudOptions).measure(landmarks);
}

}  // namespace sf
