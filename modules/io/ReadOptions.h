#pragma once
// Options for readScan(): how to resolve units and which sizes to accept.
#include <cstddef>

namespace sf::io {

enum class UnitsChoice { Auto, Millimetres, Centimetres, Metres };

struct ReadOptions {
  UnitsChoice units = UnitsChoice::Auto;  // Auto: detectUnits() from the body's height
  size_t minPoints = 300;                 // fewer points cannot be a body scan
  size_t maxPoints = 50'000'000;          // refuse larger header counts before allocating
  bool keepExtra = true;                  // keep extra per-vertex properties in PointCloud::extra
};

}  // namespace sf::io
