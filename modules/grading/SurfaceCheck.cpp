#include "grading/SurfaceCheck.h"

namespace sf::grading {
namespace {

// In float: the edges are short, so their cross product loses nothing that matters.
Vec3 faceNormal(const std::vector<Vec3>& v, const Triangle& t) {
  const Vec3& a = v[size_t(t[0])];
  return (v[size_t(t[1])] - a).cross(v[size_t(t[2])] - a);
}

}  // namespace

// v0 . (v1 x v2) = v0 . ((v1 - v0) x (v2 - v0)): the volume term is the face
// normal dotted with its first vertex, so one cross product serves both checks.
double enclosedLitres(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces) {
  double sixVolume = 0;
  for (const Triangle& t : faces) sixVolume += double(vertices[size_t(t[0])].dot(faceNormal(vertices, t)));
  return sixVolume / 6.0 * 1e-6;  // mm^3 -> litres
}

SurfaceCheck::SurfaceCheck(const BodyMesh& reference) : faces_(reference.faces) {
  referenceNormals_.reserve(faces_.size());
  for (const Triangle& t : faces_) {
    const Vec3 n = faceNormal(reference.vertices, t);
    referenceNormals_.push_back(n.norm() > 0 ? Vec3(n / n.norm()) : Vec3::Zero());
  }
}

SurfaceReport SurfaceCheck::check(const std::vector<Vec3>& vertices) const {
  SurfaceReport report;
  double sixVolume = 0;
  for (size_t f = 0; f < faces_.size(); ++f) {
    const Vec3 n = faceNormal(vertices, faces_[f]);
    sixVolume += double(vertices[size_t(faces_[f][0])].dot(n));
    const float along = n.dot(referenceNormals_[f]);  // |n| cos(turn), compared without a square root
    report.flippedTriangles += along < 0 && along * along > float(kFlippedCosine * kFlippedCosine) * n.squaredNorm();
  }
  report.volumeLitres = sixVolume / 6.0 * 1e-6;  // mm^3 -> litres
  return report;
}

}  // namespace sf::grading
