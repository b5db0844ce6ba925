// The cloud's eye-dome lighting (render/EyeDomeLighting.h), computed on the
// CPU from the splatter's depth: pixels beside a nearer surface are darkened,
// a flat surface facing the camera keeps its colour, and the toggle off
// gives the plain colours back.
#include "render/Camera.h"
#include "render/CloudView.h"
#include "render/ColorMap.h"
#include "render/EyeDomeLighting.h"
#include "render/FigureExport.h"
#include "render/ImageCompare.h"
#include "render/PointSplatMapper.h"
#include "render/RgbaImage.h"
#include "core/PartLabels.h"
#include <gtest/gtest.h>
#include <vtkRenderer.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace sf;
using namespace sf::render;

// A perspective projection with the near and far planes at 100 and 1000.
EyeDome perspective() {
  const double n = 100, f = 1000;
  EyeDome s;
  s.a = -(f + n) / (f - n);
  s.b = -2 * f * n / (f - n);
  s.c = -1;
  s.d = 0;
  return s;
}

// GL's window depth of a point `distance` in front of that camera.
float windowDepth(double distance, const EyeDome& s) {
  const double ndc = (s.a * -distance + s.b) / distance;
  return float(0.5 * ndc + 0.5);
}

uint32_t grey(uint32_t level) { return 0xff000000u | level << 16 | level << 8 | level; }

// A splatter key: the depth's float bits over the colour.
uint64_t key(float depth, uint32_t rgba) {
  uint32_t bits;
  std::memcpy(&bits, &depth, sizeof bits);
  return uint64_t(bits) << 32 | rgba;
}

// Left half near (500), right half far (600), the last columns empty; the
// image is a window into a wider buffer (stride), as the splatter's is.
TEST(EyeDome, DarkensTheFarSideOfADepthStepOnly) {
  constexpr int w = 40, h = 10, step = 20, empty = 36, stride = 47;
  const EyeDome shading = perspective();
  std::vector<uint64_t> keys(size_t(stride * h), PointSplatter::kEmpty);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < empty; ++x) keys[size_t(y * stride + x)] = key(windowDepth(x < step ? 500 : 600, shading), grey(200));
  const std::vector<uint64_t> before = keys;
  std::vector<float> scratch;
  shadeEyeDome(keys.data(), stride, w, h, shading, scratch);
  const auto at = [&](int x, int y) { return uint32_t(keys[size_t(y * stride + x)]); };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < step; ++x) EXPECT_EQ(at(x, y), grey(200)) << "the near side is shaded at " << x;
    for (int x = step; x < step + shading.radius; ++x) {
      EXPECT_LT(at(x, y) & 0xffu, 120u) << "the far side beside the step is not darkened at " << x;
      EXPECT_EQ(at(x, y) >> 24, 0xffu) << "alpha changed";
    }
    // Flat, or only farther and empty neighbours: unchanged.
    for (int x = step + shading.radius; x < empty; ++x) EXPECT_EQ(at(x, y), grey(200)) << "at " << x;
    for (int x = 0; x < stride; ++x)
      EXPECT_EQ(keys[size_t(y * stride + x)] >> 32, before[size_t(y * stride + x)] >> 32) << "a depth changed";
    for (int x = empty; x < stride; ++x) EXPECT_EQ(keys[size_t(y * stride + x)], PointSplatter::kEmpty);
  }
}

// A far pixel with nearer points all round is the far side seen through a
// gap: left unshaded (not a black speck); its neighbours are not darkened.
TEST(EyeDome, APointSeenThroughAGapIsLeftAsItIs) {
  constexpr int w = 9, h = 9;
  const EyeDome shading = perspective();
  std::vector<uint64_t> keys(size_t(w * h), key(windowDepth(500, shading), grey(200)));
  keys[size_t(4 * w + 4)] = key(windowDepth(700, shading), grey(100));
  std::vector<float> scratch;
  shadeEyeDome(keys.data(), w, w, h, shading, scratch);
  for (int i = 0; i < w * h; ++i)
    EXPECT_EQ(uint32_t(keys[size_t(i)]), i == 4 * w + 4 ? grey(100) : grey(200)) << "pixel " << i;
}

