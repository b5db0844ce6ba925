#pragma once
// Step 1 (METHOD.md): the body frame from a scan by PCA. Up = largest spread,
// oriented head-up (the head is narrower than the spread feet); depth =
// smallest spread, oriented so the feet point forward (-Y); then +X is the
// subject's own left because the frame is a proper rotation. The floor is
// put at z = 0 and stature is estimated with the hidden head top restored.
#include "core/BodyFrame.h"
#include "core/ScanCleaning.h"
#include <optional>
#include <vector>

namespace sf {

struct AlignOptions {
  // Scanners stand level: when the PCA up axis is within this angle of a scan
  // axis, that axis is taken as exact (PCA tilts by posture, not by scanner).
  double snapToAxisDeg = 2.0;
  double footSlabMm = 40.0;   // height of the slab whose centroid shows the toes
  double headCapMm = 30.0;    // top band used to fit the head-top paraboloid
  int floorPoints = 10;       // the floor is the mean height of this many lowest points
  // The floor the feet stand on (clean step), scan frame: when known, up is
  // its normal and z = 0 is the plane itself, not the lowest points.
  std::optional<FloorPlane> floor;
};

// Throws sf::Error (BadInput) when the cloud does not look like a standing
// human (too few points, no elongated main axis, implausible height).
BodyFrame alignBody(const std::vector<Vec3>& scanMm, const AlignOptions& options = {});

// The scan points mapped into the body frame.
std::vector<Vec3> toBodyFrame(const BodyFrame& frame, const std::vector<Vec3>& scanMm);

}  // namespace sf
