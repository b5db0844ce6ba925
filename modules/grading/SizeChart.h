#pragma once
// A size chart or customer table: one row per size or per person, an id
// column (`size`, `id`, else the first), one column per model size (directly
// or through a ColumnMap), extra columns ignored. Every row is checked on its
// own; a bad row carries the reason and the other rows stay usable.
#include "grading/ColumnMap.h"
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sf::grading {

struct ChartRow {
  std::string id;                        // safe as a file name
  int line = 0;                          // where the row starts in the file, 1-based
  std::map<std::string, double> sizes;   // model size -> requested value
  std::string problem;                   // empty when the row can be graded
};

// Values outside [low, high] are no body's (bust 50 mm): the row is refused.
using PlausibleRanges = std::map<std::string, std::pair<double, double>>;

struct SizeChart {
  char delimiter = ',';
  std::string idColumn;
  std::map<std::string, std::string> columnOf;  // model size -> table column
  std::vector<std::string> ignoredColumns;      // mapped to a size the model lacks (or a repeat)
  std::vector<std::string> missingSizes;        // model sizes the table has no column for
  std::vector<ChartRow> rows;
};

// Throws BadInput (naming `file`) for a table without a header and a row, or
// without a column for any of `modelSizes`.
SizeChart parseSizeChart(std::string_view text, const ColumnMap& map,
                         const std::vector<std::string>& modelSizes, const PlausibleRanges& plausible,
                         const std::string& file = {});
SizeChart readSizeChart(const std::string& path, const ColumnMap& map,
                        const std::vector<std::string>& modelSizes, const PlausibleRanges& plausible);

// Letters, digits, '.', '-', '_' kept, anything else '_'.
std::string fileSafeId(const std::string& text);

}  // namespace sf::grading
