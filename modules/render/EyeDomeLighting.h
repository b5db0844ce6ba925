#pragma once
// Eye-dome lighting (vtkEDLShading): a screen-space depth cue that darkens
// each pixel by how much nearer its neighbours are, so a raw point cloud shows
// its surface (folds, arm against torso) without normals. It costs a few
// full-screen passes per frame, independent of the number of points.
class vtkRenderer;

namespace sf::render {

// Turns the shading on or off for everything `renderer` draws (an OpenGL
// renderer; others are left as they are).
void setEyeDomeLighting(vtkRenderer* renderer, bool on);
bool eyeDomeLightingOn(vtkRenderer* renderer);

}  // namespace sf::render
