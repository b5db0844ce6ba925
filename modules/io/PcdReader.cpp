#include "io/PcdReader.h"
#include "core/Error.h"
#include "io/PlyType.h"
#include "io/SizeLimits.h"
#include "io/TextCursor.h"
#include <charconv>
#include <cstring>

namespace sf::io {
namespace {

struct PcdField {
  std::string name;
  size_t size = 4;
  char type = 'F';
  size_t count = 1;
  size_t offset = 0;      // within a binary record
  bool plyTypeKnown = false;
  PlyType plyType = PlyType::Float;
};

struct PcdHeader {
  std::vector<PcdField> fields;
  size_t width = 0, height = 1, points = 0;
  bool havePoints = false;
  std::string data;
  size_t dataOffset = 0;
  size_t recordSize = 0;
};

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  TextCursor cursor(line.data(), line.data() + line.size());
  std::string_view token;
  while (cursor.nextToken(token)) out.push_back(token);
  return out;
}

size_t toCount(const std::string& path, std::string_view token, const char* what) {
  unsigned long long value = 0;
  auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec != std::errc() || result.ptr != token.data() + token.size())
    throwBadInput(path, std::string("PCD ") + what + " is not a count: '" + std::string(token) + "'");
  return static_cast<size_t>(value);
}

bool plyTypeFor(char type, size_t size, PlyType& out) {
  switch (type) {
    case 'F': out = size == 8 ? PlyType::Double : PlyType::Float; return size == 4 || size == 8;
    case 'I': out = size == 1 ? PlyType::Char : size == 2 ? PlyType::Short : PlyType::Int; return size == 1 || size == 2 || size == 4;
    case 'U': out = size == 1 ? PlyType::UChar : size == 2 ? PlyType::UShort : PlyType::UInt; return size == 1 || size == 2 || size == 4;
    default: return false;
  }
}

void applyLine(const std::string& path, const std::vector<std::string_view>& w, PcdHeader& h) {
  const std::string_view key = w[0];
  auto ensureFieldCount = [&](const char* what) {
    if (w.size() - 1 != h.fields.size())
      throwBadInput(path, std::string("PCD ") + what + " has " + std::to_string(w.size() - 1) +
                              " entries but FIELDS has " + std::to_string(h.fields.size()));
  };
  if (key == "FIELDS") {
    h.fields.clear();
    for (size_t i = 1; i < w.size(); ++i) h.fields.push_back(PcdField{std::string(w[i])});
  } else if (key == "SIZE") {
    ensureFieldCount("SIZE");
    for (size_t i = 1; i < w.size(); ++i) h.fields[i - 1].size = toCount(path, w[i], "SIZE");
  } else if (key == "TYPE") {
    ensureFieldCount("TYPE");
    for (size_t i = 1; i < w.size(); ++i) h.fields[i - 1].type = w[i].empty() ? '?' : w[i][0];
  } else if (key == "COUNT") {
    ensureFieldCount("COUNT");
    for (size_t i = 1; i < w.size(); ++i) h.fields[i - 1].count = toCount(path, w[i], "COUNT");
  } else if (key == "WIDTH" && w.size() == 2) {
    h.width = toCount(path, w[1], "WIDTH");
  } else if (key == "HEIGHT" && w.size() == 2) {
    h.height = toCount(path, w[1], "HEIGHT");
  } else if (key == "POINTS" && w.size() == 2) {
    h.points = toCount(path, w[1], "POINTS");
    h.havePoints = true;
  }  // VERSION and VIEWPOINT do not change how points are read
}

void finishFields(const std::string& path, PcdHeader& h) {
  if (h.fields.empty()) throwBadInput(path, "PCD header has no FIELDS line");
  for (auto& f : h.fields) {
    if (f.type != 'F' && f.type != 'I' && f.type != 'U')
      throwBadInput(path, "unsupported PCD TYPE '" + std::string(1, f.type) + "' of field '" + f.name + "'");
    if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8)
      throwBadInput(path, "unsupported PCD SIZE " + std::to_string(f.size) + " of field '" + f.name + "'");
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      throwBadInput(path, "unsupported PCD float SIZE " + std::to_string(f.size) + " of field '" + f.name + "'");
    f.plyTypeKnown = plyTypeFor(f.type, f.size, f.plyType);
    f.offset = h.recordSize;
    h.recordSize += f.size * f.count;
  }
  if (!h.havePoints) h.points = h.width * h.height;
}

