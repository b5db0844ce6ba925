#pragma once
// Eye-dome lighting: a screen-space depth cue that darkens each pixel by how
// much nearer its neighbours are, so a raw point cloud shows its surface
// (folds, the arm in front of the torso) without normals.
//
// It is computed on the CPU from the depth image the cloud's point splatter
// (render/PointSplatMapper.h) already has, on both cores: a few ms a frame,
// so it stays on while the camera moves. VTK's vtkEDLShading pass did the
// same with several full-screen GL passes, about 130 ms a frame under Mesa
// llvmpipe. Only the splatted clouds are shaded; meshes and glyphs are lit
// as they are.
#include <cstddef>
#include <cstdint>
#include <vector>

class vtkRenderer;

namespace sf::render {

// Turns the shading of `renderer`'s point clouds on or off (kept with the
// renderer: clouds added later are shaded too).
void setEyeDomeLighting(vtkRenderer* renderer, bool on);
bool eyeDomeLightingOn(vtkRenderer* renderer);

// How window depth (0..1, GL's) maps to distance along the view axis, from
// the projection's last two rows: distance = (ndc * d - b) / (ndc * c - a)
// with ndc = 2 depth - 1 (a, b: row 3's z and w terms; c, d: row 4's).
struct EyeDome {
  double a = -1, b = 0, c = 0, d = 1;  // an orthographic unit projection
  int radius = 2;                      // pixels to the neighbours
  float strength = 1.f;                // 1: the Studio's shading
};

// The shading for `renderer`'s camera; radius from the points' size.
EyeDome eyeDomeFor(vtkRenderer* renderer, int pointSize);

// Shades a width x height image of point splatter keys in place (depth's
// float bits in the high 32 bits, RGBA in the low ones; row y at
// keys + y * stride): each pixel with a point (depth < 1) is darkened by the
// share its 8 neighbours at `radius` pixels are nearer (relative to its
// distance); neighbours outside the image or without a point add nothing.
// Rows run on the machine's cores; `scratch` holds the distances.
void shadeEyeDome(uint64_t* keys, size_t stride, int width, int height, const EyeDome& shading,
                  std::vector<float>& scratch);

}  // namespace sf::render
