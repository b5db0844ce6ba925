#pragma once
// Landmarks in the body frame, each with a confidence in [0, 1] and a warning
// when the detector doubts itself. The first four come from the landmark step
// (frontal silhouette); the others are found on the body mesh by the measure
// step (docs/measurements.md). Every landmark can be reached by name.
#include "core/Types.h"
#include <array>
#include <string>

namespace sf {

struct Landmark {
  Vec3 position = Vec3::Zero();  // body frame, mm
  double confidence = 0.0;       // 1 = a clean, sharp gap apex
  bool manual = false;           // set by the user (file or GUI drag)
  bool located = false;          // measured landmarks: found on this body
  std::string warning;           // empty unless confidence is low
};

struct Landmarks {
  // From the landmark step (valid says they are set).
  Landmark leftArmpit, rightArmpit, crotch, neck;
  // From the measure step (each one's `located` says it is set).
  Landmark leftAcromion, rightAcromion, cervicale, leftWrist, rightWrist, leftKnee, rightKnee,
      leftAnkle, rightAnkle, navel;
  bool valid = false;

  // Names as in report.json, in the order of the members above.
  static constexpr std::array<const char*, 14> kNames = {
      "left_armpit",  "right_armpit", "crotch",     "neck",      "left_acromion",
      "right_acromion", "cervicale",  "left_wrist", "right_wrist", "left_knee",
      "right_knee",   "left_ankle",   "right_ankle", "navel"};
  static constexpr size_t kCount = kNames.size();
  static constexpr size_t kDetectedCount = 4;  // the landmark step's, first in kNames

  Landmark& at(size_t i) { return *members()[i]; }
  const Landmark& at(size_t i) const { return *const_cast<Landmarks*>(this)->members()[i]; }
  // Index of a name in kNames; kCount when unknown.
  static size_t indexOf(const std::string& name) {
    for (size_t i = 0; i < kCount; ++i)
      if (name == kNames[i]) return i;
    return kCount;
  }
  // Whether landmark i is set on this body.
  bool has(size_t i) const { return i < kDetectedCount ? valid : at(i).located; }

private:
  std::array<Landmark*, kCount> members() {
    return {&leftArmpit, &rightArmpit, &crotch,    &neck,      &leftAcromion,
            &rightAcromion, &cervicale, &leftWrist, &rightWrist, &leftKnee,
            &rightKnee, &leftAnkle,   &rightAnkle, &navel};
  }
};

}  // namespace sf
