#pragma once
// Camera presets for every view (ViewKind.h documents the directions).
#include "render/ViewKind.h"

class vtkRenderer;

namespace sf::render {

// Points the renderer's active camera along the preset's direction, Z up,
// parallel projection off, and fits the visible props (ResetCamera) with a small
// margin. Call after the view's actors are added.
void applyCamera(vtkRenderer* renderer, CameraPreset preset);

}  // namespace sf::render
