#pragma once
// A plain 8-bit RGBA image, rows top to bottom, for exports and comparisons.
#include <cstdint>
#include <string>
#include <vector>

namespace sf::render {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // width * height * 4, row 0 = top

  const uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * 4]; }
  uint8_t* at(int x, int y) { return &pixels[(size_t(y) * width + x) * 4]; }
};

// Writes a PNG atomically (temporary file in the same folder, then rename).
// Throws BadInput naming the file if it cannot be written.
void writePng(const RgbaImage& image, const std::string& path);
// Reads a PNG (RGB or RGBA; RGB gets alpha 255). Throws BadInput naming the file.
RgbaImage readPng(const std::string& path);

}  // namespace sf::render
