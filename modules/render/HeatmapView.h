#pragma once
// A body mesh coloured per vertex by a scalar field (e.g. a shape factor's
// magnitude, its signed normal component, R^2, residual RMS) with a scalar bar.
#include "core/Types.h"
#include "render/ColorMap.h"
#include <optional>
#include <string>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace sf::render {

struct HeatmapViewInput {
  const std::vector<Vec3>* vertices = nullptr;   // required
  const std::vector<Triangle>* faces = nullptr;  // required
  const std::vector<float>* values = nullptr;    // one per vertex, required
  std::string fieldName;                         // scalar bar title, e.g. "bust factor"
  std::string unit;                              // e.g. "mm/mm"; empty for none
};

struct HeatmapViewOptions {
  // Unset: Diverging if the values have both signs and the smaller side reaches
  // a tenth of the larger (a signed field), Viridis otherwise.
  std::optional<ColorMapKind> colorMap;
  std::optional<std::array<double, 2>> range;  // auto (finite min..max) if unset
  bool showScalarBar = true;
};

// Adds fresh actors; returns the mesh actor. Throws BadUsage for missing
// inputs, a value count different from the vertex count, or bad face indices.
vtkActor* addHeatmapView(vtkRenderer* renderer, const HeatmapViewInput& input,
                         const HeatmapViewOptions& options = {});

// Replaces the per-vertex values of a heatmap actor (same count) keeping its range.
void updateHeatmapValues(vtkActor* heatmapActor, const std::vector<float>& values);

}  // namespace sf::render
