#include "shapefactor/SizeCalibration.h"
#include "core/Error.h"
#include <Eigen/Dense>
#include <cmath>

namespace sf::shapefactor {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd vec(const std::vector<double>& v) { return Eigen::Map<const VectorXd>(v.data(), long(v.size())); }

// Row-major m x m (or stacked) arrays as Eigen matrices.
MatrixXd matrix(const double* data, long rows, long cols) {
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(data, rows, cols);
}

// [1, d_a, d_a d_b (a <= b)]: the quadratic's features.
VectorXd features(const VectorXd& d) {
  const long m = d.size();
  VectorXd f(1 + m + m * (m + 1) / 2);
  long i = 0;
  f(i++) = 1.0;
  for (long a = 0; a < m; ++a) f(i++) = d(a);
  for (long a = 0; a < m; ++a)
    for (long b = a; b < m; ++b) f(i++) = d(a) * d(b);
  return f;
}

double radicalInverse(size_t index, size_t base) {
  double result = 0, fraction = 1.0 / double(base);
  for (; index > 0; index /= base, fraction /= double(base)) result += double(index % base) * fraction;
  return result;
}

}  // namespace

std::vector<double> SizeCalibration::achieved(const std::vector<double>& inputs,
                                              const std::vector<double>& gRef) const {
  const long m = long(sizeCount());
  const VectorXd du = vec(inputs) - vec(gRef);
  const VectorXd d = matrix(inverseJ.data(), m, m) * du;
  std::vector<double> out(static_cast<size_t>(m));
  for (long k = 0; k < m; ++k)
    out[size_t(k)] = inputs[size_t(k)] + offset[size_t(k)] + d.dot(matrix(&quadratic[size_t(k * m * m)], m, m) * d);
  return out;
}

std::vector<double> SizeCalibration::inputsFor(const std::vector<double>& target,
                                               const std::vector<double>& gRef) const {
  if (empty()) return target;
  const long m = long(sizeCount());
  const MatrixXd inverse = matrix(inverseJ.data(), m, m);
  VectorXd u = vec(target) - vec(offset);
  for (int iteration = 0; iteration < 20; ++iteration) {
    std::vector<double> uv(u.data(), u.data() + m);
    const VectorXd residual = vec(achieved(uv, gRef)) - vec(target);
    if (residual.cwiseAbs().maxCoeff() < 1e-6) return uv;
    const VectorXd d = inverse * (u - vec(gRef));
    MatrixXd jacobian = MatrixXd::Identity(m, m);
    for (long k = 0; k < m; ++k) {
      const MatrixXd q = matrix(&quadratic[size_t(k * m * m)], m, m);
      jacobian.row(k) += ((q + q.transpose()) * d).transpose() * inverse;
    }
    u -= jacobian.partialPivLu().solve(residual);
    if (!u.allFinite()) break;
  }
  return target;  // no solution near the request: the linear model's inputs
}

SizeCalibration fitSizeCalibration(const std::vector<std::vector<double>>& raw,
                                   const std::vector<std::vector<double>>& measured,
                                   std::vector<double>& jacobian) {
  if (raw.empty() || raw.size() != measured.size()) throw Error(ErrorKind::Internal, "calibration samples");
  const long m = long(raw.front().size()), p = 1 + m + m * (m + 1) / 2, n = long(raw.size());
  if (n < p) throw Error(ErrorKind::Internal, "too few calibration samples");
  MatrixXd x(n, p), y(n, m);
  for (long s = 0; s < n; ++s) {
    x.row(s) = features(vec(raw[size_t(s)])).transpose();
    y.row(s) = vec(measured[size_t(s)]).transpose();
  }
  const MatrixXd coefficients = x.colPivHouseholderQr().solve(y);  // p x m
  const MatrixXd j = coefficients.middleRows(1, m).transpose();    // d(measured k)/d(raw a)
  const Eigen::FullPivLU<MatrixXd> lu(j);
  if (!lu.isInvertible()) throwBadInput("", "the sizes do not change independently on the morphs");
  SizeCalibration c;
  c.offset.resize(size_t(m));
  c.quadratic.assign(size_t(m * m * m), 0.0);
  for (long k = 0; k < m; ++k) {
    c.offset[size_t(k)] = coefficients(0, k);
    long i = 1 + m;
    for (long a = 0; a < m; ++a)
      for (long b = a; b < m; ++b, ++i) {
        // d_a d_b (a < b) splits evenly over Q_ab and Q_ba.
        const double value = a == b ? coefficients(i, k) : 0.5 * coefficients(i, k);
        c.quadratic[size_t(k * m * m + a * m + b)] = value;
        c.quadratic[size_t(k * m * m + b * m + a)] = value;
      }
  }
  const MatrixXd inverse = lu.inverse();
  jacobian.resize(size_t(m * m));
  c.inverseJ.resize(size_t(m * m));
  for (long a = 0; a < m; ++a)
    for (long b = 0; b < m; ++b) {
      jacobian[size_t(a * m + b)] = j(a, b);
      c.inverseJ[size_t(a * m + b)] = inverse(a, b);
    }
  return c;
}

std::vector<std::vector<double>> calibrationDesign(size_t m, size_t count) {
  static const size_t kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  if (m > std::size(kPrimes)) throw Error(ErrorKind::Internal, "calibration of more than 16 sizes");
  std::vector<std::vector<double>> design(count, std::vector<double>(m));
  for (size_t s = 0; s < count; ++s)
    for (size_t k = 0; k < m; ++k) design[s][k] = 2.0 * radicalInverse(s + 1, kPrimes[k]) - 1.0;
  return design;
}

}  // namespace sf::shapefactor
