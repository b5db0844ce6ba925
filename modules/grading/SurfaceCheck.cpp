#include "grading/SurfaceCheck.h"

namespace sf::grading {
namespace {

Vec3d faceNormal(const std::vector<Vec3>& v, const Triangle& t) {
  const Vec3d a = v[size_t(t[0])].cast<double>();
  return (v[size_t(t[1])].cast<double>() - a).cross(v[size_t(t[2])].cast<double>() - a);
}

}  // namespace

double enclosedLitres(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces) {
  double sixVolume = 0;
  for (const Triangle& t : faces)
    sixVolume += vertices[size_t(t[0])].cast<double>().dot(
        vertices[size_t(t[1])].cast<double>().cross(vertices[size_t(t[2])].cast<double>()));
  return sixVolume / 6.0 * 1e-6;  // mm^3 -> litres
}

SurfaceCheck::SurfaceCheck(const BodyMesh& reference) : faces_(reference.faces) {
  referenceNormals_.reserve(faces_.size());
  for (const Triangle& t : faces_) {
    const Vec3d n = faceNormal(reference.vertices, t);
    referenceNormals_.push_back(n.norm() > 0 ? Vec3d(n / n.norm()) : Vec3d::Zero());
  }
}

SurfaceReport SurfaceCheck::check(const std::vector<Vec3>& vertices) const {
  SurfaceReport report;
  report.volumeLitres = enclosedLitres(vertices, faces_);
  for (size_t f = 0; f < faces_.size(); ++f) {
    const Vec3d n = faceNormal(vertices, faces_[f]);
    report.flippedTriangles += n.dot(referenceNormals_[f]) < kFlippedCosine * n.norm();
  }
  return report;
}

}  // namespace sf::grading
