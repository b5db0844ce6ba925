#pragma once
// Body sizes in mm, each with the level (height above the floor) it was taken
// at. Names follow METHOD.md: stature, bust, underbust, waist, hip,
// crotch_height, armpit_left_height, armpit_right_height.
#include <map>
#include <optional>
#include <set>
#include <string>

namespace sf {

struct Measurements {
  std::map<std::string, double> values;  // name -> mm
  std::map<std::string, double> levels;  // name -> height of the section, mm
  // Sizes taken on the scan points rather than the mesh (stature to the crown,
  // bust over the breast apexes); body files carry them (bodyfile/BodyFile.h).
  std::set<std::string> fromScan;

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
