#include "grading/SizeChart.h"
#include "core/Error.h"
#include "grading/DelimitedText.h"
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sf::grading {
namespace {

size_t idColumnIndex(const std::vector<std::string>& header) {
  for (const char* name : {"size", "id"})
    for (size_t i = 0; i < header.size(); ++i)
      if (lowerCase(header[i]) == name) return i;
  return 0;
}

// The model size a column holds, if any.
std::optional<ColumnTarget> targetOf(const std::string& column, const ColumnMap& map,
                                     const std::vector<std::string>& modelSizes, bool& explicitEntry) {
  explicitEntry = false;
  if (auto t = map.find(column)) {
    explicitEntry = true;
    return t;
  }
  for (const std::string& size : modelSizes)
    if (lowerCase(size) == lowerCase(column)) return ColumnTarget{size, 1.0};
  return std::nullopt;
}

struct UsedColumn {
  size_t index;
  std::string name;
  ColumnTarget target;
};

std::vector<UsedColumn> resolveColumns(const std::vector<std::string>& header, size_t idIndex,
                                       const ColumnMap& map, const std::vector<std::string>& modelSizes,
                                       SizeChart& chart) {
  std::vector<UsedColumn> used;
  for (size_t i = 0; i < header.size(); ++i) {
    if (i == idIndex) continue;
    bool explicitEntry = false;
    const auto target = targetOf(header[i], map, modelSizes, explicitEntry);
    if (!target) continue;
    const bool modelHasIt = std::count(modelSizes.begin(), modelSizes.end(), target->size) > 0;
    if (!modelHasIt || chart.columnOf.count(target->size)) {
      chart.ignoredColumns.push_back(header[i]);
      continue;
    }
    chart.columnOf[target->size] = header[i];
    used.push_back({i, header[i], *target});
  }
  for (const std::string& size : modelSizes)
    if (!chart.columnOf.count(size)) chart.missingSizes.push_back(size);
  return used;
}

// A number in the C locale; with ';' as delimiter a decimal comma is accepted.
std::optional<double> parseValue(std::string text, char delimiter) {
  if (delimiter != ',' && std::count(text.begin(), text.end(), ',') == 1 &&
      text.find('.') == std::string::npos)
    std::replace(text.begin(), text.end(), ',', '.');
  return parseNumber(text);
}

std::string formatMm(double v) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << v;
  return out.str();
}

// The reason a cell cannot be used, or empty.
std::string checkValue(const UsedColumn& column, const std::string& cell, char delimiter,
                       const PlausibleRanges& plausible, double& value) {
  const std::string& size = column.target.size;
  if (cell.empty()) return "missing: " + size + " (column " + column.name + ")";
  const auto parsed = parseValue(cell, delimiter);
  if (!parsed) return "not a number: " + size + " '" + cell + "' (column " + column.name + ")";
  value = *parsed * column.target.scale;
  const auto range = plausible.find(size);
  if (value <= 0 || (range != plausible.end() && (value < range->second.first || value > range->second.second))) {
    std::string text = "implausible: " + size + "=" + formatMm(value);
    if (range != plausible.end())
      text += " (expected " + formatMm(std::round(range->second.first)) + ".." +
              formatMm(std::round(range->second.second)) + ")";
    return text;
  }
  return {};
}

ChartRow readRow(const TextRecord& record, size_t idIndex, const std::vector<UsedColumn>& columns,
                 char delimiter, const PlausibleRanges& plausible) {
  ChartRow row;
  row.line = record.line;
  const std::string rawId = idIndex < record.fields.size() ? record.fields[idIndex] : std::string();
  row.id = rawId.empty() ? "line" + std::to_string(record.line) : fileSafeId(rawId);
  for (const UsedColumn& column : columns) {
    const std::string cell = column.index < record.fields.size() ? record.fields[column.index] : std::string();
    double value = 0;
    const std::string problem = checkValue(column, cell, delimiter, plausible, value);
    if (!problem.empty() && row.problem.empty()) row.problem = problem;
    if (problem.empty()) row.sizes[column.target.size] = value;
  }
  return row;
}

void markDuplicateIds(std::vector<ChartRow>& rows) {
  std::map<std::string, int> firstLine;
  for (ChartRow& row : rows) {
    const auto [it, inserted] = firstLine.emplace(row.id, row.line);
    if (!inserted && row.problem.empty())
      row.problem = "duplicate id: " + row.id + " (first on line " + std::to_string(it->second) + ")";
  }
  // A repeated id gets its own name so that its outputs do not overwrite the first's.
  for (ChartRow& row : rows)
    if (firstLine.at(row.id) != row.line) row.id += "-line" + std::to_string(row.line);
}

}  // namespace

std::string fileSafeId(const std::string& text) {
  std::string id = text;
  for (char& c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  if (!id.empty() && id.front() == '.') id.front() = '_';  // no hidden files, no ".."
  return id;
}

SizeChart parseSizeChart(std::string_view text, const ColumnMap& map, const std::vector<std::string>& modelSizes,
                         const PlausibleRanges& plausible, const std::string& file) {
  SizeChart chart;
  chart.delimiter = detectDelimiter(text);
  const std::vector<TextRecord> records = splitRecords(text, chart.delimiter);
  if (records.size() < 2)
    throwBadInput(file, "the table needs a header row and at least one row",
                  "one row per size or person, a first column with the id, one column per size in mm");
  const std::vector<std::string>& header = records.front().fields;
  const size_t idIndex = idColumnIndex(header);
  chart.idColumn = header[idIndex];
  const std::vector<UsedColumn> columns = resolveColumns(header, idIndex, map, modelSizes, chart);
  if (columns.empty()) {
    std::string sizes;
    for (const std::string& s : modelSizes) sizes += (sizes.empty() ? "" : ", ") + s;
    throwBadInput(file, "no column of the table is one of the model's sizes (" + sizes + ")",
                  "name the columns after the sizes or map them with --columns ansur|MAP.json");
  }
  for (size_t r = 1; r < records.size(); ++r)
    chart.rows.push_back(readRow(records[r], idIndex, columns, chart.delimiter, plausible));
  markDuplicateIds(chart.rows);
  return chart;
}

SizeChart readSizeChart(const std::string& path, const ColumnMap& map, const std::vector<std::string>& modelSizes,
                        const PlausibleRanges& plausible) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwBadUsage("cannot read the table '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parseSizeChart(text.str(), map, modelSizes, plausible, path);
}

}  // namespace sf::grading
