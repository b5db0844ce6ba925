#pragma once
// Mesh scans (PLY/OBJ/STL with faces) as the points a dense scanner would
// give: samples spread evenly by area over the triangles, so that a mesh whose
// triangles differ in size (fine where the scanner's software kept detail,
// coarse elsewhere) gives the same body as a point scan of the same surface.
// Its vertices alone would not: their density follows the triangulation.
#include "core/PointCloud.h"
#include <cstdint>
#include <vector>

namespace sf::io {

struct SurfaceSampling {
  PointCloud cloud;  // the samples (no faces), sourcePath/units/comments of the mesh
  // Per mesh vertex, the index in cloud of the sample standing for it (the
  // nearest sample), so results per point can be
  // given back per vertex of the file (e.g. the .parts file).
  std::vector<uint32_t> sampleOfVertex;
};

// pointsPerCm2 > 0: about area * density samples at random positions drawn
// systematically along the triangles' cumulative area (each triangle gets
// its share to within one sample), from a fixed seed. Normals are
// interpolated, other per-vertex properties taken from the nearest corner.
// Vertices on no triangle (or only on triangles without area) are kept as
// points. Throws sf::Error (BadInput) naming the file when the samples would
// exceed maxPoints.
SurfaceSampling sampleSurface(const PointCloud& mesh, double pointsPerCm2, size_t maxPoints,
                              uint64_t seed = 1);

}  // namespace sf::io
