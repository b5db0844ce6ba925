#include "io/XyzReader.h"
#include "core/Error.h"
#include "io/SizeLimits.h"
#include "io/TextCursor.h"

namespace sf::io {
namespace {

bool isSeparator(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';'; }

// Splits off up to `wanted` fields; returns how many were found.
size_t splitFields(std::string_view line, std::string_view* fields, size_t wanted) {
  size_t found = 0, i = 0;
  while (found < wanted) {
    while (i < line.size() && isSeparator(line[i])) ++i;
    if (i == line.size()) break;
    size_t start = i;
    while (i < line.size() && !isSeparator(line[i])) ++i;
    fields[found++] = line.substr(start, i - start);
  }
  return found;
}

std::string_view withoutComment(std::string_view line) {
  size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

bool isBlank(std::string_view line) {
  for (char c : line)
    if (!isSeparator(c)) return false;
  return true;
}

}  // namespace

PointCloud parseXyz(const FileBuffer& file, const ReadOptions& opts) {
  const std::string& path = file.path();
  if (looksBinary(file.view().substr(0, 4096)))
    throwBadInput(path, "not a text point list (binary content)");
  PointCloud cloud;
  cloud.points.reserve(file.size() / 24);  // a typical "x y z\n" line is 20-30 characters
  TextCursor lines(file.data(), file.data() + file.size());
  std::string_view line, fields[3];
  size_t lineNo = 0;
  bool headerAllowed = true;
  while (lines.nextLine(line)) {
    ++lineNo;
    line = withoutComment(line);
    if (isBlank(line)) continue;
    size_t count = splitFields(line, fields, 3);
    Vec3 p;
    bool numeric = count == 3;
    for (size_t a = 0; numeric && a < 3; ++a) numeric = parseNumber(fields[a], p[a]);
    if (!numeric && headerAllowed && cloud.points.empty()) {
      headerAllowed = false;  // a column-name line such as "x,y,z"
      continue;
    }
    if (!numeric)
      throwBadInput(path, "line " + std::to_string(lineNo) + ": expected three numbers x y z, got '" +
                              std::string(line.substr(0, 60)) + "'");
    cloud.points.push_back(p);
    if (cloud.points.size() > opts.maxPoints)
      checkPointCount(path, cloud.points.size(), opts.maxPoints, sizeof(Vec3));
  }
  return cloud;
}

}  // namespace sf::io
