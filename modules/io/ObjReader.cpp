#include "io/ObjReader.h"
#include "core/Error.h"
#include "io/SizeLimits.h"
#include "io/TextCursor.h"
#include <charconv>

namespace sf::io {
namespace {

[[noreturn]] void throwAtLine(const std::string& path, size_t line, const std::string& reason) {
  throwBadInput(path, "line " + std::to_string(line) + ": " + reason);
}

Vec3 parseVertex(const std::string& path, size_t lineNo, TextCursor& fields) {
  Vec3 v;
  std::string_view token;
  for (int axis = 0; axis < 3; ++axis) {
    if (!fields.nextToken(token)) throwAtLine(path, lineNo, "'v' needs x y z");
    if (!parseNumber(token, v[axis]))
      throwAtLine(path, lineNo, "not a number: '" + std::string(token.substr(0, 40)) + "'");
  }
  return v;  // w or vertex colours after x y z are ignored
}

// "12", "12/3", "12/3/4", "12//4": the vertex index is before the first '/'.
int64_t parseFaceIndex(const std::string& path, size_t lineNo, std::string_view token,
                       size_t vertexCount) {
  std::string_view head = token.substr(0, token.find('/'));
  long long index = 0;
  auto result = std::from_chars(head.data(), head.data() + head.size(), index);
  if (result.ec != std::errc() || result.ptr != head.data() + head.size() || index == 0)
    throwAtLine(path, lineNo, "bad face vertex '" + std::string(token.substr(0, 40)) + "'");
  if (index < 0) return static_cast<int64_t>(vertexCount) + index;  // relative to the end so far
  return index - 1;
}

void parseFace(const std::string& path, size_t lineNo, TextCursor& fields, PointCloud& cloud,
               std::vector<int64_t>& polygon) {
  polygon.clear();
  std::string_view token;
  while (fields.nextToken(token)) {
    int64_t index = parseFaceIndex(path, lineNo, token, cloud.points.size());
    if (index < 0 || index > INT32_MAX)
      throwAtLine(path, lineNo, "face index out of range: '" + std::string(token) + "'");
    polygon.push_back(index);
  }
  if (polygon.size() < 3) throwAtLine(path, lineNo, "a face needs at least 3 vertices");
  for (size_t k = 1; k + 1 < polygon.size(); ++k)
    cloud.faces.push_back({static_cast<int32_t>(polygon[0]), static_cast<int32_t>(polygon[k]),
                           static_cast<int32_t>(polygon[k + 1])});
}

}  // namespace

PointCloud parseObj(const FileBuffer& file, const ReadOptions& opts) {
  const std::string& path = file.path();
  if (looksBinary(file.view().substr(0, 4096))) throwBadInput(path, "not an OBJ file (binary content)");
  PointCloud cloud;
  TextCursor lines(file.data(), file.data() + file.size());
  std::string_view line, keyword;
  std::vector<int64_t> polygon;
  size_t lineNo = 0;
  while (lines.nextLine(line)) {
    ++lineNo;
    TextCursor fields(line.data(), line.data() + line.size());
    if (!fields.nextToken(keyword)) continue;
    if (keyword[0] == '#') {
      if (cloud.points.empty()) cloud.comments.push_back(commentText(line));
      continue;
    }
    if (keyword == "v") {
      cloud.points.push_back(parseVertex(path, lineNo, fields));
      checkPointCount(path, cloud.points.size(), opts.maxPoints, sizeof(Vec3));
    } else if (keyword == "f") {
      parseFace(path, lineNo, fields, cloud, polygon);
    }
  }
  if (cloud.points.empty()) throwBadInput(path, "not an OBJ file (no 'v' vertex lines)");
  return cloud;
}

}  // namespace sf::io
