#include "bodyfile/BodyFile.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/ObjWriter.h"
#include "io/PlyWriter.h"
#include "io/ScanReader.h"
#include "io/StlWriter.h"
#include "io/TextCursor.h"
#include "mesh/BuildMesh.h"
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <filesystem>
#include <fstream>

namespace sf {
namespace {

std::string lowerExtension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Body meshes from before the metadata: <stem>.body.ply + <stem>.report.json.
std::string legacyReportPath(const std::string& path) {
  return endsWith(path, ".body.ply") ? path.substr(0, path.size() - 9) + ".report.json" : std::string();
}

Vec3 transformed(const Mat4d& m, const Vec3& p) {
  return (m.topLeftCorner<3, 3>() * p.cast<double>() + m.topRightCorner<3, 1>()).cast<float>();
}

// The header lines of a PLY or OBJ file that may hold the metadata: PLY
// comments up to end_header, OBJ comment lines before the first data line.
// Reads at most the first 64 KiB, so a scan is not read twice.
std::vector<std::string> headerComments(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(size_t(in.gcount()));
  const bool ply = head.compare(0, 3, "ply") == 0;
  std::vector<std::string> comments;
  io::TextCursor cursor(head.data(), head.data() + head.size());
  std::string_view line;
  while (cursor.nextLine(line)) {
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) continue;
    const std::string_view text = line.substr(first);
    if (ply ? text.substr(0, 10) == "end_header" : text[0] != '#') break;
    if (ply ? text.substr(0, 8) == "comment " : text[0] == '#') comments.push_back(io::commentText(text));
  }
  return comments;
}

std::optional<BodyFileMeta> embeddedMeta(const std::string& path) {
  if (lowerExtension(path) == "stl") {
    const std::string sidecar = bodySidecarPath(path);
    if (!std::filesystem::exists(sidecar)) return std::nullopt;
    std::ifstream in(sidecar);
    std::string line;
    std::getline(in, line);
    auto meta = decodeBodyMeta(line, sidecar);
    if (!meta) throwBadInput(sidecar, "not a ShapeFactor body sidecar (no 'shapefactor-body' record)");
    return meta;
  }
  for (const std::string& c : headerComments(path))
    if (auto meta = decodeBodyMeta(c, path)) return meta;
  return std::nullopt;
}

// --- body meshes written before the metadata: <stem>.body.ply + <stem>.report.json

QJsonObject readReport(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly))
    throwBadInput(path, "cannot open the body report", "run `shapefactor process` on the scan");
  QJsonParseError parseError{};
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
  if (!doc.isObject()) throwBadInput(path, "not a JSON object: " + parseError.errorString().toStdString());
  return doc.object();
}

// The report holds the same record spread over its fields (scan frame).
std::optional<BodyFileMeta> reportMeta(const std::string& bodyPly) {
  const std::string report = legacyReportPath(bodyPly);
  if (report.empty() || !std::filesystem::exists(report)) return std::nullopt;
  const QJsonObject r = readReport(report);
  QJsonArray flat;
  for (const QJsonValue& row : r.value("scan_to_body").toArray())
    for (const QJsonValue& x : row.toArray()) flat.append(x);
  QJsonObject landmarks;
  const QJsonObject lm = r.value("landmarks").toObject();
  for (auto it = lm.begin(); it != lm.end(); ++it) landmarks[it.key()] = it.value();
  QJsonObject levels;
  const QJsonObject lv = r.value("levels").toObject();
  for (auto it = lv.begin(); it != lv.end(); ++it) levels[it.key()] = it.value().toObject().value("height");
  const QJsonObject sizes = r.value("measurements").toObject();
  QJsonObject fromScan;
  for (const char* name : {"stature", "bust"})
    if (sizes.contains(name)) fromScan[name] = sizes.value(name);
  const QJsonObject mesh = r.value("mesh").toObject();
  const QJsonObject root{{"version", 1}, {"file_to_body", flat}, {"rays", mesh.value("rays")},
                         {"rings_per_part", mesh.value("rings_per_part")}, {"landmarks", landmarks},
                         {"levels", levels}, {"from_scan", fromScan}};
  BodyFileMeta meta = *decodeBodyMeta(
      std::string(kBodyMetaMarker) + " " + QJsonDocument(root).toJson(QJsonDocument::Compact).toStdString(),
      report);
  for (auto& [name, p] : meta.landmarks) p = transformed(meta.fileToBody, p);  // the report's are scan frame
  return meta;
}

