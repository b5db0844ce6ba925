#pragma once
// The scan as points in the body frame, coloured by part, height or distance
// to the body mesh, with landmark spheres and their names.
#include "core/BodyFrame.h"
#include "core/Landmarks.h"
#include "core/ScanCleaning.h"
#include "core/Types.h"
#include <array>
#include <memory>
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

// The actors of the last cloud view built into one renderer. The Studio
// clears and rebuilds its view after every landmark drag and on each move of
// the drag's preview; with a cache the next build into the same renderer
// puts back the actors whose inputs are unchanged (the cloud, most
// landmarks: compared by value) instead of making them anew (the landmark
// names' text alone is several ms of FreeType). One renderer per cache:
// actors must not be shared between windows.
class CloudViewCache {
public:
  CloudViewCache();
  ~CloudViewCache();
  CloudViewCache(const CloudViewCache&) = delete;
  CloudViewCache& operator=(const CloudViewCache&) = delete;
  struct Impl;

private:
  friend vtkActor* addCloudView(vtkRenderer*, const struct CloudViewInput&, const struct CloudViewOptions&,
                                CloudViewCache*);
  std::unique_ptr<Impl> impl_;
};

// Empties `renderer` as vtkRenderer::RemoveAllViewProps does, but leaves the
// props' graphics resources alone: those a CloudViewCache puts back keep their
// textures and buffers (VTK's removal releases them, and the next frame made
// the landmark names' text and the cloud's textures anew); props nobody keeps
// free theirs when destroyed.
void removeViewPropsKeepingResources(vtkRenderer* renderer);

// Adds actors to `renderer` (fresh ones, or with `cache` the cached ones
// whose inputs are unchanged); returns the point actor (owned by the renderer);
// the removed points, when shown, are a second point actor.
// Throws BadUsage if points are missing or the chosen colouring lacks its
// per-point data (or its size differs from the points').
vtkActor* addCloudView(vtkRenderer* renderer, const CloudViewInput& input,
                       const CloudViewOptions& options = {}, CloudViewCache* cache = nullptr);

}  // namespace sf::render
