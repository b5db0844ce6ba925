#include "measure/Measure.h"
#include "core/ParallelFor.h"
#include "measure/BodyMeasurer.h"
#include "measure/CloudSections.h"
#include "measure/MeshMeasurer.h"
#include "core/Error.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace sf {

namespace {

void checkGivenLandmarks(const MeasureOptions& options) {
  const auto& names = givenLandmarkNames();
  for (const auto& [name, position] : options.givenLandmarks)
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw Error(ErrorKind::BadUsage, "measure: no landmark '" + name + "' to place by hand", {}, "measure",
                  "the landmarks that can be given: left/right_acromion, cervicale, left/right_wrist, "
                  "left/right_knee, left/right_ankle, navel");
}

// The measured landmarks the user placed by hand (manual and located) among
// the given ones; nullopt when there are none (the options hold as they are).
std::optional<MeasureOptions> withPlacedLandmarks(const Landmarks* landmarks, const MeasureOptions& options) {
  std::optional<MeasureOptions> out;
  for (size_t i = Landmarks::kDetectedCount; landmarks && i < Landmarks::kCount; ++i) {
    const Landmark& l = landmarks->at(i);
    if (!l.manual || !l.located) continue;
    if (!out) out = options;
    out->givenLandmarks.emplace(Landmarks::kNames[i], l.position);
  }
  return out;
}

// The lowest and highest z of the mesh (as BodySections finds them).
std::pair<double, double> heightRange(const std::vector<Vec3>& vertices) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const Vec3& p : vertices) {
    low = std::min(low, double(p.z()));
    high = std::max(high, double(p.z()));
  }
  return {low, high};
}

}  // namespace

Measurements measureMesh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                         const std::vector<uint8_t>& vertexPart, const Landmarks* landmarks,
                         const MeasureOptions& requested) {
  validateMeshInput(vertices, faces, vertexPart);  // before anything reads a face's parts
  const std::optional<MeasureOptions> placed = withPlacedLandmarks(landmarks, requested);
  const MeasureOptions& options = placed ? *placed : requested;
  checkGivenLandmarks(options);
  const auto [lowestZ, topZ] = heightRange(vertices);
  // Heights from the floor plane when the clean step found one (MeasureOptions::floorZ).
  const double floorZ = std::isfinite(options.floorZ) ? options.floorZ : lowestZ;
  const MeshMeasurer mesh(vertices, faces, vertexPart, floorZ, topZ - lowestZ, options);
  if (!landmarks || !landmarks->valid) {  // the limbs and shoulders need the armpits and crotch
    const MeshSections body(vertices, faces, vertexPart, options.armRule, MeshSections::InputChecked{});
    Measurements m = BodyMeasurer(body, options).measure(landmarks);
    mesh.addVolume(mesh.volumeLitres(), m);
    addBustRingDeficit(options, m);
    return m;
  }
  const Vec3& left = landmarks->leftArmpit.position;
  const Vec3& right = landmarks->rightArmpit.position;
  const double crotch = landmarks->crotch.position.z();
  // Six independent tasks, task i on core i mod 2 of two, in two halves of
  // about the same CPU (thread CPU on the dense scan's body, ms): the trunk's
  // sections and sizes (11), the left arm (3) and the acromions (1.6) on one;
  // the volume (5), the legs (7.3) and the right arm (3) on the other
  // (docs/performance.md "resample and measure, session 8").
  std::optional<MeshSections> trunk;
  Measurements m;
  LimbSizes limbs;
  Shoulders shoulders;
  double litres = 0;
  parallelFor(6, [&](size_t task) {
    switch (task) {
      case 0:
        trunk.emplace(vertices, faces, vertexPart, options.armRule, MeshSections::InputChecked{});
        m = BodyMeasurer(*trunk, options).measure(landmarks);
        mesh.addNeckAndBack(*trunk, left, right, m);
        break;
      case 1: litres = mesh.volumeLitres(); break;
      case 2: limbs.leftArm = mesh.arm(Part::LeftArm, left); break;
      case 3:
        limbs.leftLeg = mesh.leg(Part::LeftLeg, crotch);
        limbs.rightLeg = mesh.leg(Part::RightLeg, crotch);
        break;
      case 4: shoulders = mesh.shoulders(left, right); break;
      default: limbs.rightArm = mesh.arm(Part::RightArm, right); break;
    }
  });
  mesh.addShoulders(shoulders, m);
  mesh.addLimbSizes(limbs, m);
  mesh.addVolume(litres, m);
  addBustRingDeficit(options, m);
  return m;
}

MeasureOptions bodyMeshOptions() {
  MeasureOptions o;
  o.buttockPlateau = 1.5;
  o.buttockPlateauShare = 0.7;
  o.bustPlateau = 0.5;
  o.bustPlateauShare = 0.7;
  // The rings carry the scan's noise (a few tenths of a mm from ring to
  // ring): the fold search smooths the front profile as on scan points.
  o.profileSmoothing = o.cloudProfileSmoothing;
  o.bustRingDeficit = kBustRingDeficitMm;
  return o;
}

void addBustRingDeficit(const MeasureOptions& options, Measurements& m) {
  const auto bust = m.get("bust");
  const auto level = m.levels.find("bust");
  if (!bust || level == m.levels.end() || options.bustRingDeficit == 0) return;
  m.set("bust", *bust + options.bustRingDeficit, level->second);
  m.bustRingDeficit = options.bustRingDeficit;
}

Measurements measureCloud(const std::vector<Vec3>& points, const std::vector<uint8_t>& labels,
                          const Landmarks* landmarks, const MeasureOptions& options) {
  const CloudSections body(points, labels, options.slabHalfWidth, options.profileHalfWidth);
  MeasureOptions cloudOptions = options;
  cloudOptions.profileSmoothing = options.cloudProfileSmoothing;
  return BodyMeasurer(body, cloudOptions).measure(landmarks);
}

}  // namespace sf
