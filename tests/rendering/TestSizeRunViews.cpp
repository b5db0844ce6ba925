// Image-baseline tests of the size-run figures (label `rendering`; Xvfb): the
// line-up of graded bodies from the front and the side, and the nested tape
// lines at bust, waist and hip. The bodies are the f001 ground-truth mesh
// scaled (no model needed); the outlines are made here, so the baselines move
// only when the drawing does.
#include "RenderFixture.h"
#include "core/Error.h"
#include "render/ImageCompare.h"
#include "render/SizeRunViews.h"
#include <gtest/gtest.h>
#include <cmath>

namespace {

using namespace sf;
using namespace sf::render;
using sf::test::checkAgainstBaseline;

constexpr std::array<uint8_t, 3> kWhite{255, 255, 255};
constexpr int kLineupWidth = 800, kLineupHeight = 400, kPlotWidth = 900, kPlotHeight = 360;

std::array<uint8_t, 3> toBytes(const Rgb& c) {
  return {uint8_t(c[0] * 255 + 0.5), uint8_t(c[1] * 255 + 0.5), uint8_t(c[2] * 255 + 0.5)};
}

// Three sizes of the same woman: girth scale 0.92, 1, 1.08 and height 0.97, 1, 1.03.
const std::vector<std::vector<Vec3>>& threeBodies() {
  static const std::vector<std::vector<Vec3>> bodies = [] {
    std::vector<std::vector<Vec3>> out;
    for (int k = -1; k <= 1; ++k) {
      std::vector<Vec3> v = test::truthBody().meshVertices;
      for (Vec3& p : v) p = Vec3(p.x() * (1 + 0.08f * k), p.y() * (1 + 0.08f * k), p.z() * (1 + 0.03f * k));
      out.push_back(std::move(v));
    }
    return out;
  }();
  return bodies;
}

SceneBuilder lineup(CameraPreset facing) {
  return [facing](vtkRenderer* r) {
    LineupInput in;
    in.faces = &test::truthBody().meshFaces;
    in.facing = facing;
    const char* labels[] = {"S", "M", "L"};
    for (size_t i = 0; i < 3; ++i) in.bodies.push_back({&threeBodies()[i], labels[i]});
    addLineupView(r, in);
  };
}

// Runs of columns holding any foreground pixel above `bottomRows` from the
// bottom: the bodies of a line-up, separated by white gaps.
int foregroundColumnRuns(const RgbaImage& image, int bottomRows) {
  int runs = 0;
  bool inside = false;
  for (int x = 0; x < image.width; ++x) {
    bool any = false;
    for (int y = 0; y < image.height - bottomRows && !any; ++y) {
      const uint8_t* p = image.at(x, y);
      any = p[0] < 230 || p[1] < 230 || p[2] < 230;
    }
    if (any && !inside) ++runs;
    inside = any;
  }
  return runs;
}

TEST(SizeRunViews, LineupFromTheFrontMatchesBaselineWithThreeSeparateBodies) {
  const RgbaImage image =
      checkAgainstBaseline("lineup_front", lineup(CameraPreset::Front), CameraPreset::Front, kLineupWidth, kLineupHeight);
  EXPECT_EQ(foregroundColumnRuns(image, kLineupHeight / 8), 3) << "three bodies side by side, gaps between them";
  const double share = foregroundShare(image, kWhite);
  EXPECT_GT(share, 0.05);
  EXPECT_LT(share, 0.5);
  for (int i = 0; i < 3; ++i)
    EXPECT_GT(countPixelsNear(image, toBytes(sizeRunColor(i, 3)), 10), 20u) << "label " << i << " in its size colour";
}

TEST(SizeRunViews, LineupFromTheSideMatchesBaselineWithThreeSeparateBodies) {
  const RgbaImage image =
      checkAgainstBaseline("lineup_side", lineup(CameraPreset::Side), CameraPreset::Side, kLineupWidth, kLineupHeight);
  EXPECT_EQ(foregroundColumnRuns(image, kLineupHeight / 8), 3);
  EXPECT_GT(foregroundShare(image, kWhite), 0.03);
}

// A rounded-rectangle-like tape line (superellipse) of half width a and half depth b.
std::vector<Vec2> outline(double a, double b, double centreY) {
  std::vector<Vec2> points;
  for (int k = 0; k < 96; ++k) {
    const double t = 2 * M_PI * k / 96, c = std::cos(t), s = std::sin(t);
    points.emplace_back(float(a * std::copysign(std::pow(std::abs(c), 0.7), c)),
                        float(centreY + b * std::copysign(std::pow(std::abs(s), 0.7), s)));
  }
  return points;
}

ContourPlotInput fourSizes() {
  ContourPlotInput in;
  in.labels = {"34", "38", "42", "46"};
  in.panels = {{"bust", {}}, {"waist", {}}, {"hip", {}}};
  for (int s = 0; s < 4; ++s) {
    in.panels[0].outlines.push_back(outline(150 + 9 * s, 105 + 7 * s, 10));
    in.panels[1].outlines.push_back(outline(125 + 10 * s, 90 + 8 * s, 20));
    in.panels[2].outlines.push_back(outline(165 + 9 * s, 110 + 6 * s, 30));
  }
  return in;
}

TEST(SizeRunViews, NestedContoursMatchBaselineWithEverySizeColour) {
  const RgbaImage image = checkAgainstBaseline(
      "sizerun_contours", [](vtkRenderer* r) { addContourPlot(r, fourSizes()); }, CameraPreset::Front, kPlotWidth,
      kPlotHeight);
  const double share = foregroundShare(image, kWhite);
  EXPECT_GT(share, 0.02);
  EXPECT_LT(share, 0.4);
  for (int s = 0; s < 4; ++s)
    EXPECT_GT(countPixelsNear(image, toBytes(sizeRunColor(s, 4)), 10), 300u) << "size " << s << " drawn in its colour";
}

TEST(SizeRunViews, ContourPlotWithoutPanelsOrWithMissingOutlinesIsAUsageError) {
  FigureOptions options;
  options.width = 200;
  options.height = 100;
  EXPECT_THROW(renderFigure([](vtkRenderer* r) { addContourPlot(r, {}); }, options), Error);
  ContourPlotInput uneven = fourSizes();
  uneven.panels[1].outlines.pop_back();
  EXPECT_THROW(renderFigure([&](vtkRenderer* r) { addContourPlot(r, uneven); }, options), Error);
  EXPECT_THROW(renderFigure([](vtkRenderer* r) { addLineupView(r, {}); }, options), Error);
}

}  // namespace