// Points on a regular grid (mm) of the x-z plane at depth y, spacing 3 mm.
void addGrid(std::vector<Vec3>& points, std::vector<uint8_t>& parts, float halfSide, float y, Part part) {
  for (float x = -halfSide; x <= halfSide; x += 3.f)
    for (float z = -halfSide; z <= halfSide; z += 3.f) {
      points.emplace_back(x, y, z);
      parts.push_back(uint8_t(part));
    }
}

std::array<uint8_t, 3> partRgb(Part part) {
  const auto& c = partColors()[int(part)];
  return {uint8_t(c[0] * 255 + 0.5), uint8_t(c[1] * 255 + 0.5), uint8_t(c[2] * 255 + 0.5)};
}

bool near(const uint8_t* p, std::array<uint8_t, 3> rgb, int tolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(p[k]) - int(rgb[k])) > tolerance) return false;
  return true;
}

// Whether a pixel of `colour` lies within `radius` pixels of (x, y).
bool colourWithin(const RgbaImage& image, int x, int y, int radius, std::array<uint8_t, 3> colour) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx >= 0 && ny >= 0 && nx < image.width && ny < image.height && near(image.at(nx, ny), colour, 2))
        return true;
    }
  return false;
}

double brightness(const uint8_t* p) { return (p[0] + p[1] + p[2]) / 3.0; }

// A square 600 mm in front of a wall, both of points, seen from the front.
TEST(EyeDome, CloudIsDarkerBesideANearerSurfaceThanOnAFlatOneAndToggleOffGivesPlainColours) {
  std::vector<Vec3> points;
  std::vector<uint8_t> parts;
  addGrid(points, parts, 500.f, 300.f, Part::Torso);  // the wall
  addGrid(points, parts, 150.f, -300.f, Part::Head);  // the square in front
  OffscreenView view(400, 400);
  CloudViewOptions options;
  options.showLandmarks = false;
  addCloudView(view.renderer(), {&points, &parts, nullptr, nullptr}, options);
  applyCamera(view.renderer(), CameraPreset::Front);
  const RgbaImage plain = view.capture();
  setEyeDomeLighting(view.renderer(), true);
  ASSERT_TRUE(eyeDomeLightingOn(view.renderer()));
  const RgbaImage shaded = view.capture();
  if (const char* dir = std::getenv("SF_RENDER_OUT")) writePng(shaded, std::string(dir) + "/eye_dome_step.png");

  const std::array<uint8_t, 3> wall = partRgb(Part::Torso), square = partRgb(Part::Head);
  double besideSum = 0, flatSum = 0, flatPlainSum = 0;
  size_t beside = 0, flat = 0, squareChanged = 0, squarePixels = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x) {
      const uint8_t* p = plain.at(x, y);
      if (near(p, square, 2)) {
        ++squarePixels;
        squareChanged += !near(shaded.at(x, y), square, 2);
        continue;
      }
      if (!near(p, wall, 2)) continue;
      if (colourWithin(plain, x, y, 2, square)) {
        besideSum += brightness(shaded.at(x, y));
        ++beside;
      } else if (!colourWithin(plain, x, y, 12, square)) {
        flatSum += brightness(shaded.at(x, y));
        flatPlainSum += brightness(p);
        ++flat;
      }
    }
  ASSERT_GT(squarePixels, 1000u);
  ASSERT_GT(beside, 200u);
  ASSERT_GT(flat, 10000u);
  std::printf("wall brightness: beside the square %.1f, flat %.1f (plain %.1f)\n", besideSum / double(beside),
              flatSum / double(flat), flatPlainSum / double(flat));
  EXPECT_LT(besideSum / double(beside), flatSum / double(flat) - 40) << "no shading at the depth step";
  EXPECT_NEAR(flatSum / double(flat), flatPlainSum / double(flat), 1.0) << "the flat wall is shaded";
  EXPECT_EQ(squareChanged, 0u) << "the nearer square is shaded";

  setEyeDomeLighting(view.renderer(), false);
  EXPECT_FALSE(eyeDomeLightingOn(view.renderer()));
  EXPECT_EQ(compareImages(view.capture(), plain, 0).differingPixels, 0u) << "toggled off, still shaded";
}

}  // namespace
