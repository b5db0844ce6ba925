#pragma once
// Which column of a size chart is which model size. A column named like a
// model size is that size; the map adds other names (case-insensitive), each
// with a factor to the model's unit (ANSUR's weightkg is in tenths of a kg).
#include <map>
#include <optional>
#include <string>

namespace sf::grading {

struct ColumnTarget {
  std::string size;
  double scale = 1.0;  // model value = table value x scale
};

class ColumnMap {
public:
  ColumnMap() = default;  // only columns named like the model's sizes

  // The ANSUR II columns: chestcircumference -> bust, waistcircumference ->
  // waist_navel, buttockcircumference -> hip, stature -> stature, weightkg
  // (tenths of a kg) -> body_mass_kg.
  static ColumnMap ansur();
  // {"column": "size", "column": {"size": "size", "scale": 0.1}, ...}.
  // Throws BadInput for a file that is not such an object.
  static ColumnMap fromJson(const std::string& path);
  // "ansur" or a MAP.json path.
  static ColumnMap fromSpec(const std::string& spec);

  void add(const std::string& column, ColumnTarget target);
  // The explicit entry for `column`, if any.
  std::optional<ColumnTarget> find(const std::string& column) const;
  bool empty() const { return entries_.empty(); }

private:
  std::map<std::string, ColumnTarget> entries_;  // lower-case column name
};

std::string lowerCase(std::string text);

}  // namespace sf::grading
