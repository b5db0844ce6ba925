// Image-baseline tests of the four views on a population body (label
// `rendering`; run under Xvfb), plus the checks a figure must pass whatever
// the baseline: coverage, part colours, colour-map span, sizes, transparency.
#include "RenderFixture.h"
#include "core/Error.h"
#include "mesh/MeshDistance.h"
#include "render/CloudView.h"
#include "render/ContoursView.h"
#include "render/EyeDomeLighting.h"
#include "render/HeatmapView.h"
#include "render/ImageCompare.h"
#include "render/MorphView.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace {

using namespace sf;
using namespace sf::render;
using sf::test::checkAgainstBaseline;
using sf::test::populationBody;

constexpr std::array<uint8_t, 3> kWhite{255, 255, 255};

std::array<uint8_t, 3> toBytes(const Rgb& c) {
  return {uint8_t(c[0] * 255 + 0.5), uint8_t(c[1] * 255 + 0.5), uint8_t(c[2] * 255 + 0.5)};
}

SceneBuilder partCloud() {
  return [](vtkRenderer* r) {
    const test::TruthBody& b = test::truthBody();
    CloudViewInput in{&b.points, &b.parts, nullptr, &b.landmarks};
    addCloudView(r, in);
  };
}

SceneBuilder heightHeatmap(bool scalarBar) {
  return [scalarBar](vtkRenderer* r) {
    static std::vector<float> heights;
    const test::TruthBody& b = test::truthBody();
    heights.clear();
    for (const Vec3& v : b.meshVertices) heights.push_back(v.z());
    HeatmapViewOptions options;
    options.showScalarBar = scalarBar;
    addHeatmapView(r, {&b.meshVertices, &b.meshFaces, &heights, "height", "mm"}, options);
  };
}

TEST(RenderViews, CloudByPartMatchesBaselineAndShowsAllSixParts) {
  const RgbaImage image = checkAgainstBaseline("cloud_part_front", partCloud());
  const double share = foregroundShare(image, kWhite);
  EXPECT_GT(share, 0.05);
  EXPECT_LT(share, 0.6);
  for (int p = 0; p < kPartCount; ++p)
    EXPECT_GT(countPixelsNear(image, toBytes(partColors()[p]), 6), 100u)
        << "part colour of " << kPartNames[p] << " missing";
}

// Mean brightness (0..255) of the pixels that are not background.
double foregroundBrightness(const RgbaImage& image) {
  double sum = 0;
  size_t count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.at(x, y);
      if (p[0] > 247 && p[1] > 247 && p[2] > 247) continue;
      sum += (p[0] + p[1] + p[2]) / 3.0;
      ++count;
    }
  return count ? sum / double(count) : 0.0;
}

TEST(RenderViews, EyeDomeLightingShadesTheCloudWithoutHidingIt) {
  FigureOptions options;
  options.width = test::kBaselineWidth;
  options.height = test::kBaselineHeight;
  const RgbaImage plain = renderFigure(partCloud(), options);
  const RgbaImage shaded = renderFigure([](vtkRenderer* r) {
    partCloud()(r);
    setEyeDomeLighting(r, true);
    EXPECT_TRUE(eyeDomeLightingOn(r));
  }, options);
  if (const char* dir = std::getenv("SF_RENDER_OUT")) writePng(shaded, std::string(dir) + "/cloud_edl.png");
  // The same body on the same background: the silhouette stays where it was...
  EXPECT_NEAR(foregroundShare(shaded, kWhite), foregroundShare(plain, kWhite), 0.05);
  EXPECT_GT(foregroundShare(shaded, kWhite), 0.05);
  // ...and the points are shaded: darker on the whole, far from black.
  const double plainLight = foregroundBrightness(plain), shadedLight = foregroundBrightness(shaded);
  std::printf("foreground brightness: plain %.1f, eye-dome lighting %.1f\n", plainLight, shadedLight);
  EXPECT_LT(shadedLight, plainLight - 5);
  EXPECT_GT(shadedLight, 40);
  EXPECT_GT(compareImages(shaded, plain).differingShare, 0.02);
}

