#pragma once
// The result of resample: per part, rings of N polar samples (72 by default,
// every 5 degrees) around each slab's centre, with a quality record per ring.
#include "core/Types.h"
#include <vector>

namespace sf {

struct RingQuality {
  int emptyRays = 0;        // rays with no scan data in their sector
  int filledRays = 0;       // rays whose radius was interpolated
  int multiHitRays = 0;     // rays meeting the surface more than once (not star-shaped)
  int radiusOutliers = 0;   // samples far from their neighbours' radius
  float centreJump = 0.f;   // mm from the previous ring's centre
  bool starShaped() const { return multiHitRays == 0; }
  // 0 = perfect; larger is worse. Used to rank rings for inspection.
  float badness(int rays) const {
    return (emptyRays + 0.5f * multiHitRays + radiusOutliers) / float(rays > 0 ? rays : 1) +
           0.01f * centreJump;
  }
};

struct Ring {
  float level = 0.f;              // along the part axis, mm
  Vec3 centre = Vec3::Zero();     // body frame
  std::vector<Vec3> samples;      // N points, body frame, ray 0 first
  std::vector<uint8_t> filled;    // 1 where the sample was interpolated
  RingQuality quality;
};

struct PartRings {
  Part part = Part::Torso;
  Vec3 axis = Vec3::UnitZ();
  std::vector<Ring> rings;        // bottom (or proximal) first
  // Levels of the part's first and last points along the axis (the data may
  // reach past the end rings, e.g. the top of the head); mesh caps reach them.
  float extentLo = 0.f, extentHi = 0.f;
  // A digest of what these rings were made from (resample: the part's slabs,
  // their points' positions, the frame and the options); 0 = unknown.
  uint64_t sourceKey = 0;
};

struct RingStack {
  int rays = 72;
  std::array<PartRings, kPartCount> parts;
};

}  // namespace sf
