#pragma once
// The result of slice: per part, slabs of points (body frame). A slab holds the
// indices of the scan points within half a step of its level along the part's
// slicing axis (vertical for the trunk, the limb axis for arms if so chosen).
#include "core/Types.h"
#include <vector>

namespace sf {

struct Slab {
  float level = 0.f;            // position along the slicing axis, mm
  std::vector<int32_t> points;  // indices into the scan
};

struct PartContours {
  Part part = Part::Torso;
  Vec3 axis = Vec3::UnitZ();    // slicing axis (unit); slab planes are normal to it
  Vec3 origin = Vec3::Zero();   // level 0 on the axis
  float step = 2.f;             // mm between slabs
  std::vector<Slab> slabs;      // ordered by level, bottom (or proximal) first
};

struct ContourStack {
  std::array<PartContours, kPartCount> parts;
};

}  // namespace sf
