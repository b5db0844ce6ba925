#pragma once
// Step 5 (METHOD.md): per slab, N polar samples (72 = every 5 degrees) around a
// robust slab centre, ray 0 at a body-fixed direction. Works in the body frame.
#include "core/ContourStack.h"
#include "core/RingStack.h"
#include <vector>

namespace sf {

struct ResampleOptions {
  int rays = 72;                         // samples per ring (360 / rays degrees apart)
  Vec3 reference = -Vec3::UnitY();       // ray 0 = this projected on the slab plane (front)
  float windowDeg = 10.f;                // half-width of the angular window per ray
  int minWindowPoints = 2;               // fewer surface points in the window: ray is filled
  int fitDegree = 2;                     // local fit r(phi) per ray: 1 = line, 2 = parabola
  float maxCurvatureCorrectionMm = 4.f;  // parabola farther than this from the line: use the line
  float starGapMm = 12.f;                // radius gap inside a sector = a second surface
  float outlierMm = 10.f;                // |r - median of angular neighbours| above: outlier
  float minValidFraction = 0.25f;        // rings with fewer measured rays are dropped
  int fillSearchRings = 15;              // rings searched either side to fill a ray
  float centreSigmaSlabs = 3.f;          // Gaussian smoothing of centres along the part; 0 = off
  int smoothIterations = 1;              // [1 2 1] passes across rings (and angle); 0 = off
  // Smoothing across angle rounds off convex peaks (breast apex, hip sides) and
  // shortens girths; across rings it only damps scanner noise along the body.
  bool smoothAcrossAngle = false;
};

// The in-plane frame of a part's rays: u = ray 0, v = axis x u (angles grow from
// u towards v), so (u, v, axis) is right-handed for every part.
struct RayFrame {
  Vec3 u, v, axis;
};
RayFrame rayFrame(const Vec3& axis, const Vec3& reference);

// atan2(y, x) in [0, 2 pi], within 1e-6 rad (four float steps near 2 pi; a
// point just below the +x axis may give 2 pi, the same ray as 0, as atan2 +
// 2 pi does); 0 for the origin.
float polarAngle(float y, float x);

// Throws BadUsage for fewer than 8 rays or a non-positive window; BadInput when
// a slab names a point index outside `pts`. A part made from the same input as
// its rings in `previous` (PartRings::sourceKey: the same slabs, point
// positions, frame and options) takes those rings instead of being resampled:
// a landmark drag's rerun changes two or three of the six parts.
RingStack resample(const ContourStack& contours, const std::vector<Vec3>& pts,
                   const ResampleOptions& options = {}, const RingStack* previous = nullptr);

}  // namespace sf
