#include "phantom/SurfaceMesher.h"
#include "core/Error.h"

namespace sf {
namespace {
int32_t addVertex(const Vec3d& p, uint8_t part, PhantomMesh& mesh) {
  mesh.vertices.push_back(p.cast<float>());
  mesh.part.push_back(part);
  return int32_t(mesh.vertices.size() - 1);
}

Vec3d centroid(const Ring3& ring) {
  Vec3d c = Vec3d::Zero();
  for (const Vec3d& p : ring) c += p;
  return c / double(ring.size());
}

// Fan from a centre to a ring; `outwardIsBackward` for the start cap.
void addFan(int32_t centre, int32_t first, int n, bool startCap, PhantomMesh& mesh) {
  for (int j = 0; j < n; ++j) {
    const int32_t a = first + j, b = first + (j + 1) % n;
    mesh.faces.push_back(startCap ? Triangle{centre, b, a} : Triangle{centre, a, b});
  }
}
}  // namespace

size_t appendSurface(const SolidSurface& s, uint8_t part, PhantomMesh& mesh) {
  if (s.rings.size() < 2) throw Error(ErrorKind::Internal, "phantom surface needs >= 2 rings");
  const int n = int(s.rings.front().size());
  const size_t firstFace = mesh.faces.size();
  std::vector<int32_t> ringStart;
  const size_t newVertices = s.rings.size() * size_t(n) + 2;
  mesh.vertices.reserve(mesh.vertices.size() + newVertices);
  mesh.part.reserve(mesh.part.size() + newVertices);
  mesh.faces.reserve(mesh.faces.size() + 2 * newVertices);
  for (const Ring3& ring : s.rings) {
    if (int(ring.size()) != n) throw Error(ErrorKind::Internal, "phantom rings differ in size");
    ringStart.push_back(int32_t(mesh.vertices.size()));
    for (const Vec3d& p : ring) addVertex(p, part, mesh);
  }
  for (size_t r = 0; r + 1 < s.rings.size(); ++r) {
    for (int j = 0; j < n; ++j) {
      const int32_t a = ringStart[r] + j, b = ringStart[r] + (j + 1) % n;
      const int32_t c = ringStart[r + 1] + j, d = ringStart[r + 1] + (j + 1) % n;
      mesh.faces.push_back({a, b, c});  // (along the ring) x (along the stack) = outward
      mesh.faces.push_back({b, d, c});
    }
  }
  const int32_t startCentre =
      addVertex(s.hasStartPole ? s.startPole : centroid(s.rings.front()), part, mesh);
  addFan(startCentre, ringStart.front(), n, true, mesh);
  const int32_t endCentre =
      addVertex(s.hasEndPole ? s.endPole : centroid(s.rings.back()), part, mesh);
  addFan(endCentre, ringStart.back(), n, false, mesh);
  return firstFace;
}

}  // namespace sf
