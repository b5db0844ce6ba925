#pragma once
// What the clean step removed from a scan before the body frame: per input
// point why it is not the body, the points themselves (to show them), the
// floor plane when one was found, and the scan's noise level.
#include "core/Types.h"
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sf {

// Why a point is not the body; the numbers are stored, 0 is a body point.
enum class PointCause : uint8_t { Body = 0, Floor = 1, Outlier = 2, Object = 3 };

// The .parts value (DESIGN.md) of a point that is not the body.
constexpr uint8_t kNotBodyPart = 255;

// The plane normal . p = offset in the scan frame (mm), normal of unit length
// pointing up, towards the body.
struct FloorPlane {
  Vec3d normal = Vec3d::UnitZ();
  double offset = 0.0;
  double height(const Vec3& p) const { return normal.dot(p.cast<double>()) - offset; }
};

struct ScanCleaning {
  std::vector<uint8_t> cause;           // one PointCause per input point, input order
  std::vector<Vec3> removedPoints;      // the non-body points, scan frame, input order
  std::vector<Vec3> removedNormals;     // theirs, when the scan had normals
  std::map<std::string, std::vector<float>> removedExtra;  // their extra properties
  std::optional<FloorPlane> floor;      // the plane the feet stand on, if any
  double noiseMm = 0.0;                 // estimated scanner noise (sigma)
  double spacingMm = 0.0;               // median distance to the nearest point
  // A scan noisier than the reference: the body's points brought to the
  // reference noise (docs/cleaning.md), in the loaded order of body points;
  // empty otherwise. The clean step puts them in the scan and keeps the
  // loaded ones in loadedBodyPoints (to run again from the loaded scan).
  std::vector<Vec3> bodyOnSurface;
  std::vector<Vec3> loadedBodyPoints;

  size_t count(PointCause c) const {
    size_t n = 0;
    for (uint8_t v : cause) n += v == uint8_t(c);
    return n;
  }
};

}  // namespace sf
