#include "measure/Measure.h"
#include "measure/BodyMeasurer.h"
#include "measure/CloudSections.h"
#include "measure/MeshMeasurer.h"

namespace sf {

Measurements measureMesh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                         const std::vector<uint8_t>& vertexPart, const Landmarks* landmarks,
                         const MeasureOptions& options) {
  const MeshSections body(vertices, faces, vertexPart, options.armRule);
  Measurements m = BodyMeasurer(body, options).measure(landmarks);
  const MeshMeasurer mesh(vertices, faces, vertexPart, body, options);
  if (landmarks && landmarks->valid) {
    mesh.measure(landmarks->crotch.position, landmarks->leftArmpit.position,
                 landmarks->rightArmpit.position, m);
  } else {  // the limbs and shoulders need the armpits and crotch
    m.set("body_volume_l", mesh.volumeLitres());
    m.set("body_mass_kg", mesh.volumeLitres() * options.density);
    m.density = options.density;
  }
  return m;
}

Measurements measureCloud(const std::vector<Vec3>& points, const std::vector<uint8_t>& labels,
                          const Landmarks* landmarks, const MeasureOptions& options) {
  const CloudSections body(points, labels, options.slabHalfWidth, options.profileHalfWidth);
  MeasureOptions cloudOptions = options;
  cloudOptions.profileSmoothing = options.cloudProfileSmoothing;
  return BodyMeasurer(body, cloudOptions).measure(landmarks);
}

}  // namespace sf
