#include "io/PlyReader.h"
#include "core/Error.h"
#include "io/PageFaults.h"
#include "io/PlyHeader.h"
#include "io/SizeLimits.h"
#include "io/TextCursor.h"
#include <cmath>
#include <cstring>

namespace sf::io {
namespace {

// What the reader does with each property of an element.
enum class Role : uint8_t { Skip, X, Y, Z, NX, NY, NZ, Extra, FaceIndices };

struct PropertyPlan {
  Role role = Role::Skip;
  int extraSlot = -1;
};

// Where the values of the current element go.
struct Target {
  PointCloud& cloud;
  std::vector<std::vector<float>*> extraColumns;  // by extraSlot
  std::vector<int64_t> polygon;                   // indices of the current face
};

bool hostIsLittleEndian() {
  const uint16_t probe = 1;
  char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

[[noreturn]] void throwTruncated(const std::string& path, const PlyElement& el, size_t record) {
  throwBadInput(path, "truncated: element '" + el.name + "' declares " + std::to_string(el.count) +
                          " records but the data ends in record " + std::to_string(record));
}

// ---- planning --------------------------------------------------------------

std::vector<PropertyPlan> planVertex(const std::string& path, const PlyElement& el,
                                     const ReadOptions& opts, Target& target) {
  static const char* kAxes[] = {"x", "y", "z"};
  for (const char* axis : kAxes) {
    int index = el.find(axis);
    if (index < 0) throwBadInput(path, std::string("PLY vertex element has no property '") + axis + "'");
    if (el.properties[index].isList)
      throwBadInput(path, std::string("PLY vertex property '") + axis + "' is a list");
  }
  bool hasNormals = el.find("nx") >= 0 && el.find("ny") >= 0 && el.find("nz") >= 0;
  std::vector<PropertyPlan> plan(el.properties.size());
  for (size_t i = 0; i < el.properties.size(); ++i) {
    const PlyProperty& p = el.properties[i];
    if (p.isList) continue;  // per-vertex lists cannot be kept in PointCloud: skipped
    const std::string& n = p.name;
    if (n == "x") plan[i].role = Role::X;
    else if (n == "y") plan[i].role = Role::Y;
    else if (n == "z") plan[i].role = Role::Z;
    else if (hasNormals && n == "nx") plan[i].role = Role::NX;
    else if (hasNormals && n == "ny") plan[i].role = Role::NY;
    else if (hasNormals && n == "nz") plan[i].role = Role::NZ;
    else if (opts.keepExtra) {
      plan[i].role = Role::Extra;
      plan[i].extraSlot = static_cast<int>(target.extraColumns.size());
      target.cloud.extraTypes[n] = plyTypeName(p.type);
      target.extraColumns.push_back(&target.cloud.extra[n]);
    }
  }
  return plan;
}

int faceIndexProperty(const PlyElement& el) {
  int index = el.find("vertex_indices");
  if (index < 0) index = el.find("vertex_index");
  return index;
}

std::vector<PropertyPlan> planFace(const std::string& path, const PlyElement& el) {
  std::vector<PropertyPlan> plan(el.properties.size());
  int index = faceIndexProperty(el);
  if (index >= 0) {
    const PlyProperty& p = el.properties[index];
    if (!p.isList) throwBadInput(path, "PLY face property '" + p.name + "' is not a list");
    if (!plyTypeIsInteger(p.type))
      throwBadInput(path, std::string("unsupported PLY list type: face indices of type '") +
                              plyTypeName(p.type) + "'");
    plan[index].role = Role::FaceIndices;
  }
  return plan;
}

// ---- storing values --------------------------------------------------------

void storeScalar(Target& target, const PropertyPlan& plan, size_t record, double value) {
  auto& cloud = target.cloud;
  switch (plan.role) {
    case Role::X: cloud.points[record].x() = static_cast<float>(value); break;
    case Role::Y: cloud.points[record].y() = static_cast<float>(value); break;
    case Role::Z: cloud.points[record].z() = static_cast<float>(value); break;
    case Role::NX: cloud.normals[record].x() = static_cast<float>(value); break;
    case Role::NY: cloud.normals[record].y() = static_cast<float>(value); break;
    case Role::NZ: cloud.normals[record].z() = static_cast<float>(value); break;
    case Role::Extra: (*target.extraColumns[plan.extraSlot])[record] = static_cast<float>(value); break;
    default: break;
  }
}

void finishPolygon(const std::string& path, Target& target, size_t record) {
  auto& poly = target.polygon;
  if (poly.size() < 3)
    throwBadInput(path, "face " + std::to_string(record) + " has " + std::to_string(poly.size()) +
                            " vertices; at least 3 are needed");
  for (int64_t index : poly) {
    if (index < 0 || index > INT32_MAX)
      throwBadInput(path, "face " + std::to_string(record) + " references vertex " +
                              std::to_string(index) + ", which is out of range");
  }
  for (size_t k = 1; k + 1 < poly.size(); ++k)  // fan around the first vertex
    target.cloud.faces.push_back({static_cast<int32_t>(poly[0]), static_cast<int32_t>(poly[k]),
                                  static_cast<int32_t>(poly[k + 1])});
}

// ---- value sources: the same element walk for binary and ascii data ---------

class BinarySource {
public:
  BinarySource(const char* begin, const char* end, bool swap) : pos_(begin), end_(end), swap_(swap) {}
  bool read(PlyType type, double& value) {
    size_t size = plyTypeSize(type);
    if (static_cast<size_t>(end_ - pos_) < size) return false;
    value = decodePlyValue(pos_, type, swap_);
    pos_ += size;
    return true;
  }
  size_t remaining() const { return static_cast<size_t>(end_ - pos_); }
  const char* position() const { return pos_; }
  void advance(size_t bytes) { pos_ += bytes; }
  bool swap() const { return swap_; }

private:
  const char* pos_;
  const char* end_;
  bool swap_;
};

class AsciiSource {
public:
  AsciiSource(const std::string& path, const char* begin, const char* end)
      : path_(path), cursor_(begin, end) {}
  bool read(PlyType, double& value) {
    std::string_view token;
    if (!cursor_.nextToken(token)) return false;
    if (!parseNumber(token, value))
      throwBadInput(path_, "not a number in PLY ascii data: '" + std::string(token.substr(0, 40)) + "'");
    return true;
  }
  size_t remaining() const { return cursor_.remaining(); }
  TextCursor& cursor() { return cursor_; }

private:
  const std::string& path_;
  TextCursor cursor_;
};

template <class Source>
void readRecordSequentially(const std::string& path, Source& source, const PlyElement& el,
                            const std::vector<PropertyPlan>& plan, Target& target, size_t record) {
  double value = 0;
  for (size_t i = 0; i < el.properties.size(); ++i) {
    const PlyProperty& p = el.properties[i];
    if (!p.isList) {
      if (!source.read(p.type, value)) throwTruncated(path, el, record);
      storeScalar(target, plan[i], record, value);
      continue;
    }
    if (!source.read(p.countType, value)) throwTruncated(path, el, record);
    if (value < 0) throwBadInput(path, "negative list length in element '" + el.name + "'");
    // Checked as a double: an ascii count of 1e300 or nan cannot reach the cast (fuzz_ply).
    if (!(value <= double(source.remaining()))) throwTruncated(path, el, record);
    const auto length = static_cast<size_t>(value);
    bool isFace = plan[i].role == Role::FaceIndices;
    if (isFace) target.polygon.clear();
    for (size_t k = 0; k < length; ++k) {
      if (!source.read(p.type, value)) throwTruncated(path, el, record);
      if (isFace && !(std::abs(value) < 9.0e18))  // beyond int64: no vertex index
        throwBadInput(path, "face index out of range in element '" + el.name + "'");
      if (isFace) target.polygon.push_back(static_cast<int64_t>(value));
    }
    if (isFace) finishPolygon(path, target, record);
  }
}

template <class Source>
void readElementSequentially(const std::string& path, Source& source, const PlyElement& el,
                             const std::vector<PropertyPlan>& plan, Target& target) {
  for (size_t record = 0; record < el.count; ++record)
    readRecordSequentially(path, source, el, plan, target, record);
}

// Fixed-size binary records: bounds checked once, then values decoded at known
// offsets; x y z as native floats in a row are copied with one memcpy.
void readFixedBinaryVertices(const std::string& path, BinarySource& source, const PlyElement& el,
                             const std::vector<PropertyPlan>& plan, Target& target) {
  const size_t stride = el.recordSize();
  if (el.count > source.remaining() / stride) throwTruncated(path, el, source.remaining() / stride);
  std::vector<size_t> offsets(el.properties.size());
  size_t xOffset = 0, offset = 0;
  for (size_t i = 0; i < el.properties.size(); ++i) {
    offsets[i] = offset;
    if (plan[i].role == Role::X) xOffset = offset;
    offset += plyTypeSize(el.properties[i].type);
  }
  const int xi = el.find("x"), yi = el.find("y"), zi = el.find("z");
  const bool packedXyz = !source.swap() && el.properties[xi].type == PlyType::Float &&
                         el.properties[yi].type == PlyType::Float &&
                         el.properties[zi].type == PlyType::Float &&
                         offsets[yi] == xOffset + 4 && offsets[zi] == xOffset + 8;
  std::vector<size_t> others;  // properties decoded one by one
  for (size_t i = 0; i < plan.size(); ++i) {
    bool isXyz = plan[i].role == Role::X || plan[i].role == Role::Y || plan[i].role == Role::Z;
    if (plan[i].role != Role::Skip && !(packedXyz && isXyz)) others.push_back(i);
  }
  const char* base = source.position();
  if (el.count == 0) {
    // nothing to copy (and memcpy into an empty vector's null data() is UB)
  } else if (packedXyz && stride == 12 && others.empty()) {
    std::memcpy(static_cast<void*>(target.cloud.points.data()), base, el.count * stride);
  } else {
    for (size_t r = 0; r < el.count; ++r) {
      const char* record = base + r * stride;
      if (packedXyz) std::memcpy(target.cloud.points[r].data(), record + xOffset, 12);
      for (size_t i : others)
        storeScalar(target, plan[i], r, decodePlyValue(record + offsets[i], el.properties[i].type, source.swap()));
    }
  }
  source.advance(el.count * stride);
}

// Minimum bytes (binary) or characters (ascii) an element's data can occupy:
// used to reject impossible counts before allocating.
size_t minimumBytes(const PlyElement& el, bool ascii) {
  size_t perRecord = 0;
  for (const auto& p : el.properties)
    perRecord += ascii ? 2 : plyTypeSize(p.isList ? p.countType : p.type);
  return perRecord;
}

void checkFits(const std::string& path, const PlyElement& el, size_t remaining, bool ascii) {
  size_t perRecord = minimumBytes(el, ascii);
  if (perRecord == 0) return;
  // ascii: n tokens need at least 2n-1 characters, hence the +1.
  size_t budget = remaining + (ascii ? 1 : 0);
  if (el.count > budget / perRecord) throwTruncated(path, el, budget / perRecord);
}

template <class Source>
void readElement(const std::string& path, Source& source, const PlyElement& el,
                 const ReadOptions& opts, Target& target, bool ascii) {
  checkFits(path, el, source.remaining(), ascii);
  std::vector<PropertyPlan> plan(el.properties.size());
  if (el.name == "vertex") {
    plan = planVertex(path, el, opts, target);
    target.cloud.points.resize(el.count);
    prefaultForWrite(target.cloud.points.data(), el.count * sizeof(Vec3));
    for (auto* column : target.extraColumns) column->resize(el.count);
    for (const auto& p : plan)
      if (p.role == Role::NX) target.cloud.normals.resize(el.count);
  } else if (el.name == "face") {
    plan = planFace(path, el);
    if (faceIndexProperty(el) >= 0) target.cloud.faces.reserve(el.count);
  }
  if constexpr (std::is_same_v<Source, BinarySource>) {
    if (!el.hasLists()) {
      if (el.name == "vertex") return readFixedBinaryVertices(path, source, el, plan, target);
      size_t stride = el.recordSize();
      source.advance(el.count * stride);  // checkFits proved it is there
      return;
    }
  }
  readElementSequentially(path, source, el, plan, target);
}

void checkHeader(const std::string& path, const PlyHeader& header, const ReadOptions& opts) {
  int vertices = -1;
  for (size_t i = 0; i < header.elements.size(); ++i) {
    const PlyElement& el = header.elements[i];
    if (el.name == "vertex") {
      if (vertices >= 0) throwBadInput(path, "PLY has two 'vertex' elements");
      vertices = static_cast<int>(i);
    }
  }
  if (vertices < 0) throwBadInput(path, "PLY has no 'vertex' element");
  const PlyElement& v = header.elements[vertices];
  checkPointCount(path, v.count, opts.maxPoints, sizeof(Vec3) + 4 * v.properties.size());
}

}  // namespace

PointCloud parsePly(const FileBuffer& file, const ReadOptions& opts) {
  const std::string& path = file.path();
  PlyHeader header = parsePlyHeader(file);
  checkHeader(path, header, opts);
  PointCloud cloud;
  cloud.comments = std::move(header.comments);
  Target target{cloud, {}, {}};
  const char* begin = file.data() + header.dataOffset;
  const char* end = file.data() + file.size();
  if (header.encoding == PlyEncoding::Ascii) {
    AsciiSource source(path, begin, end);
    for (const auto& el : header.elements) readElement(path, source, el, opts, target, true);
    std::string_view extra;
    if (!source.cursor().atEndIgnoringWhitespace() && source.cursor().nextToken(extra))
      throwBadInput(path, "unexpected data after the declared elements: '" +
                              std::string(extra.substr(0, 40)) + "'",
                    "the header counts are smaller than the data");
  } else {
    bool fileLittle = header.encoding == PlyEncoding::BinaryLittleEndian;
    BinarySource source(begin, end, fileLittle != hostIsLittleEndian());
    for (const auto& el : header.elements) readElement(path, source, el, opts, target, false);
    if (source.remaining() != 0)
      throwBadInput(path, std::to_string(source.remaining()) +
                              " bytes of unexpected data after the declared elements",
                    "the header counts are smaller than the data");
  }
  return cloud;
}

}  // namespace sf::io
