#pragma once
// Body sizes, each with the level (height above the floor) it was taken at,
// and the landmarks the measure step found on the body. Names and definitions:
// docs/measurements.md. Girths, lengths and heights are in mm;
// body_volume_l in litres, body_mass_kg in kg.
#include "core/Types.h"
#include <map>
#include <optional>
#include <set>
#include <string>

namespace sf {

// The unit a size is given in: "L" for *_l, "kg" for *_kg, else "mm".
inline const char* unitOf(const std::string& name) {
  auto endsWith = [&](const char* tail) {
    const std::string t(tail);
    return name.size() > t.size() && name.compare(name.size() - t.size(), t.size(), t) == 0;
  };
  if (endsWith("_l")) return "L";
  if (endsWith("_kg")) return "kg";
  return "mm";
}

// Whether a size's level says more than its value (heights and stature are
// their own levels).
inline bool levelIsInformative(const std::string& name) {
  return name.find("height") == std::string::npos && name != "stature";
}

struct Measurements {
  std::map<std::string, double> values;  // name -> mm (or L, kg: see the name)
  std::map<std::string, double> levels;  // name -> height of the section, mm
  // Sizes taken on the scan points rather than the mesh (stature to the crown,
  // bust over the breast apexes); body files carry them (bodyfile/BodyFile.h).
  std::set<std::string> fromScan;
  // Landmarks found while measuring (Landmarks::kNames names), body frame, mm.
  std::map<std::string, Vec3> points;
  double density = 0;  // kg/L used for body_mass_kg (0: not computed)
  // mm added to the mesh's bust girth (MeasureOptions::bustRingDeficit):
  // body files carry it so that measuring one adds the same.
  double bustRingDeficit = 0;

  std::optional<double> get(const std::string& name) const {
    auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
  }
  void set(const std::string& name, double value, std::optional<double> level = {}) {
    values[name] = value;
    if (level) levels[name] = *level;
  }
};

}  // namespace sf
