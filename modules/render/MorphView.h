#pragma once
// A morphed (or any) body mesh, smooth-shaded, with optional requested vs
// achieved sizes as text.
#include "core/Types.h"
#include <string>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace sf::render {

struct SizeLine {
  std::string name;      // e.g. "bust"
  double requested = 0;  // mm
  double achieved = 0;   // mm
};

struct MorphViewInput {
  const std::vector<Vec3>* vertices = nullptr;   // required
  const std::vector<Triangle>* faces = nullptr;  // required
  std::vector<SizeLine> sizes;                   // shown bottom-left if not empty (scaled
                                                 // with the view, clear of the body)
  std::string title;                             // shown above the sizes if not empty
};

struct MorphViewOptions {
  std::array<double, 3> color{0.85, 0.72, 0.62};
};

// Adds fresh actors; returns the mesh actor. Throws BadUsage for missing inputs.
vtkActor* addMorphView(vtkRenderer* renderer, const MorphViewInput& input,
                       const MorphViewOptions& options = {});

// Moves the vertices of a mesh actor made by addMorphView or addHeatmapView
// (same count, same faces); normals follow on the next render. Fast path for
// interactive morphing.
void updateMeshVertices(vtkActor* meshActor, const std::vector<Vec3>& vertices);

}  // namespace sf::render
