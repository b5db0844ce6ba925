#include "io/StlReader.h"
#include "core/Error.h"
#include "io/SizeLimits.h"
#include "io/TextCursor.h"
#include <cstring>
#include <unordered_map>

namespace sf::io {
namespace {

struct VertexKey {
  uint32_t bits[3];
  bool operator==(const VertexKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};

// Merges vertices with identical coordinates (bit-exact; -0 and +0 alike).
class VertexMerger {
public:
  explicit VertexMerger(PointCloud& cloud, size_t expectedTriangles) : cloud_(cloud) {
    index_.reserve(expectedTriangles);
  }
  int32_t add(Vec3 p) {
    for (int a = 0; a < 3; ++a)
      if (p[a] == 0.0f) p[a] = 0.0f;
    VertexKey key;
    std::memcpy(key.bits, p.data(), sizeof key.bits);
    auto [it, inserted] = index_.emplace(key, static_cast<int32_t>(cloud_.points.size()));
    if (inserted) cloud_.points.push_back(p);
    return it->second;
  }

private:
  PointCloud& cloud_;
  std::unordered_map<VertexKey, int32_t, VertexKeyHash> index_;
};

uint32_t declaredTriangles(const FileBuffer& file) {
  uint32_t count = 0;
  std::memcpy(&count, file.data() + 80, 4);  // STL is little-endian; so is every supported host
  return count;
}

bool isBinaryStl(const FileBuffer& file) {
  return file.size() >= 84 && file.size() == 84 + 50ull * declaredTriangles(file);
}

PointCloud parseBinary(const FileBuffer& file, const ReadOptions& opts) {
  const size_t triangles = declaredTriangles(file);
  checkPointCount(file.path(), triangles * 3, opts.maxPoints, sizeof(Vec3));
  PointCloud cloud;
  cloud.faces.reserve(triangles);
  VertexMerger merger(cloud, triangles);
  const char* record = file.data() + 84;
  for (size_t t = 0; t < triangles; ++t, record += 50) {
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      Vec3 p;
      std::memcpy(p.data(), record + 12 + 12 * k, 12);  // skip the facet normal
      tri[k] = merger.add(p);
    }
    cloud.faces.push_back(tri);
  }
  return cloud;
}

PointCloud parseAscii(const FileBuffer& file, const ReadOptions& opts) {
  const std::string& path = file.path();
  PointCloud cloud;
  VertexMerger merger(cloud, file.size() / 200);
  TextCursor cursor(file.data(), file.data() + file.size());
  std::string_view token;
  Triangle tri{};
  size_t corner = 0;
  while (cursor.nextToken(token)) {
    if (token != "vertex") continue;  // solid/facet/normal/outer/loop/end* carry no vertices
    Vec3 p;
    for (int a = 0; a < 3; ++a) {
      if (!cursor.nextToken(token) || !parseNumber(token, p[a]))
        throwBadInput(path, "STL 'vertex' needs three numbers (facet " +
                                std::to_string(cloud.faces.size()) + ")");
    }
    tri[corner++] = merger.add(p);
    if (corner == 3) {
      cloud.faces.push_back(tri);
      corner = 0;
      checkPointCount(path, cloud.faces.size() * 3, opts.maxPoints, sizeof(Vec3));
    }
  }
  if (corner != 0) throwBadInput(path, "truncated: the last STL facet has fewer than 3 vertices");
  if (cloud.faces.empty()) throwBadInput(path, "STL file has no facets");
  return cloud;
}

bool startsWithSolid(const FileBuffer& file) {
  std::string_view text = file.view();
  size_t start = text.find_first_not_of(" \t\r\n");
  return start != std::string_view::npos && text.substr(start, 5) == "solid";
}

}  // namespace

PointCloud parseStl(const FileBuffer& file, const ReadOptions& opts) {
  if (isBinaryStl(file)) return parseBinary(file, opts);
  if (startsWithSolid(file) && !looksBinary(file.view().substr(0, 4096))) return parseAscii(file, opts);
  if (file.size() >= 84) {
    const size_t triangles = declaredTriangles(file);
    throwBadInput(file.path(),
                  "not a valid STL file: as binary STL its header declares " + std::to_string(triangles) +
                      " triangles (" + std::to_string(84 + 50ull * triangles) + " bytes) but the file has " +
                      std::to_string(file.size()) + " bytes (truncated or extra data), and it is not ascii STL");
  }
  throwBadInput(file.path(), "not an STL file (too short for binary STL and no 'solid' keyword)");
}

}  // namespace sf::io
