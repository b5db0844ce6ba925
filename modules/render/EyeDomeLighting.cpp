#include "render/EyeDomeLighting.h"

#include "core/ParallelFor.h"
#include "render/PointSplatMapper.h"

#include <vtkCamera.h>
#include <vtkInformation.h>
#include <vtkInformationIntegerKey.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sf::render {

namespace {

// The renderer's switch, kept in its information object (VTK keys are
// registered once and freed by VTK at exit).
vtkInformationIntegerKey* eyeDomeKey() {
  static vtkInformationIntegerKey* key = new vtkInformationIntegerKey("EyeDomeLighting", "sf::render");
  return key;
}

// Per unit of response (the mean relative nearness of the 8 neighbours): an
// arm 3 % nearer than the torso behind it outlines the torso's edge in black
// (3 nearer neighbours: exp(-300 * 0.011)), a surface seen at a grazing angle
// (3 neighbours 0.3 % nearer) is darkened by a quarter.
constexpr float kDarkening = 300.f;

// A neighbour this much nearer (relative) is another surface, not a slope.
constexpr float kHoleStep = 0.02f;

// exp(-kDarkening * strength * response) as a factor of 256, tabulated by
// the response: an exp per pixel was a third of the pass.
struct ShadeTable {
  static constexpr int kSteps = 1024;
  float scale = 0;  // response -> step
  uint32_t factor[kSteps + 1];
  explicit ShadeTable(float strength) {
    const float k = kDarkening * std::max(strength, 0.f);
    const float top = k > 0.f ? 8.f / k : 1.f;  // beyond: a factor of exp(-8), black
    scale = float(kSteps) / top;
    for (int i = 0; i <= kSteps; ++i)
      factor[i] = uint32_t(std::lround(256.f * std::exp(-k * top * float(i) / float(kSteps))));
  }
  uint32_t operator()(float response) const { return factor[int(std::min(response * scale, float(kSteps)))]; }
};

uint32_t darken(uint32_t rgba, uint32_t factor) {
  uint32_t out = rgba & 0xff000000u;
  for (int k = 0; k < 3; ++k) out |= ((((rgba >> (8 * k)) & 0xffu) * factor) >> 8) << (8 * k);
  return out;
}

}  // namespace

void setEyeDomeLighting(vtkRenderer* renderer, bool on) {
  if (!renderer || !renderer->GetInformation()) return;
  if (on) renderer->GetInformation()->Set(eyeDomeKey(), 1);
  else renderer->GetInformation()->Remove(eyeDomeKey());
}

bool eyeDomeLightingOn(vtkRenderer* renderer) {
  vtkInformation* info = renderer ? renderer->GetInformation() : nullptr;
  return info && info->Has(eyeDomeKey()) && info->Get(eyeDomeKey()) != 0;
}

EyeDome eyeDomeFor(vtkRenderer* renderer, int pointSize) {
  vtkMatrix4x4* p =
      renderer->GetActiveCamera()->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
  EyeDome shading;
  shading.a = p->GetElement(2, 2);
  shading.b = p->GetElement(2, 3);
  shading.c = p->GetElement(3, 2);
  shading.d = p->GetElement(3, 3);
  // Neighbours one point away: within a point's own square they are the same depth.
  shading.radius = std::max(pointSize, 1) + 1;
  return shading;
}

void shadeEyeDome(uint64_t* keys, size_t keyStride, int width, int height, const EyeDome& shading,
                  std::vector<float>& scratch) {
  if (width <= 0 || height <= 0) return;
  const int r = std::max(shading.radius, 1);
  // Distances with a border of r empty pixels (infinity): the neighbours need no bounds checks.
  const size_t w = size_t(width), stride = w + 2 * size_t(r);
  scratch.resize(stride * (size_t(height) + 2 * size_t(r)));
  std::fill_n(scratch.data(), size_t(r) * stride, INFINITY);  // the border above and below
  std::fill_n(scratch.data() + (size_t(height) + size_t(r)) * stride, size_t(r) * stride, INFINITY);
  float* distance = scratch.data() + size_t(r) * stride + size_t(r);
  const float a = float(shading.a), b = float(shading.b), c = float(shading.c), d = float(shading.d);
  parallelFor(size_t(height), [&](size_t row) {
    const uint64_t* in = keys + row * keyStride;
    float* out = distance + row * stride;
    std::fill_n(out - r, r, INFINITY);  // the border left and right
    std::fill_n(out + w, r, INFINITY);
    for (size_t x = 0; x < w; ++x) {
      const float depth = PointSplatter::keyDepth(in[x]);
      out[x] = INFINITY;
      if (!(depth < 1.f)) continue;  // no point (all ones: NaN)
      const float ndc = 2.f * depth - 1.f;
      out[x] = (ndc * d - b) / (ndc * c - a);  // one division a pixel, not one a neighbour
    }
  });
  const ptrdiff_t s = ptrdiff_t(stride), o = ptrdiff_t(r);
  const ptrdiff_t offsets[8] = {-o, o, -o * s, o * s, -o * s - o, -o * s + o, o * s - o, o * s + o};
  const ShadeTable shade(shading.strength);
  parallelFor(size_t(height), [&](size_t row) {
    const float* line = distance + row * stride;
    uint64_t* pixels = keys + row * keyStride;
    for (size_t x = 0; x < w; ++x) {
      const float here = line[x];
      if (!(here < INFINITY) || !(here > 0.f)) continue;
      const float inverse = 1.f / here;
      float response = 0.f;
      int muchNearer = 0;
      // The share by which each neighbour is nearer (0 when farther or empty).
      for (const ptrdiff_t offset : offsets) {
        const float nearer = std::max(0.f, 1.f - line[ptrdiff_t(x) + offset] * inverse);
        response += nearer;
        muchNearer += nearer > kHoleStep;
      }
      // Nearer on (nearly) every side: the far side of the body seen through
      // a gap between the near side's points, not an edge; left as it is
      // (shaded, such pixels speckled a dense scan with black).
      if (muchNearer >= 6) continue;
      if (response > 0.f)
        pixels[x] = (pixels[x] & 0xffffffff00000000ull) | darken(uint32_t(pixels[x]), shade(response * 0.125f));
    }
  });
}

}  // namespace sf::render
