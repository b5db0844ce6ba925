#pragma once
// The scan as points in the body frame, coloured by part, height or distance
// to the body mesh, with landmark spheres and their names.
#include "core/BodyFrame.h"
#include "core/Landmarks.h"
#include "core/ScanCleaning.h"
#include "core/Types.h"
#include <array>
#include <optional>
#include <vector>
#include <vtkSmartPointer.h>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace sf::render {

enum class CloudColoring { Part, Height, Distance };

struct CloudViewInput {
  const std::vector<Vec3>* points = nullptr;      // body frame, mm (required)
  const std::vector<uint8_t>* parts = nullptr;    // one Part per point (for Part colouring)
  const std::vector<float>* distances = nullptr;  // one per point, mm (for Distance colouring;
                                                  // see mesh/MeshDistance.h)
  const Landmarks* landmarks = nullptr;           // optional glyphs
  // What the clean step removed (floor, stray points, objects), in the same
  // frame as points (see removedPointsShown): drawn grey with showRemoved.
  const std::vector<Vec3>* removed = nullptr;
};

struct CloudViewOptions {
  CloudColoring coloring = CloudColoring::Part;
  float pointSize = 2.f;
  bool showLandmarks = true;
  bool showLandmarkNames = true;
  float landmarkRadiusMm = 12.f;
  // Height/Distance colour range; unset: height min..max, distance 0..98th percentile.
  std::optional<std::array<double, 2>> range;
  bool showScalarBar = true;                   // for Height/Distance colouring
  bool showRemoved = true;                     // input.removed in kRemovedGrey
};

// The colour of removed points: a mid grey that neither part colour nor the
// white background uses.
constexpr std::array<unsigned char, 3> kRemovedGrey = {150, 150, 150};

// The clean step's removed points in the frame the cloud is shown in: the
// body frame when there is one (after align), else the scan's.
std::vector<Vec3> removedPointsShown(const ScanCleaning& cleaning, const BodyFrame* frame);

// What addCloudView builds from the point positions alone (their drawing
// order and VTK arrays). A view keeps one between scene rebuilds: after a
// landmark drag or a rerun the points are the same, only their colours and the
// glyphs change, and the points are not ordered and converted again.
struct CloudPointCache {
  std::vector<Vec3> points;               // the positions it was built from
  std::vector<uint32_t> order;            // drawing order: points[order[k]] is drawn k-th
  vtkSmartPointer<vtkPolyData> geometry;  // the ordered points and their vertex cells
};

// Adds fresh actors to `renderer`; returns the point actor (owned by the renderer);
// the removed points, when shown, are a second point actor. With a cache, the
// points' geometry is reused when the positions equal the cached ones (and
// cached otherwise).
// Throws BadUsage if points are missing or the chosen colouring lacks its
// per-point data (or its size differs from the points').
vtkActor* addCloudView(vtkRenderer* renderer, const CloudViewInput& input,
                       const CloudViewOptions& options = {}, CloudPointCache* cache = nullptr);

}  // namespace sf::render
