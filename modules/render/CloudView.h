#pragma once
// The scan as points in the body frame, coloured by part, height or distance
// to the body mesh, with landmark spheres and their names.
#include "core/Landmarks.h"
#include "core/Types.h"
#include <optional>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace sf::render {

enum class CloudColoring { Part, Height, Distance };

struct CloudViewInput {
  const std::vector<Vec3>* points = nullptr;      // body frame, mm (required)
  const std::vector<uint8_t>* parts = nullptr;    // one Part per point (for Part colouring)
  const std::vector<float>* distances = nullptr;  // one per point, mm (for Distance colouring;
                                                  // see mesh/MeshDistance.h)
  const Landmarks* landmarks = nullptr;           // optional glyphs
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
  // 0 = draw every point. Otherwise every k-th point (k = ceil(n / maxPoints)):
  // llvmpipe costs about 1 us of CPU per point and frame, so an interactive
  // view of a 320k-point scan keeps ~100k while the camera moves.
  size_t maxPoints = 0;
};

// Adds fresh actors to `renderer`; returns the point actor (owned by the renderer).
// Throws BadUsage if points are missing or the chosen colouring lacks its
// per-point data (or its size differs from the points').
vtkActor* addCloudView(vtkRenderer* renderer, const CloudViewInput& input,
                       const CloudViewOptions& options = {});

// A cloud split into two actors for interactive views: `coarse`, every k-th
// point (k = ceil(n / coarsePoints)), and `detail`, all the others. Together
// they draw every point once, with one colour range; hiding `detail` while the
// camera moves keeps rotation fluid (under llvmpipe a frame costs about
// 0.5 us of CPU per point) and the still view shows the full cloud. Landmarks
// and the scalar bar belong to the coarse level. `detail` is null when the
// cloud has at most coarsePoints points.
struct CloudLevels {
  vtkActor* coarse = nullptr;
  vtkActor* detail = nullptr;
};
constexpr size_t kInteractiveCloudPoints = 100000;
CloudLevels addCloudLevels(vtkRenderer* renderer, const CloudViewInput& input,
                           const CloudViewOptions& options = {},
                           size_t coarsePoints = kInteractiveCloudPoints);

}  // namespace sf::render
