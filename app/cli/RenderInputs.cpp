#include "RenderInputs.h"

#include "Command.h"
#include "core/Measurements.h"
#include "core/Error.h"
#include "io/ScanReader.h"
#include "mesh/MeshDistance.h"
#include "pipeline/Pipeline.h"
#include "render/HeatmapView.h"
#include "render/MorphView.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <filesystem>

namespace sf::cli {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "<dir>/<stem>.body.ply" -> "<dir>/<stem>.report.json" (what `process` writes).
std::string siblingReport(const std::string& meshPath) {
  if (!endsWith(meshPath, ".body.ply")) return {};
  return meshPath.substr(0, meshPath.size() - 9) + ".report.json";
}

// scan_to_body of a report, or nullopt if the file is absent.
std::optional<Mat4d> readScanToBody(const std::string& reportPath) {
  QFile file(QString::fromStdString(reportPath));
  if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
  const QJsonArray rows = QJsonDocument::fromJson(file.readAll()).object()["scan_to_body"].toArray();
  if (rows.size() != 4) throwBadInput(reportPath, "no 4x4 'scan_to_body' matrix");
  Mat4d m;
  for (int r = 0; r < 4; ++r) {
    const QJsonArray row = rows[r].toArray();
    if (row.size() != 4) throwBadInput(reportPath, "'scan_to_body' rows need 4 numbers");
    for (int c = 0; c < 4; ++c) m(r, c) = row[c].toDouble();
  }
  return m;
}

bool isMeshView(render::ViewKind v) {
  return v == render::ViewKind::Heatmap || v == render::ViewKind::Morph;
}

}  // namespace

RenderScene::RenderScene(RenderRequest request, CommandContext& context)
    : request_(std::move(request)) {
  if (!std::filesystem::is_regular_file(request_.file)) throwBadInput(request_.file, "no such file");
  const bool meshFile = isMeshView(request_.view) &&
                        (endsWith(request_.file, ".body.ply") || !io::readScan(request_.file).faces.empty());
  if (meshFile) loadBodyMesh();
  else loadScan(context);
  if (request_.view == render::ViewKind::Heatmap) chooseHeatmapField();
}

void RenderScene::loadScan(CommandContext& context) {
  Pipeline pipeline(context.registry());
  state_.name = std::filesystem::path(request_.file).stem().string();
  state_.scan.sourcePath = request_.file;
  pipeline.run(state_);
  if (!state_.mesh) throwBadInput(request_.file, "the pipeline made no body mesh");
  meshVertices_ = state_.mesh->vertices;
  meshFaces_ = state_.mesh->faces;
  meshFields_["part"] = std::vector<float>(state_.mesh->part.begin(), state_.mesh->part.end());
  if (request_.view == render::ViewKind::Cloud &&
      request_.colourBy == render::CloudColoring::Distance)
    distances_ = MeshDistance(meshVertices_, meshFaces_).distances(state_.bodyPoints);
}

void RenderScene::loadBodyMesh() {
  PointCloud mesh = io::readScan(request_.file);
  if (mesh.faces.empty()) throwBadInput(request_.file, "not a mesh (no faces)");
  const std::string report = request_.reportPath.empty() ? siblingReport(request_.file) : request_.reportPath;
  const std::optional<Mat4d> scanToBody = report.empty() ? std::nullopt : readScanToBody(report);
  if (!request_.reportPath.empty() && !scanToBody) throwBadInput(report, "cannot read the report");
  BodyFrame frame;
  if (scanToBody) frame.scanToBody = *scanToBody;  // else: the mesh is in the body frame already
  meshVertices_.reserve(mesh.points.size());
  for (const Vec3& p : mesh.points) meshVertices_.push_back(frame.toBody(p));
  meshFaces_ = std::move(mesh.faces);
  meshFields_ = std::move(mesh.extra);
}

namespace {

// Area-weighted vertex normals (outward for the consistently wound body meshes).
std::vector<Vec3> vertexNormals(const std::vector<Vec3>& v, const std::vector<Triangle>& faces) {
  std::vector<Vec3> n(v.size(), Vec3::Zero());
  for (const Triangle& f : faces) {
    if (size_t(f[0]) >= v.size() || size_t(f[1]) >= v.size() || size_t(f[2]) >= v.size()) continue;
    const Vec3 area = (v[size_t(f[1])] - v[size_t(f[0])]).cross(v[size_t(f[2])] - v[size_t(f[0])]);
    for (int32_t i : f) n[size_t(i)] += area;
  }
  for (Vec3& x : n) x.normalize();
  return n;
}

}  // namespace

