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
    mesh.addVolume(mesh.volumeLitres(), m);
    return m;
  }
  const Vec3& left = landmarks->leftArmpit.position;
  const Vec3& right = landmarks->rightArmpit.position;
  const double crotch = landmarks->crotch.position.z();
  // Four independent tasks of about equal work, two per core on two cores
  // (docs/measurements.md "Speed").
  Measurements m;
  LimbSizes limbs;
  double litres = 0;
  parallelFor(4, [&](size_t task) {
    if (task == 0) {
      m = BodyMeasurer(body, options).measure(landmarks);
      mesh.addTrunkSizes(left, right, m, landmarks);
    } else if (task == 1) {
      limbs.leftLeg = mesh.leg(Part::LeftLeg, crotch, landmarks);
      limbs.rightLeg = mesh.leg(Part::RightLeg, crotch, landmarks);
    } else if (task == 2) {
      limbs.leftArm = mesh.arm(Part::LeftArm, left);
      limbs.rightArm = mesh.arm(Part::RightArm, right);
    } else {
      litres = mesh.volumeLitres();
    }
  });
  mesh.addLimbSizes(limbs, m, landmarks);
  mesh.addVolume(litres, m);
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