// The layout's vertex count, faces and parts; the file's vertices mapped to
// the body frame (an STL file lists its triangles in the layout's order, with
// vertices welded by position, so each corner names its layout vertex).
BodyMesh bodyMesh(const PointCloud& cloud, const BodyFileMeta& meta, bool triangleSoup,
                  const std::string& path) {
  BodyMesh mesh;
  mesh.rays = meta.rays;
  mesh.ringsPerPart = meta.ringsPerPart;
  size_t count = 0;
  for (int p = 0; p < kPartCount; ++p) {
    mesh.partOffset[size_t(p)] = int(count);
    count += size_t(meta.ringsPerPart[size_t(p)]) * size_t(meta.rays) + 2;
    mesh.part.resize(count, uint8_t(p));
  }
  mesh.faces = ringMeshFaces(meta.ringsPerPart, meta.rays);
  if (cloud.faces.size() != mesh.faces.size() || (!triangleSoup && cloud.points.size() != count))
    throwBadInput(path, "the mesh does not have the layout its body metadata names (" +
                            std::to_string(count) + " vertices, " + std::to_string(mesh.faces.size()) +
                            " triangles)", "was it edited or re-meshed after ShapeFactor wrote it?");
  if (!triangleSoup && cloud.faces != mesh.faces)
    throwBadInput(path, "the triangles are not those of the ShapeFactor body layout");
  mesh.vertices.resize(count, Vec3::Zero());
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const size_t v = size_t(mesh.faces[f][size_t(c)]);
      const size_t fileVertex = triangleSoup ? size_t(cloud.faces[f][size_t(c)]) : v;
      mesh.vertices[v] = transformed(meta.fileToBody, cloud.points[fileVertex]);
    }
  return mesh;
}

}  // namespace

std::string bodySidecarPath(const std::string& stlPath) { return stlPath + ".json"; }

bool isBodyFile(const std::string& path) {
  const std::string report = legacyReportPath(path);
  return embeddedMeta(path).has_value() || (!report.empty() && std::filesystem::exists(report));
}

void writeBodyFile(const std::string& path, const BodyMesh& mesh, BodyFileMeta meta) {
  const std::string ext = lowerExtension(path);
  if (ext != "ply" && ext != "obj" && ext != "stl")
    throwBadUsage("body files are .ply, .obj or .stl, not '" + path + "'");
  meta.rays = mesh.rays;
  meta.ringsPerPart = mesh.ringsPerPart;
  const Mat4d bodyToFile = meta.fileToBody.inverse();
  PointCloud cloud;
  cloud.points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) cloud.points.push_back(transformed(bodyToFile, v));
  cloud.faces = mesh.faces;
  const std::string record = encodeBodyMeta(meta);
  if (ext == "stl") {
    io::writeTextAtomically(bodySidecarPath(path), record + "\n");
    io::writeStl(path, cloud);
    return;
  }
  cloud.comments.push_back(record);
  if (ext == "obj") {
    io::writeObj(path, cloud);
    return;
  }
  cloud.extra["part"] = std::vector<float>(mesh.part.begin(), mesh.part.end());
  cloud.extraTypes["part"] = "uchar";
  io::writePly(path, cloud);
}

std::optional<BodyFile> readBodyFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throwBadInput(path, "no such file");
  std::optional<BodyFileMeta> meta = embeddedMeta(path);
  if (!meta) meta = reportMeta(path);
  if (!meta) return std::nullopt;
  io::ReadOptions options;
  options.units = io::UnitsChoice::Millimetres;  // body files are always in mm
  options.minPoints = 3;                         // the layout check below decides
  const PointCloud cloud = io::readScan(path, options);
  BodyFile body;
  body.mesh = bodyMesh(cloud, *meta, lowerExtension(path) == "stl", path);
  body.meta = std::move(*meta);
  return body;
}

}  // namespace sf
