#include "grading/GradeTable.h"
#include "grading/DelimitedText.h"

namespace sf::grading {
namespace {

std::string number(double v) { return formatFixed(v, 3); }

std::string cell(const std::map<std::string, double>& values, const std::string& size) {
  const auto it = values.find(size);
  return it == values.end() ? std::string() : number(it->second);
}

bool readNumber(const std::string& text, double& value) {
  const auto parsed = parseNumber(text);
  if (parsed) value = *parsed;
  return bool(parsed);
}

}  // namespace

std::string gradeCsvHeader(const std::vector<std::string>& sizes) {
  std::string line = "id";
  for (const std::string& s : sizes) line += "," + s + "_requested," + s + "_achieved," + s + "_gap";
  return line + ",max_gap,in_range,volume_l,flipped_triangles,status\n";
}

std::string gradeCsvLine(const GradeRow& row, const std::vector<std::string>& sizes) {
  std::string line = quoteField(row.id);
  for (const std::string& s : sizes) {
    const auto req = row.requested.find(s), ach = row.achieved.find(s);
    const bool both = req != row.requested.end() && ach != row.achieved.end();
    line += "," + cell(row.requested, s) + "," + cell(row.achieved, s) + "," +
            (both ? number(ach->second - req->second) : std::string());
  }
  if (row.graded)
    line += "," + number(row.maxGap) + "," + (row.inRange ? "1" : "0") + "," +
            number(row.surface.volumeLitres) + "," + std::to_string(row.surface.flippedTriangles);
  else
    line += ",,,,";
  return line + "," + quoteField(row.status) + "\n";
}

std::optional<GradeRow> parseGradeCsvFields(const std::vector<std::string>& fields,
                                            const std::vector<std::string>& sizes) {
  if (fields.size() != 1 + 3 * sizes.size() + 5) return std::nullopt;
  GradeRow row;
  row.id = fields[0];
  double v = 0;
  for (size_t k = 0; k < sizes.size(); ++k) {
    if (readNumber(fields[1 + 3 * k], v)) row.requested[sizes[k]] = v;
    if (readNumber(fields[2 + 3 * k], v)) row.achieved[sizes[k]] = v;
  }
  const size_t tail = 1 + 3 * sizes.size();
  row.graded = readNumber(fields[tail], row.maxGap);
  if (row.graded) {
    row.inRange = fields[tail + 1] == "1";
    if (!readNumber(fields[tail + 2], row.surface.volumeLitres) || !readNumber(fields[tail + 3], v))
      return std::nullopt;
    row.surface.flippedTriangles = int(v);
  }
  row.status = fields[tail + 4];
  if (row.status.empty()) return std::nullopt;
  return row;
}

}  // namespace sf::grading
