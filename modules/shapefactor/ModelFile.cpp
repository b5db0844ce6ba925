#include "shapefactor/ModelFile.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/PlyWriter.h"
#include "io/ScanReader.h"
#include "shapefactor/PopulationBody.h"
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

namespace sf::shapefactor {
namespace {

const char* kAxes[3] = {"x", "y", "z"};

QString q(const std::string& s) { return QString::fromStdString(s); }

template <class T> QJsonArray toJson(const std::vector<T>& values) {
  QJsonArray a;
  for (const T& v : values) a.append(double(v));
  return a;
}

QJsonArray stringsJson(const std::vector<std::string>& values) {
  QJsonArray a;
  for (const std::string& v : values) a.append(q(v));
  return a;
}

std::string fileName(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

// ---- writing ----

PointCloud referenceCloud(const Model& model) {
  const ModelData& d = model.data();
  const size_t nv = model.vertexCount(), m = d.sizes.size();
  PointCloud cloud;
  cloud.points = d.layout.vertices;
  cloud.faces = d.layout.faces;
  cloud.extra["part"] = std::vector<float>(d.layout.part.begin(), d.layout.part.end());
  cloud.extraTypes["part"] = "uchar";
  for (size_t k = 0; k < m; ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<float>& column = cloud.extra["r_" + d.sizes[k] + "_" + kAxes[axis]];
      column.resize(nv);
      for (size_t v = 0; v < nv; ++v) column[v] = d.factors[v * 3 * m + size_t(axis) * m + k];
    }
    std::vector<float>& r2 = cloud.extra["r2_" + d.sizes[k]];
    r2.resize(nv);
    for (size_t v = 0; v < nv; ++v) r2[v] = d.r2PerSize[v * m + k];
  }
  cloud.extra["r2"] = model.r2Fit();
  cloud.extra["resid_rms"] = model.residualRms();
  return cloud;
}

QJsonObject landmarksJson(const ModelData& d, size_t nv) {
  const size_t m = d.sizes.size();
  QJsonObject out;
  for (int i = 0; i < kLandmarkCount; ++i) {
    const size_t p = nv + size_t(i);
    const Vec3& ref = d.referencePoints[p];
    QJsonObject factors;
    for (size_t k = 0; k < m; ++k) {
      const float* f = &d.factors[p * 3 * m];
      factors[q(d.sizes[k])] = QJsonArray{f[k], f[m + k], f[2 * m + k]};
    }
    QJsonArray r2;
    for (size_t k = 0; k < m; ++k) r2.append(d.r2PerSize[p * m + k]);
    out[kLandmarkNames[size_t(i)]] = QJsonObject{
        {"reference", QJsonArray{ref.x(), ref.y(), ref.z()}}, {"factors", factors},
        {"r2_per_size", r2}, {"r2", d.r2Fit[p]}, {"resid_rms", d.residualRms[p]}};
  }
  return out;
}

std::string sidecarJson(const Model& model, const std::string& plyName) {
  const ModelData& d = model.data();
  QJsonArray rings;
  for (int r : d.layout.ringsPerPart) rings.append(r);
  QJsonObject root{
      {"format", kModelFormatName},
      {"format_version", kModelFormatVersion},
      {"ply", q(plyName)},
      {"frame", "body: mm, Z up, floor z=0, faces -Y, +X subject's left"},
      {"mode", fitModeName(d.mode)},
      {"sizes", stringsJson(d.sizes)},
      {"g_ref", toJson(d.gRef)},
      {"reference", q(d.reference)},
      {"ridge", d.ridge},
      {"population", QJsonObject{{"n", d.population.count},
                                 {"members", stringsJson(d.members)},
                                 {"mean", toJson(d.population.mean)},
                                 {"min", toJson(d.population.min)},
                                 {"max", toJson(d.population.max)},
                                 {"covariance", toJson(d.population.covariance)}}},
      {"mesh", QJsonObject{{"vertices", int(model.vertexCount())},
                           {"faces", int(d.layout.faces.size())},
                           {"rays", d.layout.rays},
                           {"rings_per_part", rings}}},
      {"landmarks", landmarksJson(d, model.vertexCount())}};
  if (!d.sizeJacobian.empty()) root["size_jacobian"] = toJson(d.sizeJacobian);
  return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

// ---- reading ----

class SidecarReader {
public:
  explicit SidecarReader(std::string path) : path_(std::move(path)) {}

  QJsonObject load() const {
    QFile file(q(path_));
    if (!file.open(QIODevice::ReadOnly))
      throwBadInput(path_, "cannot open the model's JSON sidecar", "keep MODEL.json next to MODEL.ply");
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    if (!doc.isObject()) throwBadInput(path_, "corrupt model sidecar: " + error.errorString().toStdString());
    const QJsonObject root = doc.object();
    if (root.value("format").toString() != kModelFormatName)
      throwBadInput(path_, "not a ShapeFactor model sidecar (format is not shapefactor-model)");
    const int version = root.value("format_version").toInt(-1);
    if (version != kModelFormatVersion)
      throwBadInput(path_, "incompatible model format version " + std::to_string(version) +
                               " (this build reads version " + std::to_string(kModelFormatVersion) + ")",
                    "refit the model with this version of shapefactor");
    return root;
  }

  std::vector<double> numbers(const QJsonObject& o, const char* key, size_t expected) const {
    const QJsonArray a = o.value(key).toArray();
    if (size_t(a.size()) != expected)
      throwBadInput(path_, std::string("'") + key + "' must have " + std::to_string(expected) + " numbers");
    std::vector<double> out;
    for (const QJsonValue& v : a) {
      if (!v.isDouble() || !std::isfinite(v.toDouble()))
        throwBadInput(path_, std::string("'") + key + "' holds a value that is not a number");
      out.push_back(v.toDouble());
    }
    return out;
  }

  std::vector<std::string> strings(const QJsonObject& o, const char* key) const {
    std::vector<std::string> out;
    for (const QJsonValue& v : o.value(key).toArray()) out.push_back(v.toString().toStdString());
    return out;
  }

  const std::string& path() const { return path_; }

private:
  std::string path_;
};

const std::vector<float>& column(const PointCloud& cloud, const std::string& name,
                                 const std::string& path) {
  const auto it = cloud.extra.find(name);
  if (it == cloud.extra.end())
    throwBadInput(path, "the model PLY has no vertex property '" + name + "'",
                  "the file is not a ShapeFactor model or does not match its sidecar");
  return it->second;
}

void readSidecar(const SidecarReader& reader, ModelData& d) {
  const QJsonObject root = reader.load();
  d.mode = root.value("mode").toString() == "paper" ? FitMode::Paper : FitMode::Joint;
  if (root.value("mode").toString() != "paper" && root.value("mode").toString() != "joint")
    throwBadInput(reader.path(), "unknown model mode");
  d.sizes = reader.strings(root, "sizes");
  const size_t m = d.sizes.size();
  if (m == 0 || m > 16) throwBadInput(reader.path(), "the model must have 1..16 sizes");
  d.gRef = reader.numbers(root, "g_ref", m);
  d.reference = root.value("reference").toString("mean").toStdString();
  d.ridge = root.value("ridge").toDouble();
  if (root.contains("size_jacobian")) d.sizeJacobian = reader.numbers(root, "size_jacobian", m * m);
  const QJsonObject pop = root.value("population").toObject();
  d.population.count = pop.value("n").toInt();
  d.members = reader.strings(pop, "members");
  d.population.mean = reader.numbers(pop, "mean", m);
  d.population.min = reader.numbers(pop, "min", m);
  d.population.max = reader.numbers(pop, "max", m);
  d.population.covariance = reader.numbers(pop, "covariance", m * m);
  const QJsonObject mesh = root.value("mesh").toObject();
  const std::vector<double> rings = reader.numbers(mesh, "rings_per_part", kPartCount);
  d.layout.rays = mesh.value("rays").toInt();
  int offset = 0;
  for (int p = 0; p < kPartCount; ++p) {
    d.layout.ringsPerPart[size_t(p)] = int(rings[size_t(p)]);
    d.layout.partOffset[size_t(p)] = offset;
    offset += int(rings[size_t(p)]) * d.layout.rays + 2;
  }
  d.layout.vertices.resize(size_t(mesh.value("vertices").toInt()));
}

void readLandmarks(const SidecarReader& reader, ModelData& d) {
  const QJsonObject root = reader.load();
  const QJsonObject lms = root.value("landmarks").toObject();
  const size_t m = d.sizes.size(), nv = d.layout.vertices.size();
  for (int i = 0; i < kLandmarkCount; ++i) {
    const QJsonObject lm = lms.value(kLandmarkNames[size_t(i)]).toObject();
    if (lm.isEmpty()) throwBadInput(reader.path(), std::string("landmark ") + kLandmarkNames[size_t(i)] + " missing");
    const size_t p = nv + size_t(i);
    const std::vector<double> ref = reader.numbers(lm, "reference", 3);
    d.referencePoints[p] = Vec3(float(ref[0]), float(ref[1]), float(ref[2]));
    const QJsonObject factors = lm.value("factors").toObject();
    for (size_t k = 0; k < m; ++k) {
      const std::vector<double> f = reader.numbers(factors, d.sizes[k].c_str(), 3);
      for (int axis = 0; axis < 3; ++axis) d.factors[p * 3 * m + size_t(axis) * m + k] = float(f[size_t(axis)]);
    }
    const std::vector<double> r2 = reader.numbers(lm, "r2_per_size", m);
    for (size_t k = 0; k < m; ++k) d.r2PerSize[p * m + k] = float(r2[k]);
    d.r2Fit[p] = float(lm.value("r2").toDouble());
    d.residualRms[p] = float(lm.value("resid_rms").toDouble());
  }
}

void readVertices(const PointCloud& cloud, const std::string& path, ModelData& d) {
  const size_t nv = d.layout.vertices.size(), m = d.sizes.size();
  if (cloud.points.size() != nv)
    throwBadInput(path, "the model PLY has " + std::to_string(cloud.points.size()) +
                            " vertices, its sidecar says " + std::to_string(nv));
  if (cloud.faces.empty()) throwBadInput(path, "the model PLY has no faces");
  d.layout.vertices = cloud.points;
  d.layout.faces = cloud.faces;
  const std::vector<float>& part = column(cloud, "part", path);
  d.layout.part.assign(part.begin(), part.end());
  const size_t points = nv + kLandmarkCount;
  d.referencePoints.assign(points, Vec3::Zero());
  d.factors.assign(points * 3 * m, 0.f);
  d.r2PerSize.assign(points * m, 0.f);
  d.r2Fit.assign(points, 0.f);
  d.residualRms.assign(points, 0.f);
  std::copy(cloud.points.begin(), cloud.points.end(), d.referencePoints.begin());
  for (size_t k = 0; k < m; ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      const std::vector<float>& c = column(cloud, "r_" + d.sizes[k] + "_" + kAxes[axis], path);
      for (size_t v = 0; v < nv; ++v) d.factors[v * 3 * m + size_t(axis) * m + k] = c[v];
    }
    const std::vector<float>& r2 = column(cloud, "r2_" + d.sizes[k], path);
    for (size_t v = 0; v < nv; ++v) d.r2PerSize[v * m + k] = r2[v];
  }
  std::copy_n(column(cloud, "r2", path).begin(), nv, d.r2Fit.begin());
  std::copy_n(column(cloud, "resid_rms", path).begin(), nv, d.residualRms.begin());
  if (cloud.points.size() != size_t(d.layout.partOffset[kPartCount - 1] +
                                    d.layout.ringsPerPart[kPartCount - 1] * d.layout.rays + 2))
    throwBadInput(path, "the model's vertex count does not match its ring layout");
}

}  // namespace

std::string modelSidecarPath(const std::string& modelPly) {
  const size_t slash = modelPly.find_last_of('/');
  const size_t dot = modelPly.find_last_of('.');
  const bool hasExtension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (hasExtension ? modelPly.substr(0, dot) : modelPly) + ".json";
}

void writeModel(const std::string& modelPly, const Model& model) {
  const std::string sidecar = modelSidecarPath(modelPly);
  if (sidecar == modelPly) throwBadUsage("the model file must end in .ply: " + modelPly);
  io::writePly(modelPly, referenceCloud(model));
  io::writeTextAtomically(sidecar, sidecarJson(model, fileName(modelPly)));
}

Model readModel(const std::string& modelPly) {
  const SidecarReader reader(modelSidecarPath(modelPly));
  ModelData d;
  readSidecar(reader, d);
  io::ReadOptions options;
  options.units = io::UnitsChoice::Millimetres;
  options.minPoints = 3;  // a model is any mesh layout, not only a scan-sized body
  try {
    readVertices(io::readScan(modelPly, options), modelPly, d);
  } catch (const Error& e) {
    throw e.file().empty() ? e.withFile(modelPly) : e;
  }
  readLandmarks(reader, d);
  try {
    return Model(std::move(d));
  } catch (const Error& e) {
    throwBadInput(modelPly, "inconsistent model: " + e.reason());
  }
}

}  // namespace sf::shapefactor
