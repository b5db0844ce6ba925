// The colour maps and image helpers the baseline tests rely on.
#include "core/Error.h"
#include "render/ColorMap.h"
#include "render/ImageCompare.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <vtkLookupTable.h>
#include <vtkSmartPointer.h>

namespace {

using namespace sf::render;

RgbaImage filled(int w, int h, std::array<uint8_t, 4> c) {
  RgbaImage image{w, h, {}};
  for (int i = 0; i < w * h; ++i) image.pixels.insert(image.pixels.end(), c.begin(), c.end());
  return image;
}

TEST(ColorMap, ViridisRunsDarkPurpleToYellowAndDivergingIsWhiteInTheMiddle) {
  const Rgb lo = colorMapColor(ColorMapKind::Viridis, 0), hi = colorMapColor(ColorMapKind::Viridis, 1);
  EXPECT_GT(lo[2], lo[1]);                     // purple: blue over green
  EXPECT_GT(hi[0] + hi[1], 1.8);               // yellow
  const Rgb mid = colorMapColor(ColorMapKind::Diverging, 0.5);
  for (double c : mid) EXPECT_GT(c, 0.95);
  EXPECT_GT(colorMapColor(ColorMapKind::Diverging, 0)[2], 0.7);  // blue end
  EXPECT_GT(colorMapColor(ColorMapKind::Diverging, 1)[0], 0.7);  // red end
}

TEST(ColorMap, DivergingTableRangeIsSymmetric) {
  vtkSmartPointer<vtkLookupTable> table;
  table.TakeReference(newLookupTable(ColorMapKind::Diverging, -2, 5));
  double range[2];
  table->GetTableRange(range);
  EXPECT_DOUBLE_EQ(range[0], -5);
  EXPECT_DOUBLE_EQ(range[1], 5);
  double rgb[3];
  table->GetColor(0.0, rgb);
  EXPECT_GT(rgb[0] + rgb[1] + rgb[2], 2.8);  // zero maps to white
}

TEST(ColorMap, PartColoursAreDistinct) {
  const auto& c = partColors();
  for (size_t a = 0; a < c.size(); ++a)
    for (size_t b = a + 1; b < c.size(); ++b) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(c[a][k] - c[b][k]));
      EXPECT_GT(d, 0.25) << a << " vs " << b;
    }
}

TEST(ImageCompare, FindsChangedPixelsAndToleratesSmallNoise) {
  RgbaImage a = filled(10, 10, {100, 100, 100, 255});
  RgbaImage b = a;
  b.at(3, 4)[1] = 110;  // within tolerance
  EXPECT_EQ(compareImages(a, b, 16).differingPixels, 0u);
  b.at(5, 5)[0] = 200;
  const ImageDifference d = compareImages(a, b, 16);
  EXPECT_EQ(d.differingPixels, 1u);
  EXPECT_DOUBLE_EQ(d.differingShare, 0.01);
  EXPECT_EQ(d.diff.at(5, 5)[0], 255);
  EXPECT_EQ(d.diff.at(5, 5)[1], 0);
  EXPECT_FALSE(compareImages(a, filled(10, 11, {0, 0, 0, 255})).sameSize);
}

TEST(ImageCompare, PngRoundTripKeepsPixelsAndAlpha) {
  RgbaImage a = filled(7, 5, {10, 20, 30, 0});
  a.at(6, 0)[0] = 250;
  a.at(0, 4)[3] = 255;
  const std::string path = std::string(SF_BINARY_DIR) + "/Testing/rendering/roundtrip.png";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  writePng(a, path);
  const RgbaImage b = readPng(path);
  EXPECT_EQ(b.width, 7);
  EXPECT_EQ(b.height, 5);
  EXPECT_EQ(b.pixels, a.pixels);  // row order included: (6,0) is top right
  EXPECT_THROW(readPng(path + ".missing"), sf::Error);
}

TEST(ImageStats, ForegroundShareAndColourCounts) {
  RgbaImage a = filled(10, 10, {255, 255, 255, 255});
  for (int x = 0; x < 10; ++x) a.at(x, 0)[2] = 0;
  EXPECT_DOUBLE_EQ(foregroundShare(a, {255, 255, 255}), 0.1);
  EXPECT_EQ(countPixelsNear(a, {255, 255, 0}, 3), 10u);
}

}  // namespace
