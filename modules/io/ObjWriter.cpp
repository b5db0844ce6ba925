#include "io/ObjWriter.h"
#include "io/AtomicFile.h"
#include "io/CloudConsistency.h"
#include <charconv>

namespace sf::io {
namespace {
void appendVector(std::string& text, const char* keyword, const Vec3& v) {
  char buffer[24];
  text += keyword;
  for (int a = 0; a < 3; ++a) {
    text += ' ';
    auto r = std::to_chars(buffer, buffer + sizeof buffer, v[a]);  // shortest exact float text
    text.append(buffer, r.ptr);
  }
  text += '\n';
}
}  // namespace

void writeObj(const std::string& path, const PointCloud& cloud) {
  checkWritable(cloud, path);
  std::string text = "# ShapeFactor\n";
  for (const std::string& c : cloud.comments)
    if (c != "ShapeFactor") text += "# " + c + "\n";
  text.reserve(cloud.points.size() * 40 + cloud.faces.size() * 30);
  for (const Vec3& p : cloud.points) appendVector(text, "v", p);
  for (const Vec3& n : cloud.normals) appendVector(text, "vn", n);
  const bool normals = !cloud.normals.empty();
  for (const Triangle& t : cloud.faces) {
    text += 'f';
    for (int32_t index : t) {
      std::string one = std::to_string(index + 1);
      text += ' ';
      text += one;
      if (normals) text += "//" + one;
    }
    text += '\n';
  }
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

}  // namespace sf::io
