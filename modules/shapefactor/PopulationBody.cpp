#include "shapefactor/PopulationBody.h"
#include "measure/MeshSections.h"
#include "core/Error.h"
#include "io/ScanReader.h"
#include <QByteArray>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>

namespace sf::shapefactor {
namespace {

const std::string kBodySuffix = ".body.ply";

QJsonObject readJsonObject(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly))
    throwBadInput(path, "cannot open the body report", "run `shapefactor process` on the scan");
  QJsonParseError parseError{};
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
  if (doc.isNull() || !doc.isObject())
    throwBadInput(path, "not a JSON object: " + parseError.errorString().toStdString());
  return doc.object();
}

Mat4d readMatrix(const QJsonObject& report, const std::string& path) {
  const QJsonArray rows = report.value("scan_to_body").toArray();
  if (rows.size() != 4) throwBadInput(path, "scan_to_body is not a 4x4 matrix");
  Mat4d m;
  for (int r = 0; r < 4; ++r) {
    const QJsonArray row = rows[r].toArray();
    if (row.size() != 4) throwBadInput(path, "scan_to_body is not a 4x4 matrix");
    for (int c = 0; c < 4; ++c) m(r, c) = row[c].toDouble();
  }
  return m;
}

Vec3 apply(const Mat4d& m, const Vec3& p) {
  return (m.topLeftCorner<3, 3>() * p.cast<double>() + m.topRightCorner<3, 1>()).cast<float>();
}

Vec3 readPoint(const QJsonObject& landmarks, const char* name, const std::string& path) {
  const QJsonArray a = landmarks.value(name).toArray();
  if (a.size() != 3) throwBadInput(path, std::string("landmark ") + name + " missing");
  return Vec3(float(a[0].toDouble()), float(a[1].toDouble()), float(a[2].toDouble()));
}

void readLayout(const QJsonObject& report, BodyMesh& mesh, const std::string& path) {
  const QJsonObject layout = report.value("mesh").toObject();
  const QJsonArray rings = layout.value("rings_per_part").toArray();
  if (rings.size() != kPartCount || layout.value("rays").toInt() < 3)
    throwBadInput(path, "the report has no mesh layout (mesh.rings_per_part, mesh.rays)");
  mesh.rays = layout.value("rays").toInt();
  int offset = 0;
  for (int p = 0; p < kPartCount; ++p) {
    mesh.ringsPerPart[size_t(p)] = rings[p].toInt();
    mesh.partOffset[size_t(p)] = offset;
    offset += mesh.ringsPerPart[size_t(p)] * mesh.rays + 2;  // rings plus two cap centres
  }
  if (size_t(offset) != mesh.vertices.size())
    throwBadInput(path, "the mesh layout in the report does not match the body mesh's " +
                            std::to_string(mesh.vertices.size()) + " vertices");
}

}  // namespace

std::vector<Vec3> fitPoints(const BodyMesh& mesh, const Landmarks& lm, const Measurements& sizes,
                            const std::string& name) {
  std::vector<Vec3> points;
  points.reserve(mesh.vertices.size() + kExtraPointCount);
  points = mesh.vertices;
  for (const Landmark* l : {&lm.leftArmpit, &lm.rightArmpit, &lm.crotch, &lm.neck})
    points.push_back(l->position);
  for (const char* girth : kLevelNames) {
    const auto level = sizes.levels.find(girth);
    if (level == sizes.levels.end())
      throwBadInput(name, std::string("the body has no measured ") + girth + " level");
    points.emplace_back(0.f, 0.f, float(level->second));
  }
  return points;
}

std::vector<Vec3> fitPoints(const PopulationBody& body) {
  return fitPoints(body.mesh, body.landmarks, body.sizes, body.name);
}

GirthLevels levelsFromPoints(const std::vector<Vec3>& points, size_t vertexCount) {
  if (points.size() != vertexCount + kExtraPointCount)
    throw Error(ErrorKind::Internal, "point array has no level markers");
  GirthLevels levels{};
  for (int i = 0; i < kLevelCount; ++i) levels[size_t(i)] = points[vertexCount + kLandmarkCount + size_t(i)].z();
  return levels;
}

Landmarks landmarksFromPoints(const std::vector<Vec3>& points, size_t vertexCount) {
  if (points.size() != vertexCount + kExtraPointCount)
    throw Error(ErrorKind::Internal, "point array has no landmark points");
  Landmarks lm;
  Landmark* all[] = {&lm.leftArmpit, &lm.rightArmpit, &lm.crotch, &lm.neck};
  for (int i = 0; i < kLandmarkCount; ++i) {
    all[i]->position = points[vertexCount + size_t(i)];
    all[i]->confidence = 1.0;
  }
  lm.valid = true;
  return lm;
}

