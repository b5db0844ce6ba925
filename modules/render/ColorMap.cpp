#include "render/ColorMap.h"

#include <vtkLookupTable.h>

#include <algorithm>
#include <cmath>

namespace sf::render {
namespace {

// Viridis at t = 0, 0.1, ..., 1 (matplotlib's published ten-step samples).
constexpr std::array<Rgb, 11> kViridis{{{0.267, 0.005, 0.329},
                                        {0.283, 0.141, 0.458},
                                        {0.254, 0.265, 0.530},
                                        {0.207, 0.372, 0.553},
                                        {0.164, 0.471, 0.558},
                                        {0.128, 0.567, 0.551},
                                        {0.135, 0.659, 0.518},
                                        {0.267, 0.749, 0.441},
                                        {0.478, 0.821, 0.318},
                                        {0.741, 0.873, 0.150},
                                        {0.993, 0.906, 0.144}}};

// Blue - white - red at t = 0, 0.25, 0.5, 0.75, 1.
constexpr std::array<Rgb, 5> kDiverging{{{0.230, 0.299, 0.754},
                                         {0.552, 0.690, 0.996},
                                         {0.970, 0.970, 0.970},
                                         {0.957, 0.604, 0.482},
                                         {0.706, 0.016, 0.150}}};

template <size_t N>
Rgb interpolate(const std::array<Rgb, N>& table, double t) {
  const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (N - 1);
  const size_t i = std::min(size_t(x), N - 2);
  const double f = x - double(i);
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = table[i][k] * (1 - f) + table[i + 1][k] * f;
  return c;
}

}  // namespace

Rgb colorMapColor(ColorMapKind kind, double t) {
  return kind == ColorMapKind::Diverging ? interpolate(kDiverging, t) : interpolate(kViridis, t);
}

vtkLookupTable* newLookupTable(ColorMapKind kind, double lo, double hi) {
  if (kind == ColorMapKind::Diverging) {
    const double m = std::max({std::abs(lo), std::abs(hi), 1e-9});
    lo = -m;
    hi = m;
  }
  if (!(hi > lo)) hi = lo + 1e-6;
  constexpr int kEntries = 256;
  vtkLookupTable* table = vtkLookupTable::New();
  table->SetNumberOfTableValues(kEntries);
  table->SetTableRange(lo, hi);
  table->SetNanColor(0.5, 0.5, 0.5, 1.0);
  table->Build();  // first, so it cannot later overwrite the values set below
  for (int i = 0; i < kEntries; ++i) {
    const Rgb c = colorMapColor(kind, double(i) / (kEntries - 1));
    table->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  return table;
}

const std::array<Rgb, kPartCount>& partColors() {
  // Head gold, torso blue, left arm green, right arm red, left leg purple,
  // right leg cyan: distinct in hue and apart in lightness for legends.
  static const std::array<Rgb, kPartCount> colors{{{0.95, 0.75, 0.10},
                                                   {0.20, 0.45, 0.85},
                                                   {0.20, 0.70, 0.30},
                                                   {0.85, 0.25, 0.20},
                                                   {0.60, 0.35, 0.75},
                                                   {0.10, 0.75, 0.80}}};
  return colors;
}

std::array<double, 2> finiteRange(const std::vector<float>& values) {
  double lo = INFINITY, hi = -INFINITY;
  for (float v : values)
    if (std::isfinite(v)) {
      lo = std::min(lo, double(v));
      hi = std::max(hi, double(v));
    }
  if (lo > hi) return {0.0, 1.0};
  if (lo == hi) return {lo - 0.5e-6 * (1 + std::abs(lo)), hi + 0.5e-6 * (1 + std::abs(hi))};
  return {lo, hi};
}

}  // namespace sf::render