PcdHeader parseHeader(const FileBuffer& file) {
  const std::string& path = file.path();
  TextCursor lines(file.data(), file.data() + file.size());
  std::string_view line;
  PcdHeader h;
  bool sawKeyword = false;
  while (lines.nextLine(line)) {
    std::vector<std::string_view> w = tokens(line);
    if (w.empty() || w[0][0] == '#') continue;
    if (w[0] == "DATA") {
      if (w.size() != 2) throwBadInput(path, "malformed PCD DATA line");
      h.data = std::string(w[1]);
      h.dataOffset = static_cast<size_t>(lines.position() - file.data());
      finishFields(path, h);
      return h;
    }
    static const char* kKeys[] = {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS"};
    bool known = false;
    for (const char* k : kKeys) known = known || w[0] == k;
    if (!known) {
      if (!sawKeyword) throwBadInput(path, "not a PCD file (no PCD header keywords)");
      throwBadInput(path, "unknown PCD header line '" + std::string(line.substr(0, 60)) + "'");
    }
    sawKeyword = true;
    applyLine(path, w, h);
  }
  throwBadInput(path, sawKeyword ? "PCD header has no DATA line (truncated?)" : "not a PCD file");
}

enum class Role { Skip, X, Y, Z, NX, NY, NZ, Extra };

struct FieldPlan {
  Role role = Role::Skip;
  std::vector<float>* column = nullptr;
};

std::vector<FieldPlan> planFields(const std::string& path, const PcdHeader& h, const ReadOptions& opts,
                                  PointCloud& cloud) {
  std::vector<FieldPlan> plan(h.fields.size());
  auto index = [&](const char* name) {
    for (size_t i = 0; i < h.fields.size(); ++i)
      if (h.fields[i].name == name) return static_cast<int>(i);
    return -1;
  };
  for (const char* axis : {"x", "y", "z"})
    if (index(axis) < 0) throwBadInput(path, std::string("PCD has no field '") + axis + "'");
  bool normals = index("normal_x") >= 0 && index("normal_y") >= 0 && index("normal_z") >= 0;
  for (size_t i = 0; i < h.fields.size(); ++i) {
    const PcdField& f = h.fields[i];
    Role role = Role::Skip;
    if (f.name == "x") role = Role::X;
    else if (f.name == "y") role = Role::Y;
    else if (f.name == "z") role = Role::Z;
    else if (normals && f.name == "normal_x") role = Role::NX;
    else if (normals && f.name == "normal_y") role = Role::NY;
    else if (normals && f.name == "normal_z") role = Role::NZ;
    else if (opts.keepExtra && f.count == 1 && f.plyTypeKnown && f.name != "_") role = Role::Extra;
    if (role != Role::Skip && role != Role::Extra && f.count != 1)
      throwBadInput(path, "PCD field '" + f.name + "' has COUNT " + std::to_string(f.count) + "; 1 is needed");
    plan[i].role = role;
    if (role == Role::Extra) {
      plan[i].column = &cloud.extra[f.name];
      cloud.extraTypes[f.name] = plyTypeName(f.plyType);
    }
  }
  if (normals) cloud.normals.resize(h.points);
  cloud.points.resize(h.points);
  for (auto& p : plan)
    if (p.column) p.column->resize(h.points);
  return plan;
}

void store(PointCloud& cloud, const FieldPlan& plan, size_t i, double value) {
  switch (plan.role) {
    case Role::X: cloud.points[i].x() = static_cast<float>(value); break;
    case Role::Y: cloud.points[i].y() = static_cast<float>(value); break;
    case Role::Z: cloud.points[i].z() = static_cast<float>(value); break;
    case Role::NX: cloud.normals[i].x() = static_cast<float>(value); break;
    case Role::NY: cloud.normals[i].y() = static_cast<float>(value); break;
    case Role::NZ: cloud.normals[i].z() = static_cast<float>(value); break;
    case Role::Extra: (*plan.column)[i] = static_cast<float>(value); break;
    case Role::Skip: break;
  }
}

double decodeField(const char* bytes, const PcdField& f) {
  if (f.plyTypeKnown) return decodePlyValue(bytes, f.plyType, false);
  if (f.type == 'I') { int64_t v; std::memcpy(&v, bytes, 8); return static_cast<double>(v); }
  uint64_t v;
  std::memcpy(&v, bytes, 8);
  return static_cast<double>(v);
}

[[noreturn]] void throwTruncated(const std::string& path, const PcdHeader& h, size_t got) {
  throwBadInput(path, "truncated: PCD header declares " + std::to_string(h.points) +
                          " points but the data ends after " + std::to_string(got));
}

void readBinary(const FileBuffer& file, const PcdHeader& h, const std::vector<FieldPlan>& plan,
                PointCloud& cloud) {
  const size_t available = file.size() - h.dataOffset;
  if (h.recordSize == 0) throwBadInput(file.path(), "PCD records have no size");
  if (h.points > available / h.recordSize) throwTruncated(file.path(), h, available / h.recordSize);
  const char* base = file.data() + h.dataOffset;
  for (size_t i = 0; i < h.points; ++i) {
    const char* record = base + i * h.recordSize;
    for (size_t k = 0; k < h.fields.size(); ++k)
      if (plan[k].role != Role::Skip) store(cloud, plan[k], i, decodeField(record + h.fields[k].offset, h.fields[k]));
  }
  size_t extra = available - h.points * h.recordSize;
  if (extra != 0)
    throwBadInput(file.path(), std::to_string(extra) + " bytes of unexpected data after the declared " +
                                   std::to_string(h.points) + " points");
}

void readAscii(const FileBuffer& file, const PcdHeader& h, const std::vector<FieldPlan>& plan,
               PointCloud& cloud) {
  TextCursor cursor(file.data() + h.dataOffset, file.data() + file.size());
  std::string_view token;
  double value = 0;
  for (size_t i = 0; i < h.points; ++i) {
    for (size_t k = 0; k < h.fields.size(); ++k) {
      for (size_t c = 0; c < h.fields[k].count; ++c) {
        if (!cursor.nextToken(token)) throwTruncated(file.path(), h, i);
        if (!parseNumber(token, value))
          throwBadInput(file.path(), "not a number in PCD data: '" + std::string(token.substr(0, 40)) + "'");
        if (c == 0) store(cloud, plan[k], i, value);
      }
    }
  }
  if (!cursor.atEndIgnoringWhitespace())
    throwBadInput(file.path(), "unexpected data after the declared " + std::to_string(h.points) + " points");
}

}  // namespace

PointCloud parsePcd(const FileBuffer& file, const ReadOptions& opts) {
  const std::string& path = file.path();
  PcdHeader h = parseHeader(file);
  if (h.data == "binary_compressed")
    throwBadInput(path, "PCD DATA binary_compressed is not supported",
                  "re-save the cloud as binary or ascii PCD");
  if (h.data != "binary" && h.data != "ascii") throwBadInput(path, "unknown PCD DATA kind '" + h.data + "'");
  checkPointCount(path, h.points, opts.maxPoints, sizeof(Vec3) + 4 * h.fields.size());
  const size_t available = file.size() - h.dataOffset;
  if (h.data == "ascii" && h.points > available / 2 + 1) throwTruncated(path, h, 0);
  if (h.data == "binary" && h.recordSize > 0 && h.points > available / h.recordSize)
    throwTruncated(path, h, available / h.recordSize);
  PointCloud cloud;
  std::vector<FieldPlan> plan = planFields(path, h, opts, cloud);
  if (h.data == "binary") readBinary(file, h, plan, cloud);
  else readAscii(file, h, plan, cloud);
  return cloud;
}

}  // namespace sf::io