// Fields of a model file (docs/model-file.md): "factor" = |r_<size>|,
// "factor_normal" = r_<size> . n (signed, outward +), "r2" = r2_<size> with a
// size (the model's own R^2 without); any other name is a per-vertex property.
void RenderScene::chooseHeatmapField() {
  const std::string& size = request_.sizeName;
  std::string field = request_.field.empty() && !size.empty() ? "factor" : request_.field;
  if (field.empty())
    throwBadUsage("render --view heatmap needs --field NAME (a per-vertex property, 'height', "
                  "or with --size-name SIZE of a model: factor, factor_normal, r2)");
  auto property = [&](const std::string& name) -> const std::vector<float>& {
    const auto it = meshFields_.find(name);
    if (it != meshFields_.end()) return it->second;
    std::string known = "height";
    for (const auto& [n, values] : meshFields_) known += ", " + n;
    throwBadInput(request_.file, "no per-vertex field '" + name + "'", "fields: " + known);
  };
  std::string title = field;
  if (field == "height") {
    for (const Vec3& v : meshVertices_) heatmapValues_.push_back(v.z());
    heatmapUnit_ = "mm";
  } else if ((field == "factor" || field == "factor_normal") && !size.empty()) {
    const std::vector<float>& x = property("r_" + size + "_x");
    const std::vector<float>& y = property("r_" + size + "_y");
    const std::vector<float>& z = property("r_" + size + "_z");
    const std::vector<Vec3> normals =
        field == "factor_normal" ? vertexNormals(meshVertices_, meshFaces_) : std::vector<Vec3>{};
    for (size_t i = 0; i < x.size() && i < meshVertices_.size(); ++i) {
      const Vec3 r(x[i], y[i], z[i]);
      heatmapValues_.push_back(normals.empty() ? r.norm() : r.dot(normals[i]));
    }
    title = size + (field == "factor" ? " factor |r|" : " factor along normal");
    heatmapUnit_ = std::string("mm/") + unitOf(size);
  } else if (field == "r2" && !size.empty()) {
    heatmapValues_ = property("r2_" + size);
    title = "R^2 of " + size;
  } else {
    heatmapValues_ = property(field);
    if (field == "resid_rms") heatmapUnit_ = "mm";
  }
  request_.field = title;
}

render::SceneBuilder RenderScene::builder() const {
  return [this](vtkRenderer* renderer) { addView(renderer); };
}

void RenderScene::addView(vtkRenderer* renderer) const {
  switch (request_.view) {
    case render::ViewKind::Cloud: {
      render::CloudViewInput in;
      in.points = &state_.bodyPoints;
      in.parts = state_.labels ? &state_.labels->labels : nullptr;
      in.distances = distances_.empty() ? nullptr : &distances_;
      in.landmarks = state_.landmarks ? &*state_.landmarks : nullptr;
      std::vector<Vec3> removed;
      if (state_.cleaning && request_.showRemoved) {
        removed = render::removedPointsShown(*state_.cleaning, state_.frame ? &*state_.frame : nullptr);
        in.removed = &removed;
      }
      render::CloudViewOptions options;
      options.coloring = request_.colourBy;
      options.showRemoved = request_.showRemoved;
      options.showLandmarkNames = request_.showLandmarkNames;
      render::addCloudView(renderer, in, options);
      break;
    }
    case render::ViewKind::Contours: {
      render::ContoursViewInput in;
      in.rings = state_.rings ? &*state_.rings : nullptr;
      in.contours = state_.contours ? &*state_.contours : nullptr;
      in.bodyPoints = &state_.bodyPoints;
      render::ContoursViewOptions options;
      options.highlight = request_.highlight;
      render::addContoursView(renderer, in, options);
      break;
    }
    case render::ViewKind::Heatmap: {
      render::HeatmapViewInput in{&meshVertices_, &meshFaces_, &heatmapValues_, request_.field,
                                  heatmapUnit_};
      render::addHeatmapView(renderer, in);
      break;
    }
    case render::ViewKind::Morph: {
      render::MorphViewInput in;
      in.vertices = &meshVertices_;
      in.faces = &meshFaces_;
      in.title = std::filesystem::path(request_.file).filename().string();
      render::addMorphView(renderer, in);
      break;
    }
  }
}

}  // namespace sf::cli