TEST(RenderViews, CloudByDistanceMatchesBaseline) {
  const RgbaImage image = checkAgainstBaseline("cloud_distance_side", [](vtkRenderer* r) {
    static std::vector<float> distances;
    const test::TruthBody& b = test::truthBody();
    distances = MeshDistance(b.meshVertices, b.meshFaces).distances(b.points);
    CloudViewOptions options;
    options.coloring = CloudColoring::Distance;
    options.range = std::array<double, 2>{0.0, 10.0};
    addCloudView(r, {&b.points, nullptr, &distances, nullptr}, options);
  }, CameraPreset::Side);
  EXPECT_GT(foregroundShare(image, kWhite), 0.03);
}

TEST(RenderViews, ContoursMatchBaselineWithHighlightedRing) {
  const RgbaImage image = checkAgainstBaseline("contours_iso", [](vtkRenderer* r) {
    const BodyState& s = populationBody();
    ContoursViewOptions options;
    options.highlight = RingRef{Part::Torso, int(s.rings->parts[1].rings.size() / 2)};
    addContoursView(r, {&*s.rings, &*s.contours, &s.bodyPoints}, options);
  }, CameraPreset::Iso);
  const double share = foregroundShare(image, kWhite);
  EXPECT_GT(share, 0.03);
  EXPECT_LT(share, 0.7);
  EXPECT_GT(countPixelsNear(image, {255, 0, 255}, 10), 50u) << "highlighted ring not drawn";
}

TEST(RenderViews, HeatmapMatchesBaselineAndSpansTheColourMap) {
  checkAgainstBaseline("heatmap_height_front", heightHeatmap(true));
  // Without the scalar bar (which shows the whole map anyway), the mesh alone
  // must show both ends of viridis: feet dark purple, head yellow.
  FigureOptions options;
  options.width = 400;
  options.height = 600;
  const RgbaImage image = renderFigure(heightHeatmap(false), options);
  EXPECT_GT(countPixelsNear(image, toBytes(colorMapColor(ColorMapKind::Viridis, 0.03)), 40), 20u);
  EXPECT_GT(countPixelsNear(image, toBytes(colorMapColor(ColorMapKind::Viridis, 0.5)), 40), 20u);
  EXPECT_GT(countPixelsNear(image, toBytes(colorMapColor(ColorMapKind::Viridis, 0.97)), 40), 20u);
}

TEST(RenderViews, SignedFieldUsesTheDivergingMapSymmetrically) {
  // Signed field: x (left/right of the body's midplane) -> blue on one side, red on the other.
  const RgbaImage image = checkAgainstBaseline("heatmap_signed_front", [](vtkRenderer* r) {
    static std::vector<float> x;
    const test::TruthBody& b = test::truthBody();
    x.clear();
    for (const Vec3& v : b.meshVertices) x.push_back(v.x());
    HeatmapViewOptions options;
    options.showScalarBar = false;
    addHeatmapView(r, {&b.meshVertices, &b.meshFaces, &x, "x", "mm"}, options);
  });
  // Front camera: the subject's left (+X, red end) is on the image's right.
  auto redLeft = [&](int x0, int x1) {
    size_t red = 0, blue = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = x0; x < x1; ++x) {
        const uint8_t* p = image.at(x, y);
        if (p[0] > p[2] + 40) ++red;
        if (p[2] > p[0] + 40) ++blue;
      }
    return std::pair<size_t, size_t>{red, blue};
  };
  const auto [leftRed, leftBlue] = redLeft(0, image.width / 2);
  const auto [rightRed, rightBlue] = redLeft(image.width / 2, image.width);
  EXPECT_GT(leftBlue, 10 * (leftRed + 1));
  EXPECT_GT(rightRed, 10 * (rightBlue + 1));
}

TEST(RenderViews, MorphMatchesBaseline) {
  const RgbaImage image = checkAgainstBaseline("morph_iso", [](vtkRenderer* r) {
    const test::TruthBody& b = test::truthBody();
    MorphViewInput in;
    in.vertices = &b.meshVertices;
    in.faces = &b.meshFaces;
    in.title = "f001";
    in.sizes = {{"bust", 920, 918.4}, {"waist", 700, 702.1}};
    addMorphView(r, in);
  }, CameraPreset::Iso);
  const double share = foregroundShare(image, kWhite);
  EXPECT_GT(share, 0.08);
  EXPECT_LT(share, 0.6);
}

