#pragma once
// grade.csv: id, per model size <size>_requested, <size>_achieved, <size>_gap,
// then max_gap, in_range, volume_l, flipped_triangles, status. Empty cells:
// not requested (the size was predicted) or not measured (the row failed).
#include "grading/Grader.h"
#include <optional>
#include <string>
#include <vector>

namespace sf::grading {

std::string gradeCsvHeader(const std::vector<std::string>& sizes);
std::string gradeCsvLine(const GradeRow& row, const std::vector<std::string>& sizes);
// The row back from the fields of one line (the inverse of gradeCsvLine);
// nullopt if the fields do not fit `sizes`.
std::optional<GradeRow> parseGradeCsvFields(const std::vector<std::string>& fields,
                                            const std::vector<std::string>& sizes);

}  // namespace sf::grading
