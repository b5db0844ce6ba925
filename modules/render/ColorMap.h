#pragma once
// Colour maps for scalar fields and the fixed part colours. Lookup tables are
// built from small control-point tables (no external colour map files).
#include "core/Types.h"
#include <array>
#include <vector>

class vtkLookupTable;

namespace sf::render {

enum class ColorMapKind {
  Viridis,    // perceptually uniform, for unsigned fields (default)
  Diverging,  // blue-white-red, for signed fields; ranges are made symmetric
};

using Rgb = std::array<double, 3>;  // components in [0, 1]

// Colour of `t` in [0, 1] (clamped) on the map, interpolated between control points.
Rgb colorMapColor(ColorMapKind kind, double t);

// A 256-entry lookup table over [lo, hi] (Diverging: over [-m, m], m = max(|lo|, |hi|)).
// The caller owns the returned object (reference count 1; wrap it with TakeReference).
vtkLookupTable* newLookupTable(ColorMapKind kind, double lo, double hi);

// Distinct colours of the six parts (index = Part value), also used by the GUI legend.
const std::array<Rgb, kPartCount>& partColors();

// The range [lo, hi] of the finite values; {0, 1} if there are none; widened by
// a tiny amount if lo == hi so a lookup table can use it.
std::array<double, 2> finiteRange(const std::vector<float>& values);

}  // namespace sf::render
