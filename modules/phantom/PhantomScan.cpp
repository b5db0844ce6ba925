#include "phantom/PhantomScan.h"
#include "core/Error.h"
#include "phantom/PhantomBody.h"
#include <algorithm>
#include <cmath>
#include <random>

namespace sf {
namespace {
constexpr double kPi = 3.14159265358979323846;

// Portable draws (std distributions differ between standard libraries).
class Draw {
public:
  explicit Draw(uint64_t seed) : engine_(seed) {}
  double uniform() { return double(engine_() >> 11) / double(1ull << 53); }
  double gaussian() {
    const double u = std::max(uniform(), 1e-300), v = uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * kPi * v);
  }

private:
  std::mt19937_64 engine_;
};

Mat4d bodyToScanMatrix(const ScanOptions& o) {
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(o.yawDeg * kPi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix3d up = Eigen::Matrix3d::Identity();
  if (o.yUp) up << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // body +Z -> scan +Y, body -Y -> scan +Z
  Mat4d m = Mat4d::Identity();
  m.topLeftCorner<3, 3>() = up * yaw;
  m.topRightCorner<3, 1>() = o.translation;
  return m;
}

struct Occluder {
  Vec3d leftArmpit, rightArmpit, crotch;
  double stature;
  // Simple scanner visibility rules, by where the point is and where it faces.
  bool hides(const Vec3d& p, const Vec3d& n, uint8_t part) const {
    // Facing the floor (soles, under the breasts); scanners still catch the rim of the sole.
    const bool foot = part == uint8_t(Part::LeftLeg) || part == uint8_t(Part::RightLeg);
    if (n.z() < (foot ? -0.93 : -0.8)) return true;
    if (part == uint8_t(Part::Head) && n.z() < -0.6) return true;  // under the chin
    if (p.z() > stature - 0.005 * stature && n.z() > 0.97) return true;  // crown of the head
    const double vault = 0.03 * stature;  // deep in the armpit / crotch only sideways-facing skin
    for (const Vec3d* apex : {&leftArmpit, &rightArmpit, &crotch})
      if ((p - *apex).norm() < vault && std::fabs(n.y()) < 0.6) return true;
    return false;
  }
};

struct FaceSampler {
  std::vector<double> cumulativeArea;
  std::vector<Vec3d> normals;

  explicit FaceSampler(const PhantomMesh& m) {
    double total = 0;
    for (const Triangle& f : m.faces) {
      const Vec3d a = m.vertices[size_t(f[0])].cast<double>();
      const Vec3d n = (m.vertices[size_t(f[1])].cast<double>() - a)
                          .cross(m.vertices[size_t(f[2])].cast<double>() - a);
      total += 0.5 * n.norm();
      cumulativeArea.push_back(total);
      normals.push_back(n.norm() > 0 ? Vec3d(n.normalized()) : Vec3d::UnitZ());
    }
  }
  size_t pick(double u) const {
    const double target = u * cumulativeArea.back();
    return std::min(cumulativeArea.size() - 1,
                    size_t(std::upper_bound(cumulativeArea.begin(), cumulativeArea.end(), target) -
                           cumulativeArea.begin()));
  }
};

Vec3d pointOnFace(const PhantomMesh& m, const Triangle& f, Draw& draw) {
  double s = draw.uniform(), t = draw.uniform();
  if (s + t > 1) s = 1 - s, t = 1 - t;
  const Vec3d a = m.vertices[size_t(f[0])].cast<double>();
  return a + s * (m.vertices[size_t(f[1])].cast<double>() - a) +
         t * (m.vertices[size_t(f[2])].cast<double>() - a);
}

Landmark toScan(Landmark l, const Mat4d& m) {
  l.position = (m.topLeftCorner<3, 3>() * l.position.cast<double>() + m.topRightCorner<3, 1>())
                   .cast<float>();
  return l;
}
}  // namespace

PhantomScan makePhantomScan(const PhantomSizes& sizes, const ScanOptions& o) {
  return makePhantomScan(PhantomBody(sizes, o.shape), o);
}

PhantomScan makePhantomScan(const PhantomBody& body, const ScanOptions& o) {
  if (o.points < 1000 || o.points > 5000000)
    throwBadUsage("phantom scan points must be 1000..5000000, got " + std::to_string(o.points));
  if (!(o.noiseSigma >= 0 && o.noiseSigma <= 20))
    throwBadUsage("phantom scan noise sigma must be 0..20 mm");
  const PhantomMesh& mesh = body.mesh();
  const Landmarks& lm = body.landmarks();
  const Occluder occluder{lm.leftArmpit.position.cast<double>(), lm.rightArmpit.position.cast<double>(),
                          lm.crotch.position.cast<double>(), body.measuredSizes().stature};
  const FaceSampler sampler(mesh);
  const Mat4d bodyToScanMm = bodyToScanMatrix(o);
  const double unit = o.metres ? 0.001 : 1.0;

  PhantomScan scan;
  PhantomTruth& truth = scan.truth;
  truth.bodyPoints.reserve(size_t(o.points));
  truth.labels.labels.reserve(size_t(o.points));
  Draw draw(o.seed);
  const size_t maxAttempts = size_t(o.points) * 20;
  for (size_t attempt = 0; attempt < maxAttempts && truth.bodyPoints.size() < size_t(o.points);
       ++attempt) {
    const size_t f = sampler.pick(draw.uniform());
    const Vec3d p = pointOnFace(mesh, mesh.faces[f], draw);
    if (body.isHidden(p, f)) continue;
    const uint8_t part = body.partOfFace(f);
    if (o.occlusion && occluder.hides(p, sampler.normals[f], part)) continue;
    const Vec3d noise(draw.gaussian(), draw.gaussian(), draw.gaussian());
    truth.bodyPoints.push_back((p + o.noiseSigma * noise).cast<float>());
    truth.labels.labels.push_back(part);
  }
  if (truth.bodyPoints.size() < size_t(o.points))
    throw Error(ErrorKind::Internal, "phantom scan: too few visible samples");

  const Eigen::Matrix3d r = bodyToScanMm.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = bodyToScanMm.topRightCorner<3, 1>();
  scan.cloud.points.reserve(truth.bodyPoints.size());
  for (const Vec3& p : truth.bodyPoints)
    scan.cloud.points.push_back((unit * (r * p.cast<double>() + t)).cast<float>());
  scan.cloud.sourcePath = "phantom";
  scan.cloud.sourceUnits = o.metres ? Units::Metres : Units::Millimetres;

  truth.requested = body.requested();
  truth.measured = body.measuredSizes();
  truth.measurements = body.measurements();
  truth.landmarksBody = lm;
  truth.bodyToScan = bodyToScanMm;
  truth.bodyToScan.topRows<3>() *= unit;
  truth.landmarksScan = lm;
  for (Landmark* l : {&truth.landmarksScan.leftArmpit, &truth.landmarksScan.rightArmpit,
                      &truth.landmarksScan.crotch, &truth.landmarksScan.neck})
    *l = toScan(*l, truth.bodyToScan);
  truth.frame.scanToBody = bodyToScanMm.inverse();
  truth.frame.unitScale = o.metres ? 1000.0 : 1.0;
  truth.frame.stature = truth.measured.stature;
  truth.mesh = mesh;
  return scan;
}

}  // namespace sf
