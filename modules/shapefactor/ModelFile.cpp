#include "shapefactor/ModelFile.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/PlyWriter.h"
#include "io/CloudValidation.h"
#include "io/FileBuffer.h"
#include "io/PlyReader.h"
#include "shapefactor/PopulationBody.h"
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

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

// The points after the mesh vertices, by name: landmarks (offset 0) or level
// markers (offset kLandmarkCount).
template <size_t N>
QJsonObject extraPointsJson(const ModelData& d, const std::array<const char*, N>& names, size_t offset) {
  const size_t m = d.sizes.size(), nv = d.layout.vertices.size();
  QJsonObject out;
  for (size_t i = 0; i < N; ++i) {
    const size_t p = nv + offset + i;
    const Vec3& ref = d.referencePoints[p];
    QJsonObject factors;
    for (size_t k = 0; k < m; ++k) {
      const float* f = &d.factors[p * 3 * m];
      factors[q(d.sizes[k])] = QJsonArray{f[k], f[m + k], f[2 * m + k]};
    }
    QJsonArray r2;
    for (size_t k = 0; k < m; ++k) r2.append(d.r2PerSize[p * m + k]);
    out[names[i]] = QJsonObject{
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
      {"density_kg_per_l", d.density},
      {"bust_ring_deficit_mm", d.bustRingDeficit},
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
      {"landmarks", extraPointsJson(d, kLandmarkNames, 0)},
      {"girth_levels", extraPointsJson(d, kLevelNames, kLandmarkCount)}};
  if (!d.sizeJacobian.empty()) root["size_jacobian"] = toJson(d.sizeJacobian);
  if (!d.calibration.empty())
    root["size_calibration"] = QJsonObject{{"offset", toJson(d.calibration.offset)},
                                           {"inverse_jacobian", toJson(d.calibration.inverseJ)},
                                           {"quadratic", toJson(d.calibration.quadratic)}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

// ---- reading ----

// Upper bounds that keep every product below in range; far above real models
// (about 140k vertices, 64 rays, 100 rings per part).
constexpr int kMaxRays = 100'000;
constexpr int kMaxRingsPerPart = 100'000;
constexpr size_t kMaxModelVertices = io::ReadOptions{}.maxPoints;
constexpr size_t kMaxSizes = 16;

// The parsed sidecar and typed access that names the sidecar in every error.
class SidecarReader {
public:
  SidecarReader(std::string_view json, std::string name) : name_(std::move(name)) {
    QJsonParseError error{};
    const QJsonDocument doc =
        QJsonDocument::fromJson(QByteArray(json.data(), qsizetype(json.size())), &error);
    if (error.error != QJsonParseError::NoError)
      throwBadInput(name_, "corrupt model sidecar: " + error.errorString().toStdString());
    if (!doc.isObject()) throwBadInput(name_, "corrupt model sidecar: not a JSON object");
    root_ = doc.object();
    if (root_.value("format").toString() != kModelFormatName)
      throwBadInput(name_, "not a ShapeFactor model sidecar (format is not shapefactor-model)");
    const int version = root_.value("format_version").toInt(-1);
    if (version != kModelFormatVersion)
      throwBadInput(name_, "incompatible model format version " + std::to_string(version) +
                               " (this build reads version " + std::to_string(kModelFormatVersion) + ")",
                    "refit the model with this version of shapefactor");
  }

  const QJsonObject& root() const { return root_; }
  const std::string& name() const { return name_; }

  std::vector<double> numbers(const QJsonObject& o, const char* key, size_t expected) const {
    const QJsonArray a = o.value(key).toArray();
    if (size_t(a.size()) != expected)
      throwBadInput(name_, std::string("'") + key + "' must have " + std::to_string(expected) + " numbers");
    std::vector<double> out;
    for (const QJsonValue& v : a) {
      if (!v.isDouble() || !std::isfinite(v.toDouble()))
        throwBadInput(name_, std::string("'") + key + "' holds a value that is not a number");
      out.push_back(v.toDouble());
    }
    return out;
  }

  // An integer in [low, high]; checked as a double so 1e300 or 2.5 cannot
  // reach a conversion to int.
  int integer(const QJsonValue& v, const std::string& what, int low, int high) const {
    const double x = v.toDouble(std::nan(""));
    if (!(x >= low && x <= high) || x != std::floor(x))
      throwBadInput(name_, what + " must be an integer in " + std::to_string(low) + ".." +
                               std::to_string(high));
    return int(x);
  }

  std::vector<std::string> strings(const QJsonObject& o, const char* key) const {
    std::vector<std::string> out;
    for (const QJsonValue& v : o.value(key).toArray()) out.push_back(v.toString().toStdString());
    return out;
  }

private:
  std::string name_;
  QJsonObject root_;
};

const std::vector<float>& column(const PointCloud& cloud, const std::string& name,
                                 const std::string& path) {
  const auto it = cloud.extra.find(name);
  if (it == cloud.extra.end())
    throwBadInput(path, "the model PLY has no vertex property '" + name + "'",
                  "the file is not a ShapeFactor model or does not match its sidecar");
  for (float value : it->second)
    if (!std::isfinite(value))
      throwBadInput(path, "the model PLY's property '" + name + "' holds a value that is not a number");
  return it->second;
}

void readSizes(const SidecarReader& reader, ModelData& d) {
  const QJsonObject& root = reader.root();
  const QString mode = root.value("mode").toString();
  if (mode != "paper" && mode != "joint") throwBadInput(reader.name(), "unknown model mode");
  d.mode = mode == "paper" ? FitMode::Paper : FitMode::Joint;
  d.sizes = reader.strings(root, "sizes");
  const size_t m = d.sizes.size();
  if (m == 0 || m > kMaxSizes) throwBadInput(reader.name(), "the model must have 1..16 sizes");
  for (size_t k = 0; k < m; ++k)
    if (d.sizes[k].empty() || std::find(d.sizes.begin(), d.sizes.begin() + long(k), d.sizes[k]) !=
                                  d.sizes.begin() + long(k))
      throwBadInput(reader.name(), "size names must be distinct and not empty");
  d.gRef = reader.numbers(root, "g_ref", m);
  d.reference = root.value("reference").toString("mean").toStdString();
  d.ridge = root.value("ridge").toDouble();
  // Models written before the density travelled were measured at the default.
  d.density = root.value("density_kg_per_l").toDouble(MeasureOptions{}.density);
  if (!(d.density >= 0.5 && d.density <= 2.0))
    throwBadInput(reader.name(), "density_kg_per_l outside 0.5..2 kg/L");
  // Models written before it travelled measured their morphs without it.
  d.bustRingDeficit = root.value("bust_ring_deficit_mm").toDouble(0.0);
  if (!(d.bustRingDeficit >= 0.0 && d.bustRingDeficit <= 20.0))
    throwBadInput(reader.name(), "bust_ring_deficit_mm outside 0..20 mm");
  if (root.contains("size_jacobian")) d.sizeJacobian = reader.numbers(root, "size_jacobian", m * m);
  if (root.contains("size_calibration")) {
    const QJsonObject c = root.value("size_calibration").toObject();
    d.calibration.offset = reader.numbers(c, "offset", m);
    d.calibration.inverseJ = reader.numbers(c, "inverse_jacobian", m * m);
    d.calibration.quadratic = reader.numbers(c, "quadratic", m * m * m);
  }
  const QJsonObject pop = root.value("population").toObject();
  d.population.count = pop.value("n").toInt();
  d.members = reader.strings(pop, "members");
  d.population.mean = reader.numbers(pop, "mean", m);
  d.population.min = reader.numbers(pop, "min", m);
  d.population.max = reader.numbers(pop, "max", m);
  d.population.covariance = reader.numbers(pop, "covariance", m * m);
}

// The ring layout, checked against the declared vertex count (returned).
size_t readLayout(const SidecarReader& reader, ModelData& d) {
  const QJsonObject mesh = reader.root().value("mesh").toObject();
  const QJsonArray rings = mesh.value("rings_per_part").toArray();
  if (rings.size() != kPartCount)
    throwBadInput(reader.name(), "'rings_per_part' must have " + std::to_string(kPartCount) + " numbers");
  d.layout.rays = reader.integer(mesh.value("rays"), "'rays'", 1, kMaxRays);
  const size_t vertices =
      size_t(reader.integer(mesh.value("vertices"), "'vertices'", 3, int(kMaxModelVertices)));
  std::array<int, kPartCount> ringCounts{};
  int64_t total = 0;  // 64 bits: up to 6 * kMaxRingsPerPart * kMaxRays
  for (int p = 0; p < kPartCount; ++p) {
    ringCounts[size_t(p)] = reader.integer(rings[p], "'rings_per_part'", 0, kMaxRingsPerPart);
    total += int64_t(ringCounts[size_t(p)]) * d.layout.rays + 2;
  }
  if (total != int64_t(vertices))
    throwBadInput(reader.name(), "the model's vertex count " + std::to_string(vertices) +
                                     " does not match its ring layout (" + std::to_string(total) + ")");
  int offset = 0;  // fits: the total is at most kMaxModelVertices
  for (int p = 0; p < kPartCount; ++p) {
    d.layout.ringsPerPart[size_t(p)] = ringCounts[size_t(p)];
    d.layout.partOffset[size_t(p)] = offset;
    offset += ringCounts[size_t(p)] * d.layout.rays + 2;
  }
  return vertices;
}

template <size_t N>
void readExtraPoints(const SidecarReader& reader, const char* key, const std::array<const char*, N>& names,
                     size_t offset, ModelData& d) {
  const QJsonObject lms = reader.root().value(key).toObject();
  const size_t m = d.sizes.size(), nv = d.layout.vertices.size();
  for (size_t i = 0; i < N; ++i) {
    const QJsonObject lm = lms.value(names[i]).toObject();
    if (lm.isEmpty()) throwBadInput(reader.name(), std::string(key) + " entry " + names[i] + " missing");
    const size_t p = nv + offset + i;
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

std::vector<uint8_t> partLabels(const PointCloud& cloud, const std::string& path) {
  std::vector<uint8_t> labels;
  labels.reserve(cloud.points.size());
  for (float value : column(cloud, "part", path)) {
    if (!(value >= 0 && value < kPartCount) || value != std::floor(value))
      throwBadInput(path, "the model PLY's 'part' property holds " + std::to_string(value) +
                              ", not a part number 0.." + std::to_string(kPartCount - 1));
    labels.push_back(uint8_t(value));
  }
  return labels;
}

void readVertices(const PointCloud& cloud, const std::string& path, size_t declaredVertices,
                  ModelData& d) {
  const size_t nv = declaredVertices, m = d.sizes.size();
  if (cloud.points.size() != nv)
    throwBadInput(path, "the model PLY has " + std::to_string(cloud.points.size()) +
                            " vertices, its sidecar says " + std::to_string(nv));
  if (cloud.faces.empty()) throwBadInput(path, "the model PLY has no faces");
  d.layout.vertices = cloud.points;
  d.layout.faces = cloud.faces;
  d.layout.part = partLabels(cloud, path);
  const size_t points = nv + kExtraPointCount;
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
}

// The PLY as readScan() reads it in mm, from any buffer. The PLY reader
// allocates no more than the data can fill, so memory follows the input size.
PointCloud readModelPly(const io::FileBuffer& ply) {
  io::ReadOptions options;
  options.units = io::UnitsChoice::Millimetres;
  options.minPoints = 3;  // a model is any mesh layout, not only a scan-sized body
  options.maxPoints = kMaxModelVertices;
  try {
    PointCloud cloud = io::parsePly(ply, options);
    io::validateCloud(cloud, ply.path(), options);
    return cloud;
  } catch (const Error& e) {
    throw e.file().empty() ? e.withFile(ply.path()) : e;
  }
}

Model modelFrom(const io::FileBuffer& ply, const SidecarReader& sidecar) {
  ModelData d;
  readSizes(sidecar, d);
  const size_t vertices = readLayout(sidecar, d);
  readVertices(readModelPly(ply), ply.path(), vertices, d);
  readExtraPoints(sidecar, "landmarks", kLandmarkNames, 0, d);
  readExtraPoints(sidecar, "girth_levels", kLevelNames, kLandmarkCount, d);
  try {
    return Model(std::move(d));
  } catch (const Error& e) {
    throwBadInput(ply.path(), "inconsistent model: " + e.reason());
  }
}

std::string readSidecarFile(const std::string& path) {
  QFile file(q(path));
  if (!file.open(QIODevice::ReadOnly))
    throwBadInput(path, "cannot open the model's JSON sidecar", "keep MODEL.json next to MODEL.ply");
  return file.readAll().toStdString();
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
  const std::string sidecarPath = modelSidecarPath(modelPly);
  const SidecarReader sidecar(readSidecarFile(sidecarPath), sidecarPath);
  return modelFrom(io::FileBuffer::load(modelPly), sidecar);
}

Model parseModel(std::string_view plyBytes, const std::string& plyName,
                 std::string_view sidecarJson, const std::string& sidecarName) {
  const SidecarReader sidecar(sidecarJson, sidecarName);
  return modelFrom(io::FileBuffer::fromMemory(plyBytes, plyName), sidecar);
}

}  // namespace sf::shapefactor
