#include "measure/Measure.h"
#include "core/ParallelFor.h"
#include "measure/BodyMeasurer.h"
#include "measure/CloudSections.h"
#include "measure/MeshMeasurer.h"

namespace sf {

Measurements measureMesh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                         const std::vector<uint8_t>& vertexPart, const Landmarks* landmarks,
                         const MeasureOptions& options) {
  const MeshSections body(vertices, faces, vertexPart, options.armRule);
  const MeshMeasurer mesh(vertices, faces, vertexPart, body, options);
  if (!landmarks || !landmarks->valid) {  // the limbs and shoulders need the armpits and crotch
    Measurements m = BodyMeasurer(body, options).measure(landmarks);
    m.set("body_volume_l", mesh.volumeLitres());
    m.set("body_mass_kg", mesh.volumeLitres() * options.density);
    m.density = options.density;
    return m;
  }
  const Vec3& left = landmarks->leftArmpit.position;
  const Vec3& right = landmarks->rightArmpit.position;
  // The limbs do not depend on the trunk's sizes: on a second core
  // (docs/measurements.md "Speed").
  Measurements m;
  LimbSizes limbs;
  parallelFor(2, [&](size_t task) {
    if (task == 1) {
      limbs = mesh.limbs(landmarks->crotch.position.z(), left, right);
      return;
    }
    m = BodyMeasurer(body, options).measure(landmarks);
    mesh.addTrunkSizes(left, right, m);
  });
  mesh.addLimbSizes(limbs, m);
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
