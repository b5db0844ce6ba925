#pragma once
// A scan as read from disk: points (float, mm once units are resolved), optional
// normals, optional faces (mesh formats), and any extra per-vertex properties
// the file carried (kept so that a PLY round trip loses nothing).
#include "core/Types.h"
#include <map>
#include <string>
#include <vector>

namespace sf {

enum class Units { Millimetres, Centimetres, Metres };
inline const char* unitsName(Units u) {
  return u == Units::Metres ? "m" : u == Units::Centimetres ? "cm" : "mm";
}
inline double millimetresPer(Units u) {
  return u == Units::Metres ? 1000.0 : u == Units::Centimetres ? 10.0 : 1.0;
}

struct PointCloud {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;                           // empty or one per point
  std::vector<Triangle> faces;                         // empty for pure point clouds
  std::map<std::string, std::vector<float>> extra;     // name -> one value per point
  // PLY type name ("uchar", "float", ...) of each extra property as read, so a
  // writer can store it back with the same type; missing entries mean "float".
  std::map<std::string, std::string> extraTypes;
  // Header comments (PLY "comment" lines, OBJ "#" lines before the data), without
  // the keyword; writers store them back. Body files carry their metadata here.
  std::vector<std::string> comments;
  std::string sourcePath;                              // where it was read from
  Units sourceUnits = Units::Millimetres;              // units of the file on disk

  size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

}  // namespace sf
