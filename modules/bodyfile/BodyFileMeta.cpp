#include "bodyfile/BodyFileMeta.h"
#include "core/Error.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

namespace sf {
namespace {

constexpr int kVersion = 1;
constexpr double kLargestCoordinate = 1e7;  // mm: 10 km, far beyond any body

QJsonObject numbersJson(const std::map<std::string, double>& values) {
  QJsonObject o;
  for (const auto& [name, v] : values) o[QString::fromStdString(name)] = v;
  return o;
}

double finiteNumber(const QJsonValue& v, const std::string& what, const std::string& file) {
  const double x = v.toDouble(NAN);
  if (!v.isDouble() || !std::isfinite(x) || std::abs(x) > kLargestCoordinate)
    throwBadInput(file, "body metadata: " + what + " is not a number of sensible size");
  return x;
}

std::map<std::string, double> numbersFrom(const QJsonObject& o, const std::string& what,
                                          const std::string& file) {
  std::map<std::string, double> values;
  for (auto it = o.begin(); it != o.end(); ++it)
    values[it.key().toStdString()] = finiteNumber(it.value(), what + " " + it.key().toStdString(), file);
  return values;
}

Mat4d frameFrom(const QJsonArray& a, const std::string& file) {
  if (a.size() != 16) throwBadInput(file, "body metadata: file_to_body needs 16 numbers");
  Mat4d m;
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = finiteNumber(a[i], "file_to_body", file);
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const bool rigid = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-4 &&
                     m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
  if (!rigid) throwBadInput(file, "body metadata: file_to_body is not a rigid transform");
  return m;
}

}  // namespace

std::string encodeBodyMeta(const BodyFileMeta& meta) {
  QJsonArray frame, rings;
  for (int i = 0; i < 16; ++i) frame.append(meta.fileToBody(i / 4, i % 4));
  for (int r : meta.ringsPerPart) rings.append(r);
  QJsonObject landmarks;
  for (const auto& [name, p] : meta.landmarks)
    landmarks[QString::fromStdString(name)] = QJsonArray{double(p.x()), double(p.y()), double(p.z())};
  QJsonObject root{{"version", kVersion},             {"file_to_body", frame},
                         {"rays", meta.rays},         {"rings_per_part", rings},
                         {"landmarks", landmarks},    {"levels", numbersJson(meta.levels)},
                         {"from_scan", numbersJson(meta.fromScan)}};
  if (meta.density > 0) root["density_kg_per_l"] = meta.density;
  if (meta.floorZ) root["floor_z"] = *meta.floorZ;
  if (meta.bustRingDeficit) root["bust_ring_deficit_mm"] = *meta.bustRingDeficit;
  return std::string(kBodyMetaMarker) + " " +
         QJsonDocument(root).toJson(QJsonDocument::Compact).toStdString();
}

std::optional<BodyFileMeta> decodeBodyMeta(const std::string& line, const std::string& file) {
  const std::string marker = std::string(kBodyMetaMarker) + " ";
  if (line.compare(0, marker.size(), marker) != 0) return std::nullopt;
  QJsonParseError error{};
  const QJsonDocument doc =
      QJsonDocument::fromJson(QByteArray::fromStdString(line.substr(marker.size())), &error);
  if (!doc.isObject())
    throwBadInput(file, "body metadata is not JSON: " + error.errorString().toStdString());
  const QJsonObject root = doc.object();
  if (root.value("version").toInt() != kVersion)
    throwBadInput(file, "body metadata of an unknown version", "written by a newer ShapeFactor?");
  BodyFileMeta meta;
  meta.fileToBody = frameFrom(root.value("file_to_body").toArray(), file);
  meta.rays = root.value("rays").toInt();
  const QJsonArray rings = root.value("rings_per_part").toArray();
  if (meta.rays < 3 || meta.rays > 3600 || rings.size() != kPartCount)
    throwBadInput(file, "body metadata: no valid mesh layout (rays, rings_per_part)");
  for (int p = 0; p < kPartCount; ++p) {
    meta.ringsPerPart[size_t(p)] = rings[p].toInt(-1);
    if (meta.ringsPerPart[size_t(p)] < 0 || meta.ringsPerPart[size_t(p)] > 100000)
      throwBadInput(file, "body metadata: rings_per_part out of range");
  }
  const QJsonObject landmarks = root.value("landmarks").toObject();
  for (auto it = landmarks.begin(); it != landmarks.end(); ++it) {
    const QJsonArray a = it.value().toArray();
    const std::string name = it.key().toStdString();
    if (a.size() != 3) throwBadInput(file, "body metadata: landmark " + name + " needs x, y, z");
    meta.landmarks[name] = Vec3(float(finiteNumber(a[0], "landmark " + name, file)),
                                float(finiteNumber(a[1], "landmark " + name, file)),
                                float(finiteNumber(a[2], "landmark " + name, file)));
  }
  meta.levels = numbersFrom(root.value("levels").toObject(), "level", file);
  meta.fromScan = numbersFrom(root.value("from_scan").toObject(), "size", file);
  if (root.contains("density_kg_per_l")) {
    meta.density = finiteNumber(root.value("density_kg_per_l"), "density_kg_per_l", file);
    if (meta.density < 0.5 || meta.density > 2.0)
      throwBadInput(file, "body metadata: density_kg_per_l outside 0.5..2 kg/L");
  }
  if (root.contains("floor_z")) meta.floorZ = finiteNumber(root.value("floor_z"), "floor_z", file);
  if (root.contains("bust_ring_deficit_mm")) {
    meta.bustRingDeficit = finiteNumber(root.value("bust_ring_deficit_mm"), "bust_ring_deficit_mm", file);
    if (*meta.bustRingDeficit < 0 || *meta.bustRingDeficit > 20)
      throwBadInput(file, "body metadata: bust_ring_deficit_mm outside 0..20 mm");
  }
  return meta;
}

}  // namespace sf
