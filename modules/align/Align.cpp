#include "align/Align.h"
#include "core/Error.h"
#include "core/LowestValues.h"
#include "core/ParallelFor.h"
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace sf {
namespace {

struct PrincipalAxes {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;        // columns: smallest, middle, largest spread
  Eigen::Vector3d spreads;     // standard deviations, ascending
};

PrincipalAxes principalAxes(const std::vector<Vec3>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Vec3& p : pts) mean += p.cast<double>();
  mean /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov.noalias() += d * d.transpose();
  }
  cov /= double(pts.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return {mean, eig.eigenvectors(), eig.eigenvalues().cwiseMax(0.0).cwiseSqrt()};
}

Eigen::Vector3d snapToScannerAxis(const Eigen::Vector3d& up, double maxDeg) {
  int axis = 0;
  up.cwiseAbs().maxCoeff(&axis);
  const double angle = std::acos(std::min(1.0, std::abs(up[axis]))) * 180.0 / M_PI;
  if (angle > maxDeg) return up;
  Eigen::Vector3d snapped = Eigen::Vector3d::Zero();
  snapped[axis] = up[axis] > 0 ? 1.0 : -1.0;
  return snapped;
}

// Extents along `width` of the points with heights in [lo1, hi1] and in
// [lo2, hi2] (the head's band and the feet's), in one pass.
std::pair<double, double> bandWidths(const std::vector<Vec3>& pts, const Eigen::Vector3d& up,
                                     const Eigen::Vector3d& width, double lo1, double hi1, double lo2,
                                     double hi2) {
  double min1 = 1e30, max1 = -1e30, min2 = 1e30, max2 = -1e30;
  for (const Vec3& p : pts) {
    const double h = up.dot(p.cast<double>());
    const bool in1 = !(h < lo1 || h > hi1), in2 = !(h < lo2 || h > hi2);  // (a NaN in both, as before)
    if (!in1 && !in2) continue;
    const double w = width.dot(p.cast<double>());
    if (in1) min1 = std::min(min1, w), max1 = std::max(max1, w);
    if (in2) min2 = std::min(min2, w), max2 = std::max(max2, w);
  }
  return {max1 > min1 ? max1 - min1 : 0.0, max2 > min2 ? max2 - min2 : 0.0};
}

std::pair<double, double> heightRange(const std::vector<Vec3>& pts, const Eigen::Vector3d& up) {
  double lo = 1e30, hi = -1e30;
  for (const Vec3& p : pts) {
    const double h = up.dot(p.cast<double>());
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  return {lo, hi};
}

// Mean depth coordinates of the points with heights in [lo1, hi1] and in
// [lo2, hi2], in one pass (each sum in the points' order).
std::pair<double, double> meanDepths(const std::vector<Vec3>& pts, const Eigen::Vector3d& up,
                                     const Eigen::Vector3d& depth, double lo1, double hi1, double lo2,
                                     double hi2) {
  double sum1 = 0, sum2 = 0;
  size_t n1 = 0, n2 = 0;
  for (const Vec3& p : pts) {
    const double h = up.dot(p.cast<double>());
    const bool in1 = !(h < lo1 || h > hi1), in2 = !(h < lo2 || h > hi2);  // (a NaN in both, as before)
    if (!in1 && !in2) continue;
    const double d = depth.dot(p.cast<double>());
    if (in1) sum1 += d, ++n1;
    if (in2) sum2 += d, ++n2;
  }
  return {n1 ? sum1 / double(n1) : 0.0, n2 ? sum2 / double(n2) : 0.0};
}

// Height of the head top: the apex of a paraboloid fitted to the top band,
// because scanners miss the crown (its normal faces away from every camera).
double headTop(const std::vector<Vec3>& body, double bandMm) {
  float top = -1e30f;
  for (const Vec3& p : body) top = std::max(top, p.z());
  Eigen::MatrixXd a;
  std::vector<Eigen::Matrix<double, 6, 1>> rows;
  std::vector<double> z;
  for (const Vec3& p : body) {
    if (p.z() < top - bandMm) continue;
    Eigen::Matrix<double, 6, 1> r;
    r << double(p.x()) * p.x(), double(p.y()) * p.y(), double(p.x()) * p.y(), p.x(), p.y(), 1.0;
    rows.push_back(r);
    z.push_back(p.z());
  }
  if (rows.size() < 30) return top;
  a.resize(Eigen::Index(rows.size()), 6);
  Eigen::VectorXd b(Eigen::Index(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    a.row(Eigen::Index(i)) = rows[i].transpose();
    b[Eigen::Index(i)] = z[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  Eigen::Matrix2d m;
  m << 2 * c[0], c[2], c[2], 2 * c[1];
  if (m.determinant() <= 0 || m(0, 0) >= 0) return top;  // not a cap opening downwards
  const Eigen::Vector2d xy = m.ldlt().solve(-c.segment<2>(3));
  const double apex = c[5] + 0.5 * c.segment<2>(3).dot(xy);
  // Trust the fit only as a small correction of the highest point.
  return std::clamp(apex, double(top), double(top) + 6.0);
}

// The mean of the count lowest heights, summed from the lowest up: they are
// kept in a max-heap (what partial_sort of a copy of all heights gave).
double floorHeight(const std::vector<Vec3>& body, int count) {
  const size_t k = std::min<size_t>(std::max(count, 1), body.size());
  LowestValues<float> lowest(k);
  for (const Vec3& p : body) {
    const float h = p.z();
    if (std::isnan(h)) {  // no order: as partial_sort leaves it
      std::vector<float> heights(body.size());
      for (size_t i = 0; i < body.size(); ++i) heights[i] = body[i].z();
      std::partial_sort(heights.begin(), heights.begin() + long(k), heights.end());
      double sum = 0;
      for (size_t i = 0; i < k; ++i) sum += heights[i];
      return sum / double(k);
    }
    lowest.offer(h);
  }
  double sum = 0;
  for (float h : lowest.ascending()) sum += h;
  return sum / double(k);
}

}  // namespace

std::vector<Vec3> toBodyFrame(const BodyFrame& frame, const std::vector<Vec3>& scanMm) {
  const Eigen::Matrix3f r = frame.scanToBody.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = frame.scanToBody.topRightCorner<3, 1>().cast<float>();
  std::vector<Vec3> out(scanMm.size());
  parallelRanges(scanMm.size(), 8, [&](size_t, size_t first, size_t last) {  // each point on its own
    for (size_t i = first; i < last; ++i) out[i] = r * scanMm[i] + t;
  });
  return out;
}

BodyFrame alignBody(const std::vector<Vec3>& pts, const AlignOptions& opt) {
  if (pts.size() < 300)
    throwBadInput({}, "only " + std::to_string(pts.size()) + " points: too few for a body scan");
  const PrincipalAxes pca = principalAxes(pts);
  const Eigen::Vector3d s = pca.spreads;
  // A standing body is long and flat: height spread well above width, width above depth.
  if (s[2] < 1.6 * s[1] || s[1] < 1.25 * s[0])
    throwBadInput({}, "the cloud is not shaped like a standing human (spreads " +
                          std::to_string(int(s[0])) + ", " + std::to_string(int(s[1])) + ", " +
                          std::to_string(int(s[2])) + " mm)",
                  "expected one elongated axis (height) and a thin one (depth)");

  if (s[0] < 15.0)
    throwBadInput({}, "the cloud is flat (depth spread " + std::to_string(int(s[0])) +
                          " mm): a plane or a single view, not a body scan");
  Eigen::Vector3d up = opt.floor ? opt.floor->normal.normalized()
                                 : snapToScannerAxis(pca.axes.col(2), opt.snapToAxisDeg);
  Eigen::Vector3d depth = pca.axes.col(0);
  depth = (depth - up * up.dot(depth)).normalized();
  Eigen::Vector3d width = up.cross(depth);

  auto [lo, hi] = heightRange(pts, up);
  const double height = hi - lo;
  if (height < 900 || height > 2400)
    throwBadInput({}, "the cloud is " + std::to_string(int(height)) +
                          " mm tall: not a standing adult (900-2400 mm)",
                  "check the units (--units mm|m)");
  // The head (top) is much narrower than the two feet apart (bottom).
  const double band = 0.08 * height;
  bool flip = false;
  if (!opt.floor) {
    const auto [head, feet] = bandWidths(pts, up, width, hi - band, hi, lo, lo + band);
    if (head > feet) flip = true;
  }
  if (flip) {
    up = -up;
    width = -width;
    std::swap(lo, hi);
    lo = -lo;
    hi = -hi;
  }
  // The toes point forward: the foot slab's centroid lies in front of the shins'.
  const auto [feet, shins] = meanDepths(pts, up, depth, lo, lo + opt.footSlabMm, lo + 0.09 * height, lo + 0.2 * height);
  const Eigen::Vector3d front = feet < shins ? Eigen::Vector3d(-depth) : depth;
  // Body frame: Z = up, Y = backwards (subject faces -Y), X = Y x Z = subject's left.
  const Eigen::Vector3d yAxis = -front;
  const Eigen::Vector3d xAxis = yAxis.cross(up);
  Eigen::Matrix3d r;
  r.row(0) = xAxis.transpose();
  r.row(1) = yAxis.transpose();
  r.row(2) = up.transpose();

  BodyFrame frame;
  frame.scanToBody.setIdentity();
  frame.scanToBody.topLeftCorner<3, 3>() = r;
  frame.scanToBody.topRightCorner<3, 1>() = -r * pca.centre;
  std::vector<Vec3> body = toBodyFrame(frame, pts);
  const double floor = opt.floor ? opt.floor->offset / opt.floor->normal.norm() - up.dot(pca.centre)
                                 : floorHeight(body, opt.floorPoints);
  frame.scanToBody(2, 3) -= floor;
  for (Vec3& p : body) p.z() -= float(floor);
  frame.stature = headTop(body, opt.headCapMm);
  return frame;
}

}  // namespace sf
