#include "shapefactor/Model.h"
#include "core/Error.h"
#include "shapefactor/PopulationBody.h"
#include <Eigen/Dense>
#include <algorithm>

namespace sf::shapefactor {
namespace {

void expectSize(size_t actual, size_t expected, const char* what) {
  if (actual != expected)
    throw Error(ErrorKind::BadInput, std::string("model ") + what + " has " +
                                         std::to_string(actual) + " values, expected " +
                                         std::to_string(expected));
}

}  // namespace

const char* fitModeName(FitMode mode) { return mode == FitMode::Paper ? "paper" : "joint"; }

FitMode parseFitMode(const std::string& text) {
  if (text == "paper") return FitMode::Paper;
  if (text == "joint") return FitMode::Joint;
  throwBadUsage("unknown fit mode '" + text + "'", "use paper or joint");
}

Model::Model(ModelData data) : data_(std::move(data)) {
  const size_t m = data_.sizes.size();
  if (m == 0) throw Error(ErrorKind::BadInput, "a model needs at least one size");
  const size_t points = data_.layout.vertices.size() + kExtraPointCount;
  expectSize(data_.gRef.size(), m, "g_ref");
  expectSize(data_.referencePoints.size(), points, "reference points");
  expectSize(data_.factors.size(), points * 3 * m, "factors");
  expectSize(data_.r2PerSize.size(), points * m, "r2 per size");
  expectSize(data_.r2Fit.size(), points, "r2");
  expectSize(data_.residualRms.size(), points, "residual RMS");
  expectSize(data_.layout.part.size(), data_.layout.vertices.size(), "part labels");
  expectSize(data_.population.mean.size(), m, "population mean");
  expectSize(data_.population.min.size(), m, "population min");
  expectSize(data_.population.max.size(), m, "population max");
  expectSize(data_.population.covariance.size(), m * m, "population covariance");
  if (!data_.calibration.empty()) {
    expectSize(data_.calibration.offset.size(), m, "calibration offset");
    expectSize(data_.calibration.inverseJ.size(), m * m, "calibration J^-1");
    expectSize(data_.calibration.quadratic.size(), m * m * m, "calibration quadratic");
  }
  for (const Triangle& t : data_.layout.faces)
    for (int32_t i : t)
      if (i < 0 || size_t(i) >= data_.layout.vertices.size())
        throw Error(ErrorKind::BadInput, "model face names a missing vertex");
  computeNormals();
}

int Model::sizeIndex(const std::string& name) const {
  const auto it = std::find(data_.sizes.begin(), data_.sizes.end(), name);
  return it == data_.sizes.end() ? -1 : int(it - data_.sizes.begin());
}

int Model::requireSize(const std::string& name) const {
  const int k = sizeIndex(name);
  if (k < 0) {
    std::string known;
    for (const std::string& s : data_.sizes) known += (known.empty() ? "" : ",") + s;
    throwBadUsage("the model has no size '" + name + "'", "it was fitted for " + known);
  }
  return k;
}

Landmarks Model::referenceLandmarks() const {
  return landmarksFromPoints(data_.referencePoints, vertexCount());
}

std::vector<double> Model::sizeVector(const std::map<std::string, double>& sizes) const {
  std::vector<double> g = data_.gRef;
  for (const auto& [name, value] : sizes) g[size_t(requireSize(name))] = value;
  return g;
}

std::vector<double> Model::predictedSizeVector(const std::map<std::string, double>& sizes) const {
  const size_t m = data_.sizes.size();
  std::vector<int> set, unset;
  for (size_t k = 0; k < m; ++k)
    (sizes.count(data_.sizes[k]) ? set : unset).push_back(int(k));
  std::vector<double> g = sizeVector(sizes);
  if (set.empty() || unset.empty()) return g;
  const Eigen::Map<const Eigen::MatrixXd> cov(data_.population.covariance.data(), long(m), long(m));
  Eigen::MatrixXd css(set.size(), set.size()), cus(unset.size(), set.size());
  Eigen::VectorXd ds(set.size());
  for (size_t a = 0; a < set.size(); ++a) {
    ds(long(a)) = g[size_t(set[a])] - data_.population.mean[size_t(set[a])];
    for (size_t b = 0; b < set.size(); ++b) css(long(a), long(b)) = cov(set[a], set[b]);
    for (size_t u = 0; u < unset.size(); ++u) cus(long(u), long(a)) = cov(unset[u], set[a]);
  }
  const Eigen::VectorXd du = cus * css.completeOrthogonalDecomposition().solve(ds);
  for (size_t u = 0; u < unset.size(); ++u)
    g[size_t(unset[u])] = data_.population.mean[size_t(unset[u])] + du(long(u));
  return g;
}

std::vector<double> Model::inputsFor(const std::vector<double>& sizes) const {
  return data_.calibration.inputsFor(sizes, data_.gRef);
}

MorphedBody Model::morph(const std::map<std::string, double>& sizes) const {
  MorphedBody body;
  morphInto(inputsFor(sizeVector(sizes)), body);
  return body;
}

void Model::morphInto(const std::vector<double>& g, MorphedBody& body) const {
  const size_t m = data_.sizes.size();
  if (g.size() != m) throwBadUsage("morph needs " + std::to_string(m) + " sizes");
  float delta[16];
  if (m > 16) throwBadUsage("a model with more than 16 sizes cannot be morphed");
  for (size_t k = 0; k < m; ++k) delta[k] = float(g[k] - data_.gRef[k]);
  const size_t points = data_.referencePoints.size(), vertices = vertexCount();
  body.vertices.resize(vertices);
  const float* f = data_.factors.data();
  Vec3 extraPoints[kExtraPointCount];
  for (size_t p = 0; p < points; ++p, f += 3 * m) {
    float x = 0, y = 0, z = 0;
    for (size_t k = 0; k < m; ++k) {
      x += f[k] * delta[k];
      y += f[m + k] * delta[k];
      z += f[2 * m + k] * delta[k];
    }
    const Vec3 v = data_.referencePoints[p] + Vec3(x, y, z);
    if (p < vertices) body.vertices[p] = v;
    else extraPoints[p - vertices] = v;
  }
  Landmark* all[] = {&body.landmarks.leftArmpit, &body.landmarks.rightArmpit,
                     &body.landmarks.crotch, &body.landmarks.neck};
  for (int i = 0; i < kLandmarkCount; ++i) {
    all[i]->position = extraPoints[i];
    all[i]->confidence = 1.0;
  }
  body.landmarks.valid = true;
  for (int i = 0; i < kLevelCount; ++i) body.levels[size_t(i)] = extraPoints[kLandmarkCount + i].z();
}

Vec3 Model::factor(size_t vertex, int k) const {
  const size_t m = data_.sizes.size();
  const float* f = data_.factors.data() + vertex * 3 * m;
  return Vec3(f[k], f[m + size_t(k)], f[2 * m + size_t(k)]);
}

std::vector<float> Model::factorMagnitude(const std::string& size) const {
  const int k = requireSize(size);
  std::vector<float> out(vertexCount());
  for (size_t v = 0; v < out.size(); ++v) out[v] = factor(v, k).norm();
  return out;
}

std::vector<float> Model::factorAlongNormal(const std::string& size) const {
  const int k = requireSize(size);
  std::vector<float> out(vertexCount());
  for (size_t v = 0; v < out.size(); ++v) out[v] = factor(v, k).dot(normals_[v]);
  return out;
}

std::vector<float> Model::r2(const std::string& size) const {
  const size_t k = size_t(requireSize(size)), m = data_.sizes.size();
  std::vector<float> out(vertexCount());
  for (size_t v = 0; v < out.size(); ++v) out[v] = data_.r2PerSize[v * m + k];
  return out;
}

std::vector<float> Model::r2Fit() const {
  return {data_.r2Fit.begin(), data_.r2Fit.begin() + long(vertexCount())};
}

std::vector<float> Model::residualRms() const {
  return {data_.residualRms.begin(), data_.residualRms.begin() + long(vertexCount())};
}

// Area-weighted vertex normals of the reference body (outward for ring meshes).
void Model::computeNormals() {
  const std::vector<Vec3>& v = data_.layout.vertices;
  normals_.assign(v.size(), Vec3::Zero());
  for (const Triangle& t : data_.layout.faces) {
    const Vec3 n = (v[size_t(t[1])] - v[size_t(t[0])]).cross(v[size_t(t[2])] - v[size_t(t[0])]);
    for (int32_t i : t) normals_[size_t(i)] += n;
  }
  for (Vec3& n : normals_) {
    const float len = n.norm();
    if (len > 0) n /= len;
  }
}

}  // namespace sf::shapefactor
