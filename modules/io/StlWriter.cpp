#include "io/StlWriter.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/CloudConsistency.h"
#include <cstring>

namespace sf::io {

void writeStl(const std::string& path, const PointCloud& cloud) {
  checkWritable(cloud, path);
  if (cloud.faces.empty())
    throw Error(ErrorKind::BadUsage, "cannot write STL: the cloud has no faces", path,
                {}, "write points as .ply or .obj");
  if (cloud.faces.size() > UINT32_MAX) throw Error(ErrorKind::BadUsage, "too many faces for STL", path);
  std::string data(84 + 50 * cloud.faces.size(), '\0');
  std::memcpy(data.data(), "binary STL written by ShapeFactor", 33);  // must not begin with "solid"
  const auto count = static_cast<uint32_t>(cloud.faces.size());
  std::memcpy(data.data() + 80, &count, 4);
  char* out = data.data() + 84;
  for (const Triangle& t : cloud.faces) {
    const Vec3& a = cloud.points[t[0]];
    const Vec3& b = cloud.points[t[1]];
    const Vec3& c = cloud.points[t[2]];
    Vec3 normal = (b - a).cross(c - a);
    if (normal.norm() > 0) normal.normalize();
    std::memcpy(out, normal.data(), 12);
    std::memcpy(out + 12, a.data(), 12);
    std::memcpy(out + 24, b.data(), 12);
    std::memcpy(out + 36, c.data(), 12);
    out += 50;  // the 2-byte attribute count stays 0
  }
  AtomicFile file(path);
  file.write(data);
  file.commit();
}

}  // namespace sf::io
