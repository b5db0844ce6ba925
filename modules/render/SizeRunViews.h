#pragma once
// The two figures of a size run (grading report): the graded bodies side by
// side in one row, seen from the front or the side (the line-up), and the
// tape lines at bust, waist and hip of every size nested in one plot per
// girth (the classic grading figure). Labels are world-space stroke text, so
// a figure looks the same at every export size. Both are framed by the Front
// camera preset (the contour plot lies in the plane it faces).
#include "core/Types.h"
#include "render/ColorMap.h"
#include "render/ViewKind.h"
#include <string>
#include <vector>

class vtkRenderer;

namespace sf::render {

// The colour of size `index` of `count` in both figures (dark to light along
// the viridis map, so a nest reads from the smallest size out).
Rgb sizeRunColor(int index, int count);

struct LineupBody {
  const std::vector<Vec3>* vertices = nullptr;  // required, body frame (mm, Z up, floor z = 0)
  std::string label;                            // drawn under the feet
};

struct LineupInput {
  const std::vector<Triangle>* faces = nullptr;  // required: every body's layout
  std::vector<LineupBody> bodies;                // left to right
  CameraPreset facing = CameraPreset::Front;     // Front or Side (Back, Iso: as Front)
};

// Adds the bodies, each moved sideways (as seen from `facing`) to its place in
// the row with a gap of a fifth of the widest body, and its label. Frame with
// applyCamera(renderer, facing). Throws BadUsage for missing inputs.
void addLineupView(vtkRenderer* renderer, const LineupInput& input);

struct ContourPanel {
  std::string title;                       // e.g. "bust"
  std::vector<std::vector<Vec2>> outlines;  // per size (body frame x, y, mm); empty: none
};

struct ContourPlotInput {
  std::vector<std::string> labels;   // per size, for the legend
  std::vector<ContourPanel> panels;  // left to right
};

// Adds one panel per girth: the closed outlines in the size colours, seen from
// above (x to the right, the front (-y) down), a title above, "front" below, a
// 100 mm scale bar and the legend to the right. Frame with the Front preset.
// Throws BadUsage without a panel or with an outline count unlike the labels'.
void addContourPlot(vtkRenderer* renderer, const ContourPlotInput& input);

}  // namespace sf::render
