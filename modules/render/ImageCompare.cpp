#include "render/ImageCompare.h"

#include <algorithm>
#include <cstdlib>

namespace sf::render {
namespace {

int channelDifference(const uint8_t* a, const uint8_t* b, int channels) {
  int d = 0;
  for (int k = 0; k < channels; ++k) d = std::max(d, std::abs(int(a[k]) - int(b[k])));
  return d;
}

}  // namespace

ImageDifference compareImages(const RgbaImage& actual, const RgbaImage& expected,
                              int channelTolerance) {
  ImageDifference result;
  result.sameSize = actual.width == expected.width && actual.height == expected.height &&
                    actual.pixels.size() == expected.pixels.size();
  if (!result.sameSize || actual.width == 0) return result;
  result.diff = RgbaImage{actual.width, actual.height,
                          std::vector<uint8_t>(actual.pixels.size())};
  result.maxChannelDifference = 0;
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const int d = channelDifference(actual.at(x, y), expected.at(x, y), 4);
      result.maxChannelDifference = std::max(result.maxChannelDifference, d);
      uint8_t* out = result.diff.at(x, y);
      if (d > channelTolerance) {
        ++result.differingPixels;
        out[0] = 255, out[1] = 0, out[2] = 0;
      } else {  // faint copy of the actual image as context
        for (int k = 0; k < 3; ++k) out[k] = uint8_t(191 + actual.at(x, y)[k] / 4);
      }
      out[3] = 255;
    }
  result.differingShare = double(result.differingPixels) / (double(actual.width) * actual.height);
  return result;
}

double foregroundShare(const RgbaImage& image, std::array<uint8_t, 3> background, int tolerance) {
  if (image.width == 0 || image.height == 0) return 0.0;
  size_t count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (channelDifference(image.at(x, y), background.data(), 3) > tolerance) ++count;
  return double(count) / (double(image.width) * image.height);
}

size_t countPixelsNear(const RgbaImage& image, std::array<uint8_t, 3> color, int tolerance) {
  size_t count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (channelDifference(image.at(x, y), color.data(), 3) <= tolerance) ++count;
  return count;
}

}  // namespace sf::render