// The size table must not cover the body, even in a narrow view: every pixel
// the text changes is background in the same view without text.
TEST(RenderViews, MorphSizeTextStaysClearOfTheBodyInNarrowViews) {
  auto scene = [](bool withText) {
    return [withText](vtkRenderer* r) {
      const test::TruthBody& b = test::truthBody();
      MorphViewInput in;
      in.vertices = &b.meshVertices;
      in.faces = &b.meshFaces;
      if (withText) {
        in.title = "morph";
        for (const char* name : {"stature", "bust", "underbust", "waist", "hip", "crotch_height"})
          in.sizes.push_back({name, 1000.0, 1000.4});
      }
      addMorphView(r, in);
    };
  };
  for (const auto& [width, camera] : {std::pair{260, CameraPreset::Front},
                                      std::pair{300, CameraPreset::Iso},
                                      std::pair{700, CameraPreset::Front}}) {
    FigureOptions options;
    options.width = width;
    options.height = 600;
    options.camera = camera;
    const RgbaImage body = renderFigure(scene(false), options);
    const RgbaImage both = renderFigure(scene(true), options);
    size_t textPixels = 0, overBody = 0;
    for (size_t i = 0; i + 3 < body.pixels.size(); i += 4) {
      const bool changed = !std::equal(&body.pixels[i], &body.pixels[i] + 3, &both.pixels[i]);
      const bool background = body.pixels[i] == 255 && body.pixels[i + 1] == 255 && body.pixels[i + 2] == 255;
      textPixels += changed;
      overBody += changed && !background;
    }
    EXPECT_GT(textPixels, 300u) << "no size text drawn at width " << width;
    EXPECT_EQ(overBody, 0u) << "size text covers the body at width " << width;
  }
}

TEST(RenderExport, PngHasTheExactSizeAndScaleDoublesIt) {
  const std::string dir = std::string(SF_BINARY_DIR) + "/Testing/rendering";
  std::filesystem::create_directories(dir);
  FigureOptions options;
  options.width = 333;
  options.height = 517;
  exportFigure(heightHeatmap(true), options, dir + "/size1.png");
  const RgbaImage one = readPng(dir + "/size1.png");
  EXPECT_EQ(one.width, 333);
  EXPECT_EQ(one.height, 517);
  options.scale = 2;
  exportFigure(heightHeatmap(true), options, dir + "/size2.png");
  const RgbaImage two = readPng(dir + "/size2.png");
  EXPECT_EQ(two.width, 666);
  EXPECT_EQ(two.height, 1034);
  // Same picture, only sharper: the body covers about the same share.
  EXPECT_NEAR(foregroundShare(two, kWhite), foregroundShare(one, kWhite), 0.03);
}

TEST(RenderExport, TransparentBackgroundHasAlphaZeroInTheCorners) {
  FigureOptions options;
  options.width = 200;
  options.height = 300;
  options.transparent = true;
  const std::string path = std::string(SF_BINARY_DIR) + "/Testing/rendering/transparent.png";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  exportFigure(heightHeatmap(false), options, path);
  const RgbaImage image = readPng(path);
  for (auto [x, y] : {std::pair{0, 0}, {199, 0}, {0, 299}, {199, 299}})
    EXPECT_EQ(image.at(x, y)[3], 0) << "corner " << x << "," << y;
  EXPECT_EQ(image.at(100, 150)[3], 255) << "the body (image centre) must be opaque";
}

TEST(RenderErrors, MissingInputsAndBadSizesAreUsageErrors) {
  const BodyState& s = populationBody();
  const test::TruthBody& b = test::truthBody();
  FigureOptions options;
  options.width = 100;
  options.height = 100;
  auto expectUsage = [&](const SceneBuilder& scene, const FigureOptions& o) {
    try {
      renderFigure(scene, o);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadUsage) << e.message();
    }
  };
  expectUsage([&](vtkRenderer* r) { addCloudView(r, {&b.points, nullptr, nullptr, nullptr}); },
              options);
  expectUsage([&](vtkRenderer* r) {
    addContoursView(r, {&*s.rings, nullptr, nullptr}, {RingField::Badness, {}, 2, false, 0.1,
                                                       RingRef{Part::Head, 100000}});
  }, options);
  std::vector<float> tooFew(10, 1.f);
  expectUsage([&](vtkRenderer* r) {
    addHeatmapView(r, {&b.meshVertices, &b.meshFaces, &tooFew, "f", ""});
  }, options);
  FigureOptions tiny = options;
  tiny.width = 4;
  expectUsage(heightHeatmap(false), tiny);
  FigureOptions huge = options;
  huge.scale = 9;
  expectUsage(heightHeatmap(false), huge);
}

}  // namespace
