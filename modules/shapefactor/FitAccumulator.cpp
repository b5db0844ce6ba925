#include "shapefactor/FitAccumulator.h"
#include "core/Error.h"
#include "shapefactor/PopulationBody.h"
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>
#include <unordered_set>

namespace sf::shapefactor {
namespace {

// Bounded sizes (at most 16 sizes) keep the per-point algebra off the heap.
using SizeMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 16, 16>;
using SizeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 16, 1>;
using PointFactors = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 16>;

// The model's sizes measured on a body given as fit points (vertices, landmarks, levels).
Eigen::VectorXd measuredSizes(const ModelData& d, const std::vector<Vec3>& vertices, const Landmarks& landmarks,
                              const GirthLevels& levels, const MeasureOptions& options, const char* what) {
  const Measurements measured = measureAtLevels(vertices, d.layout, landmarks, levels, options, d.sizes);
  Eigen::VectorXd out(long(d.sizes.size()));
  for (size_t k = 0; k < d.sizes.size(); ++k) {
    const auto v = measured.get(d.sizes[k]);
    if (!v) throwBadInput("", "size " + d.sizes[k] + " cannot be measured on " + what);
    out(long(k)) = *v;
  }
  return out;
}

// g_ref from the reference body itself; every size must be measurable on it.
void measureReferenceSizes(ModelData& d, const MeasureOptions& options) {
  const size_t nv = d.layout.vertices.size();
  const Eigen::VectorXd g = measuredSizes(d, d.layout.vertices, landmarksFromPoints(d.referencePoints, nv),
                                          levelsFromPoints(d.referencePoints, nv), options, "the reference body");
  d.gRef.assign(g.data(), g.data() + g.size());
}

// Samples morphs of the raw model over the population's size range (a Halton
// design in its principal size directions, +-kCalibrationSpread standard
// deviations, kCalibrationSamplesPerTerm samples per term of the quadratic),
// fits the quadratic SizeCalibration to what they measure, and folds its
// linear part into the factors: R <- R J^-1.
// Why 2 sd and 4 per term (docs/model-file.md has the comparison): requests
// inside the population's min..max reach 3.6 sd along a principal direction
// (90 % within 2.4 sd);
// with the earlier +-1.5 sd and 2 per term 60 % of the ANSUR II women inside
// the range were extrapolations of the quadratic, and 41 of 1,291 missed their
// bust by 2-3.6 mm open loop (none with this design). Wider (3 sd) or denser
// designs fit the middle worse: the quadratic cannot follow the measurement
// everywhere.
constexpr double kCalibrationSpread = 2.0;
constexpr size_t kCalibrationSamplesPerTerm = 4;

void calibrateSizes(ModelData& d, const MeasureOptions& options) {
  const size_t m = d.sizes.size();
  const long sizes = long(m);
  const Eigen::Map<const Eigen::MatrixXd> cov(d.population.covariance.data(), sizes, sizes);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> principal(cov);
  Eigen::MatrixXd spread(sizes, sizes);
  for (long j = 0; j < sizes; ++j)
    spread.col(j) =
        kCalibrationSpread * principal.eigenvectors().col(j) * std::sqrt(std::max(principal.eigenvalues()(j), 1e-6));
  const size_t features = 1 + m + m * (m + 1) / 2;
  const auto design = calibrationDesign(m, kCalibrationSamplesPerTerm * features);
  std::vector<std::vector<double>> raw(design.size()), measured(design.size());
  const Model model{ModelData(d)};
  const Eigen::Map<const Eigen::VectorXd> gRef(d.gRef.data(), sizes);
  // Two threads (the machine's cores): each sample is one morph and one measurement.
  auto sampleRange = [&](size_t first, size_t step) {
    MorphedBody body;
    for (size_t s = first; s < design.size(); s += step) {
      const Eigen::VectorXd delta = spread * Eigen::Map<const Eigen::VectorXd>(design[s].data(), sizes);
      const Eigen::VectorXd g = gRef + delta;
      model.morphInto(std::vector<double>(g.data(), g.data() + sizes), body);
      const Eigen::VectorXd change =
          measuredSizes(d, body.vertices, body.landmarks, body.levels, options, "a morph") - gRef;
      raw[s].assign(delta.data(), delta.data() + sizes);
      measured[s].assign(change.data(), change.data() + sizes);
    }
  };
  std::exception_ptr failure;
  std::thread helper([&] {
    try {
      sampleRange(1, 2);
    } catch (...) {
      failure = std::current_exception();
    }
  });
  try {
    sampleRange(0, 2);
  } catch (...) {
    helper.join();
    throw;
  }
  helper.join();
  if (failure) std::rethrow_exception(failure);

  d.calibration = fitSizeCalibration(raw, measured, d.sizeJacobian);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> inverse(
      d.calibration.inverseJ.data(), sizes, sizes);
  Eigen::MatrixXd r(3, sizes);
  for (size_t p = 0; p < d.referencePoints.size(); ++p) {
    float* f = &d.factors[p * 3 * m];
    for (long a = 0; a < 3; ++a)
      for (long k = 0; k < sizes; ++k) r(a, k) = f[size_t(a) * m + size_t(k)];
    r = r * inverse;
    for (long a = 0; a < 3; ++a)
      for (long k = 0; k < sizes; ++k) f[size_t(a) * m + size_t(k)] = float(r(a, k));
  }
}

}  // namespace

FitAccumulator::FitAccumulator(std::vector<std::string> sizes, BodyMesh layout,
                               std::string referenceName)
    : sizes_(std::move(sizes)), layout_(std::move(layout)), referenceName_(std::move(referenceName)),
      m_(sizes_.size()), points_(layout_.vertices.size() + kExtraPointCount) {
  if (m_ == 0) throwBadUsage("the fit needs at least one size");
  if (m_ > 16) throwBadUsage("the fit takes at most 16 sizes");
  sumG_.assign(m_, 0.0);
  sumGG_.assign(m_ * m_, 0.0);
  sumV_.assign(3 * points_, 0.0);
  sumVG_.assign(3 * m_ * points_, 0.0);
  sumVV_.assign(points_, 0.0);
  minG_.assign(m_, std::numeric_limits<double>::infinity());
  maxG_.assign(m_, -std::numeric_limits<double>::infinity());
}

void FitAccumulator::check(const std::string& name, const std::vector<Vec3>& points,
                           const std::vector<double>& g) const {
  if (points.size() != points_)
    throwBadInput(name, "the body has " + std::to_string(points.size()) +
                            " points, the population " + std::to_string(points_),
                  "all bodies must come from the same mesh layout");
  if (g.size() != m_) throwBadInput(name, "wrong number of sizes");
  for (size_t k = 0; k < m_; ++k)
    if (!std::isfinite(g[k])) throwBadInput(name, "size " + sizes_[k] + " is not a number");
}

void FitAccumulator::add(const std::string& name, const std::vector<Vec3>& points,
                         const std::vector<double>& g) {
  check(name, points, g);
  if (!shifted_) {
    shiftG_ = g;
    shiftV_ = points;
    shifted_ = true;
  }
  accumulate(points, g, 1.0);
  ++n_;
  members_.push_back(name);
  for (size_t k = 0; k < m_; ++k) {
    minG_[k] = std::min(minG_[k], g[k]);
    maxG_[k] = std::max(maxG_[k], g[k]);
  }
  if (name == referenceName_) {
    referencePoints_ = points;
    referenceG_ = g;
  }
}

void FitAccumulator::remove(const std::string& name, const std::vector<Vec3>& points,
                            const std::vector<double>& g) {
  check(name, points, g);
  const auto it = std::find(members_.begin(), members_.end(), name);
  if (it == members_.end()) throw Error(ErrorKind::Internal, "removing a body never added", name);
  accumulate(points, g, -1.0);
  --n_;
  members_.erase(it);
  if (name == referenceName_) referencePoints_.clear();
}

void FitAccumulator::accumulate(const std::vector<Vec3>& points, const std::vector<double>& g,
                                double sign) {
  double dg[16];
  for (size_t k = 0; k < m_; ++k) dg[k] = g[k] - shiftG_[k];
  for (size_t a = 0; a < m_; ++a) {
    sumG_[a] += sign * dg[a];
    for (size_t b = 0; b < m_; ++b) sumGG_[a * m_ + b] += sign * dg[a] * dg[b];
  }
  for (size_t p = 0; p < points_; ++p) {
    const Vec3 d = points[p] - shiftV_[p];
    const double dv[3] = {double(d.x()), double(d.y()), double(d.z())};
    double* vg = &sumVG_[p * 3 * m_];
    for (int axis = 0; axis < 3; ++axis) {
      const double s = sign * dv[axis];
      sumV_[p * 3 + size_t(axis)] += s;
      for (size_t k = 0; k < m_; ++k) vg[size_t(axis) * m_ + k] += s * dg[k];
    }
    sumVV_[p] += sign * (dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
  }
}

void FitAccumulator::merge(const FitAccumulator& other, const std::string& otherName) {
  if (other.sizes_ != sizes_)
    throwBadInput(otherName, "its bodies were fitted for other sizes",
                  "every part of a split fit needs the same --sizes in the same order");
  if (!other.layout_.sameTopology(layout_))
    throwBadInput(otherName, "its bodies have another mesh topology",
                  "all bodies of a fit must come from the same mesh layout");
  if (other.referenceName_ != referenceName_)
    throwBadInput(otherName, "its reference is '" + other.referenceName_ + "', not '" + referenceName_ + "'",
                  "every part of a split fit needs the same --reference");
  const std::unordered_set<std::string> known(members_.begin(), members_.end());
  for (const std::string& name : other.members_)
    if (known.count(name))
      throwBadInput(otherName, "body " + name + " is already in the fit",
                    "each body must be in exactly one part of a split fit");
  if (other.n_ == 0) return;
  if (!shifted_) {
    shiftG_ = other.shiftG_;
    shiftV_ = other.shiftV_;
    shifted_ = true;
  }
  rebaseAndAdd(other);
  n_ += other.n_;
  members_.insert(members_.end(), other.members_.begin(), other.members_.end());
  for (size_t k = 0; k < m_; ++k) {
    minG_[k] = std::min(minG_[k], other.minG_[k]);
    maxG_[k] = std::max(maxG_[k], other.maxG_[k]);
  }
  if (other.hasReferenceBody()) {
    referencePoints_ = other.referencePoints_;
    referenceG_ = other.referenceG_;
  }
}

// A body x enters `other` as x - s_o and this accumulator as x - s, which is
// (x - s_o) + delta with delta = s_o - s; the sums of products expand into
// other's sums plus delta terms, so no body is needed again.
void FitAccumulator::rebaseAndAdd(const FitAccumulator& other) {
  const double n = other.n_;
  double dg[16];
  for (size_t k = 0; k < m_; ++k) dg[k] = other.shiftG_[k] - shiftG_[k];
  for (size_t a = 0; a < m_; ++a) {
    const double ga = other.sumG_[a];
    sumG_[a] += ga + n * dg[a];
    for (size_t b = 0; b < m_; ++b)
      sumGG_[a * m_ + b] += other.sumGG_[a * m_ + b] + dg[a] * other.sumG_[b] + ga * dg[b] + n * dg[a] * dg[b];
  }
  for (size_t p = 0; p < points_; ++p) {
    const double* v = &other.sumV_[3 * p];
    const double* vgOther = &other.sumVG_[p * 3 * m_];
    double* vg = &sumVG_[p * 3 * m_];
    double dv[3], cross = 0, square = 0;
    for (int axis = 0; axis < 3; ++axis) {
      dv[axis] = double(other.shiftV_[p][axis]) - double(shiftV_[p][axis]);
      cross += dv[axis] * v[axis];
      square += dv[axis] * dv[axis];
    }
    for (size_t axis = 0; axis < 3; ++axis) {
      for (size_t k = 0; k < m_; ++k)
        vg[axis * m_ + k] += vgOther[axis * m_ + k] + dv[axis] * other.sumG_[k] + v[axis] * dg[k] +
                             n * dv[axis] * dg[k];
      sumV_[3 * p + axis] += v[axis] + n * dv[axis];
    }
    sumVV_[p] += other.sumVV_[p] + 2.0 * cross + n * square;
  }
}

Model FitAccumulator::solve(const FitOptions& options) const {
  const long m = long(m_);
  if (n_ < int(m_) + 2)
    throwBadInput("", "the fit needs at least " + std::to_string(m_ + 2) + " bodies for " +
                          std::to_string(m_) + " sizes, got " + std::to_string(n_));
  const bool meanReference = options.reference == "mean";
  if (!meanReference && (options.reference != referenceName_ || referencePoints_.empty()))
    throwBadUsage("the reference body '" + options.reference + "' is not in the population");
  if (options.ridge < 0) throwBadUsage("the ridge parameter must be >= 0");

  const double n = n_;
  SizeVector gMean(m);  // shifted
  SizeMatrix cgg(m, m);
  for (long a = 0; a < m; ++a) gMean(a) = sumG_[size_t(a)] / n;
  for (long a = 0; a < m; ++a)
    for (long b = 0; b < m; ++b) cgg(a, b) = sumGG_[size_t(a * m + b)] / n - gMean(a) * gMean(b);
  for (long k = 0; k < m; ++k)
    if (!(cgg(k, k) > 1e-9))
      throwBadInput("", "size " + sizes_[size_t(k)] + " does not vary in the population");

  // The map from size covariance to factors: joint (C_gg + ridge I)^-1, paper 1/var per size.
  SizeMatrix solver = SizeMatrix::Zero(m, m);
  if (options.mode == FitMode::Joint)
    solver = (cgg + options.ridge * SizeMatrix::Identity(m, m)).inverse();
  else
    for (long k = 0; k < m; ++k) solver(k, k) = 1.0 / cgg(k, k);

  ModelData d;
  d.mode = options.mode;
  d.sizes = sizes_;
  d.reference = options.reference;
  d.ridge = options.ridge;
  d.density = options.measure.density;
  d.bustRingDeficit = options.measure.bustRingDeficit;
  d.members = members_;
  d.layout = layout_;
  d.population.count = n_;
  for (long k = 0; k < m; ++k) {
    d.population.mean.push_back(gMean(k) + shiftG_[size_t(k)]);
    d.population.min.push_back(minG_[size_t(k)]);
    d.population.max.push_back(maxG_[size_t(k)]);
  }
  d.population.covariance.assign(cgg.data(), cgg.data() + m * m);
  d.gRef = meanReference ? d.population.mean : referenceG_;
  SizeVector gRefShifted(m);
  for (long k = 0; k < m; ++k) gRefShifted(k) = d.gRef[size_t(k)] - shiftG_[size_t(k)];

  d.referencePoints.resize(points_);
  d.factors.resize(points_ * 3 * m_);
  d.r2PerSize.resize(points_ * m_);
  d.r2Fit.resize(points_);
  d.residualRms.resize(points_);
  PointFactors cvg(3, m), r(3, m);
  for (size_t p = 0; p < points_; ++p) {
    const Eigen::Vector3d vMean(sumV_[3 * p] / n, sumV_[3 * p + 1] / n, sumV_[3 * p + 2] / n);
    for (int axis = 0; axis < 3; ++axis)
      for (long k = 0; k < m; ++k)
        cvg(axis, k) = sumVG_[p * 3 * m_ + size_t(axis) * m_ + size_t(k)] / n - vMean(axis) * gMean(k);
    const double svv = std::max(0.0, sumVV_[p] / n - vMean.squaredNorm());
    r = cvg * solver;
    const Eigen::Vector3d vRef =
        meanReference ? vMean : (referencePoints_[p] - shiftV_[p]).cast<double>();
    // Mean squared distance of the bodies to the model's prediction, from the moments.
    const Eigen::Vector3d offset = (vMean - vRef) - r * (gMean - gRefShifted);
    const double sse = svv - 2.0 * (r.transpose() * cvg).trace() + (r * cgg * r.transpose()).trace() +
                       offset.squaredNorm();
    d.referencePoints[p] = (vRef + shiftV_[p].cast<double>()).cast<float>();
    for (int axis = 0; axis < 3; ++axis)
      for (long k = 0; k < m; ++k) d.factors[p * 3 * m_ + size_t(axis) * m_ + size_t(k)] = float(r(axis, k));
    for (long k = 0; k < m; ++k)
      d.r2PerSize[p * m_ + size_t(k)] =
          svv > 1e-12 ? float(std::min(1.0, cvg.col(k).squaredNorm() / cgg(k, k) / svv)) : 0.f;
    d.r2Fit[p] = svv > 1e-12 ? float(1.0 - std::max(0.0, sse) / svv) : 0.f;
    d.residualRms[p] = float(std::sqrt(std::max(0.0, sse)));
  }
  for (size_t v = 0; v < layout_.vertices.size(); ++v) d.layout.vertices[v] = d.referencePoints[v];
  if (options.mode == FitMode::Joint && options.measureReference)
    measureReferenceSizes(d, options.measure);
  if (options.mode == FitMode::Joint && options.calibrateSizes) calibrateSizes(d, options.measure);
  return Model(std::move(d));
}

}  // namespace sf::shapefactor
