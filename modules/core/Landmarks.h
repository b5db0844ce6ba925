#pragma once
// Landmarks in the body frame, each with a confidence in [0, 1] and a warning
// when the detector doubts itself.
#include "core/Types.h"
#include <string>

namespace sf {

struct Landmark {
  Vec3 position = Vec3::Zero();  // body frame, mm
  double confidence = 0.0;       // 1 = a clean, sharp gap apex
  bool manual = false;           // set by the user (file or GUI drag)
  std::string warning;           // empty unless confidence is low
};

struct Landmarks {
  Landmark leftArmpit, rightArmpit, crotch, neck;
  bool valid = false;
};

}  // namespace sf
