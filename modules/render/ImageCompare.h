#pragma once
// Per-pixel image comparison for the image-baseline tests (F3D style), and the
// simple image statistics they check.
#include "render/RgbaImage.h"
#include <array>
#include <string>

namespace sf::render {

struct ImageDifference {
  bool sameSize = false;
  size_t differingPixels = 0;  // pixels whose largest channel difference > channelTolerance
  double differingShare = 1.0; // differingPixels / pixel count (1 if sizes differ)
  int maxChannelDifference = 255;
  RgbaImage diff;              // red where pixels differ, dimmed actual image elsewhere
};

// channelTolerance: per-channel difference (0..255) still counted as equal.
ImageDifference compareImages(const RgbaImage& actual, const RgbaImage& expected,
                              int channelTolerance = 16);

// Share of pixels differing from `background` by more than `tolerance` in any of RGB.
double foregroundShare(const RgbaImage& image, std::array<uint8_t, 3> background,
                       int tolerance = 8);

// Number of pixels within `tolerance` (per RGB channel) of `color`.
size_t countPixelsNear(const RgbaImage& image, std::array<uint8_t, 3> color, int tolerance);

}  // namespace sf::render
