#pragma once
// Distance of a morph to a reference surface given as a mesh file in a scan
// frame (e.g. the population's clean ground-truth fNNN.mesh.ply), for the
// evaluation: the file is read (units resolved to mm), mapped to the body frame
// with scan_to_body and queried with MeshDistance.
#include "core/Types.h"
#include <memory>
#include <string>
#include <vector>

namespace sf::shapefactor {

class SurfaceDistance {
public:
  // Throws BadInput naming the file if it cannot be read or has no faces.
  SurfaceDistance(const std::string& meshFile, const Mat4d& scanToBody);
  ~SurfaceDistance();
  SurfaceDistance(SurfaceDistance&&) noexcept;

  // Mean unsigned distance of the points to the surface, mm.
  double meanDistance(const std::vector<Vec3>& points) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sf::shapefactor