std::string reportPathFor(const std::string& bodyPly) {
  if (bodyPly.size() <= kBodySuffix.size() ||
      bodyPly.compare(bodyPly.size() - kBodySuffix.size(), kBodySuffix.size(), kBodySuffix) != 0)
    throwBadInput(bodyPly, "not a body mesh (expected <stem>.body.ply)");
  return bodyPly.substr(0, bodyPly.size() - kBodySuffix.size()) + ".report.json";
}

Measurements measureBody(const std::vector<Vec3>& vertices, const BodyMesh& layout,
                         const Landmarks& landmarks, const MeasureOptions& measure) {
  return measureMesh(vertices, layout.faces, layout.part, &landmarks, measure);
}

namespace {

bool isCarried(const std::string& size) {
  for (const char* girth : kLevelNames)
    if (size == girth) return true;
  return false;
}

// The sizes a morph can measure from its landmarks, vertices and carried levels
// alone, without the level searches of measureMesh.
bool isDirect(const std::string& size) {
  return isCarried(size) || size == "stature" || size == "crotch_height" ||
         size == "armpit_left_height" || size == "armpit_right_height";
}

}  // namespace

Measurements measureAtLevels(const std::vector<Vec3>& vertices, const BodyMesh& layout,
                             const Landmarks& landmarks, const GirthLevels& levels,
                             const MeasureOptions& measure, const std::vector<std::string>& wanted) {
  const bool direct = !wanted.empty() && std::all_of(wanted.begin(), wanted.end(), isDirect);
  Measurements m = direct ? Measurements{} : measureBody(vertices, layout, landmarks, measure);
  const MeshSections sections(vertices, layout.faces, layout.part, measure.armRule);
  if (direct) {  // as measureMesh takes them
    const double floor = sections.lowestZ();
    m.set("stature", sections.highestZ() - floor, sections.highestZ());
    m.set("crotch_height", landmarks.crotch.position.z() - floor, landmarks.crotch.position.z());
    m.set("armpit_left_height", landmarks.leftArmpit.position.z() - floor, landmarks.leftArmpit.position.z());
    m.set("armpit_right_height", landmarks.rightArmpit.position.z() - floor, landmarks.rightArmpit.position.z());
  }
  for (int i = 0; i < kLevelCount; ++i)
    m.set(kLevelNames[size_t(i)], sections.girth(levels[size_t(i)]), levels[size_t(i)]);
  return m;
}

PopulationBody loadPopulationBody(const std::string& bodyPly, const MeasureOptions& measure) {
  const std::string reportPath = reportPathFor(bodyPly);
  const QJsonObject report = readJsonObject(reportPath);
  io::ReadOptions readOptions;
  readOptions.units = io::UnitsChoice::Millimetres;  // body meshes are always written in mm
  const PointCloud cloud = io::readScan(bodyPly, readOptions);
  const auto part = cloud.extra.find("part");
  if (cloud.faces.empty() || part == cloud.extra.end())
    throwBadInput(bodyPly, "a body mesh needs faces and a 'part' vertex property");

  PopulationBody body;
  const std::string fileName = bodyPly.substr(bodyPly.find_last_of('/') + 1);
  body.name = fileName.substr(0, fileName.size() - kBodySuffix.size());
  body.scanToBody = readMatrix(report, reportPath);
  body.mesh.vertices.reserve(cloud.points.size());
  for (const Vec3& p : cloud.points) body.mesh.vertices.push_back(apply(body.scanToBody, p));
  body.mesh.faces = cloud.faces;
  body.mesh.part.assign(part->second.begin(), part->second.end());
  readLayout(report, body.mesh, reportPath);

  const QJsonObject lm = report.value("landmarks").toObject();
  Landmark* all[] = {&body.landmarks.leftArmpit, &body.landmarks.rightArmpit,
                     &body.landmarks.crotch, &body.landmarks.neck};
  for (int i = 0; i < kLandmarkCount; ++i) {
    all[i]->position = apply(body.scanToBody, readPoint(lm, kLandmarkNames[size_t(i)], reportPath));
    all[i]->confidence = 1.0;
  }
  body.landmarks.valid = true;
  const QJsonObject sizes = report.value("measurements").toObject();
  for (auto it = sizes.begin(); it != sizes.end(); ++it)
    body.reportSizes.set(it.key().toStdString(), it.value().toDouble());
  try {
    body.sizes = measureBody(body.mesh.vertices, body.mesh, body.landmarks, measure);
  } catch (const Error& e) {
    throw e.withFile(bodyPly);
  }
  return body;
}

}  // namespace sf::shapefactor
