#include "io/PlyWriter.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/CloudConsistency.h"
#include <charconv>
#include <cstring>

namespace sf::io {
namespace {

struct Column {
  std::string name;
  PlyType type;
  const std::vector<float>* values;
};

std::vector<Column> extraColumns(const PointCloud& cloud, const std::string& path) {
  std::vector<Column> columns;
  for (const auto& [name, values] : cloud.extra) {
    PlyType type = PlyType::Float;
    auto it = cloud.extraTypes.find(name);
    if (it != cloud.extraTypes.end() && !parsePlyType(it->second, type))
      throw Error(ErrorKind::BadUsage, "cannot write: extra property '" + name + "' has unknown type '" +
                                           it->second + "'", path);
    columns.push_back({name, type, &values});
  }
  return columns;
}

const char* encodingName(PlyEncoding encoding) {
  switch (encoding) {
    case PlyEncoding::Ascii: return "ascii";
    case PlyEncoding::BinaryLittleEndian: return "binary_little_endian";
    case PlyEncoding::BinaryBigEndian: return "binary_big_endian";
  }
  return "";
}

std::string header(const PointCloud& cloud, const std::vector<Column>& extras, PlyEncoding encoding) {
  std::string h = "ply\nformat " + std::string(encodingName(encoding)) + " 1.0\ncomment ShapeFactor\n";
  for (const std::string& c : cloud.comments)
    if (c != "ShapeFactor") h += "comment " + c + "\n";
  h += "element vertex " + std::to_string(cloud.points.size()) + "\n";
  h += "property float x\nproperty float y\nproperty float z\n";
  if (!cloud.normals.empty()) h += "property float nx\nproperty float ny\nproperty float nz\n";
  for (const auto& c : extras) h += std::string("property ") + plyTypeName(c.type) + " " + c.name + "\n";
  if (!cloud.faces.empty())
    h += "element face " + std::to_string(cloud.faces.size()) + "\nproperty list uchar int vertex_indices\n";
  return h + "end_header\n";
}

bool hostIsLittleEndian() {
  const uint16_t probe = 1;
  char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

std::string binaryBody(const PointCloud& cloud, const std::vector<Column>& extras, bool swap) {
  size_t stride = 12 + (cloud.normals.empty() ? 0 : 12);
  for (const auto& c : extras) stride += plyTypeSize(c.type);
  std::string body(cloud.points.size() * stride + cloud.faces.size() * 13, '\0');
  char* out = body.data();
  // In the host's byte order a float or int32 is stored as it is in memory:
  // copied, not converted value by value (a body file's 800,000 values).
  auto putFloats = [&](const Vec3& v) {
    if (!swap) {
      std::memcpy(out, v.data(), 12);
      out += 12;
      return;
    }
    for (int a = 0; a < 3; ++a, out += 4) encodePlyValue(v[a], PlyType::Float, swap, out);
  };
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    putFloats(cloud.points[i]);
    if (!cloud.normals.empty()) putFloats(cloud.normals[i]);
    for (const auto& c : extras) {
      encodePlyValue((*c.values)[i], c.type, swap, out);
      out += plyTypeSize(c.type);
    }
  }
  for (const Triangle& t : cloud.faces) {
    *out++ = 3;
    if (!swap) {
      std::memcpy(out, t.data(), 12);
      out += 12;
      continue;
    }
    for (int32_t index : t) {
      encodePlyValue(index, PlyType::Int, swap, out);
      out += 4;
    }
  }
  return body;
}

void appendNumber(std::string& text, double value, PlyType type) {
  char buffer[32];
  std::to_chars_result r = plyTypeIsInteger(type)
      ? std::to_chars(buffer, buffer + sizeof buffer, static_cast<long long>(value))
      : type == PlyType::Float ? std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value))
                               : std::to_chars(buffer, buffer + sizeof buffer, value);
  text.append(buffer, r.ptr);
}

std::string asciiBody(const PointCloud& cloud, const std::vector<Column>& extras) {
  std::string text;
  text.reserve(cloud.points.size() * 32);
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    for (int a = 0; a < 3; ++a, text += ' ') appendNumber(text, cloud.points[i][a], PlyType::Float);
    if (!cloud.normals.empty())
      for (int a = 0; a < 3; ++a, text += ' ') appendNumber(text, cloud.normals[i][a], PlyType::Float);
    for (const auto& c : extras) {
      appendNumber(text, (*c.values)[i], c.type);
      text += ' ';
    }
    text.back() = '\n';
  }
  for (const Triangle& t : cloud.faces)
    text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return text;
}

}  // namespace

void writePly(const std::string& path, const PointCloud& cloud, PlyEncoding encoding) {
  checkWritable(cloud, path);
  std::vector<Column> extras = extraColumns(cloud, path);
  AtomicFile file(path);
  file.write(header(cloud, extras, encoding));
  if (encoding == PlyEncoding::Ascii) {
    file.write(asciiBody(cloud, extras));
  } else {
    bool fileLittle = encoding == PlyEncoding::BinaryLittleEndian;
    file.write(binaryBody(cloud, extras, fileLittle != hostIsLittleEndian()));
  }
  file.commit();
}

}  // namespace sf::io
