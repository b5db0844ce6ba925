#pragma once
// Distances to a triangle mesh through a uniform grid: point-to-surface distance
// and nearest vertex. Used to check a body mesh against its scan (and to colour
// the cloud by distance in the GUI) and by the evaluation tests.
#include "core/Types.h"
#include <vector>

namespace sf {

class MeshDistance {
public:
  // `cellMm` <= 0 picks a cell size from the mesh's size and triangle count.
  // Throws BadInput for an empty mesh or a face naming a missing vertex.
  MeshDistance(std::vector<Vec3> vertices, std::vector<Triangle> faces, float cellMm = 0.f);

  // Unsigned distance from p to the nearest triangle; `face` gets its index.
  float distance(const Vec3& p, int* face = nullptr) const;
  std::vector<float> distances(const std::vector<Vec3>& points) const;
  // Index of the vertex nearest to p (vertices not used by any face included).
  int nearestVertex(const Vec3& p) const;

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Triangle>& faces() const { return faces_; }

private:
  struct Grid {
    Vec3 origin = Vec3::Zero();
    float cell = 1.f;
    Eigen::Vector3i dims = Eigen::Vector3i::Ones();
    std::vector<int> start;  // CSR: items of cell c are items[start[c] .. start[c+1])
    std::vector<int> items;
    Eigen::Vector3i cellOf(const Vec3& p) const;
    int index(const Eigen::Vector3i& c) const { return (c.z() * dims.y() + c.y()) * dims.x() + c.x(); }
  };
  // Visits cells in growing shells around p until no closer item can remain.
  static float boxDistance(const Grid& g, const Eigen::Vector3i& c, const Vec3& p);
  template <class Visit> void search(const Grid& g, const Vec3& p, float& best, Visit visit) const;
  void buildGrid(Grid& g, int itemCount, float cell, const std::vector<Vec3>& lo,
                 const std::vector<Vec3>& hi);

  std::vector<Vec3> vertices_;
  std::vector<Triangle> faces_;
  Grid faceGrid_, vertexGrid_;
};

// Closest point to p on triangle (a, b, c).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace sf
