#include "shapefactor/SurfaceDistance.h"
#include "core/Error.h"
#include "io/ScanReader.h"
#include "mesh/MeshDistance.h"

namespace sf::shapefactor {

struct SurfaceDistance::Impl {
  explicit Impl(MeshDistance d) : distance(std::move(d)) {}
  MeshDistance distance;
};

namespace {

MeshDistance loadSurface(const std::string& file, const Mat4d& scanToBody) {
  PointCloud mesh = io::readScan(file);
  if (mesh.faces.empty()) throwBadInput(file, "the reference surface has no faces");
  for (Vec3& p : mesh.points)
    p = (scanToBody.topLeftCorner<3, 3>() * p.cast<double>() + scanToBody.topRightCorner<3, 1>())
            .cast<float>();
  return MeshDistance(std::move(mesh.points), std::move(mesh.faces));
}

}  // namespace

SurfaceDistance::SurfaceDistance(const std::string& file, const Mat4d& scanToBody)
    : impl_(std::make_unique<Impl>(loadSurface(file, scanToBody))) {}
SurfaceDistance::~SurfaceDistance() = default;
SurfaceDistance::SurfaceDistance(SurfaceDistance&&) noexcept = default;

double SurfaceDistance::meanDistance(const std::vector<Vec3>& points) const {
  if (points.empty()) throw Error(ErrorKind::Internal, "no points to compare with the surface");
  double sum = 0;
  for (const Vec3& p : points) sum += impl_->distance.distance(p);
  return sum / double(points.size());
}

}  // namespace sf::shapefactor
