#include "ProjectFile.h"

#include "StudioSession.h"
#include "core/Error.h"
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace sf::studio {
namespace {

constexpr const char* kFormat = "shapefactor-studio-project";
constexpr int kVersion = 1;

QJsonValue toJson(const ParameterValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b;
  if (const int* i = std::get_if<int>(&value)) return *i;
  if (const double* d = std::get_if<double>(&value)) return *d;
  return QString::fromStdString(std::get<std::string>(value));
}

std::string toText(const QJsonValue& value) {
  if (value.isBool()) return value.toBool() ? "true" : "false";
  if (value.isDouble()) return QString::number(value.toDouble(), 'g', 17).toStdString();
  return value.toString().toStdString();
}

QJsonObject landmarksJson(const ScanEntry& entry) {
  QJsonObject object;
  for (const auto& [name, p] : entry.manualLandmarks)
    object[QString::fromStdString(name)] = QJsonArray{p.x(), p.y(), p.z()};
  return object;
}

struct LoadedScan {
  QString path;
  std::map<std::string, Vec3> landmarks;
};

struct LoadedProject {
  std::vector<LoadedScan> scans;
  std::map<std::string, std::string> steps;
  std::map<std::string, ParameterSet> parameters;
  int current = 0;
};

[[noreturn]] void fail(const QString& path, const std::string& reason) {
  throwBadInput(path.toStdString(), reason);
}

LoadedProject parseProject(const QJsonObject& root, const StudioSession& session,
                           const QString& path) {
  if (root["format"].toString() != kFormat) fail(path, "not a ShapeFactor studio project");
  if (root["version"].toInt() > kVersion) fail(path, "made by a newer studio (version " +
                                                         std::to_string(root["version"].toInt()) + ")");
  const QDir base = QFileInfo(path).absoluteDir();
  LoadedProject project;
  for (const QJsonValue& value : root["scans"].toArray()) {
    const QJsonObject scan = value.toObject();
    LoadedScan loaded{QDir::cleanPath(base.absoluteFilePath(scan["path"].toString())), {}};
    const QJsonObject marks = scan["manual_landmarks"].toObject();
    for (auto it = marks.begin(); it != marks.end(); ++it) {
      const QJsonArray xyz = it.value().toArray();
      if (xyz.size() != 3) fail(path, "landmark '" + it.key().toStdString() + "' needs [x, y, z]");
      loaded.landmarks[it.key().toStdString()] =
          Vec3(float(xyz[0].toDouble()), float(xyz[1].toDouble()), float(xyz[2].toDouble()));
    }
    project.scans.push_back(std::move(loaded));
  }
  const QJsonObject steps = root["steps"].toObject();
  for (auto it = steps.begin(); it != steps.end(); ++it) {
    const std::string id = it.value().toString().toStdString();
    const Step* step = session.registry().find(id);
    if (!step) fail(path, "step '" + id + "' is not offered by any loaded plugin");
    if (step->info().kind != it.key().toStdString())
      fail(path, "step '" + id + "' is not a '" + it.key().toStdString() + "' step");
    project.steps[it.key().toStdString()] = id;
  }
  const QJsonObject parameters = root["parameters"].toObject();
  for (auto it = parameters.begin(); it != parameters.end(); ++it) {
    const std::string id = it.key().toStdString();
    const Step* step = session.registry().find(id);
    if (!step) fail(path, "parameters for unknown step '" + id + "'");
    const ParameterSchema schema = step->parameters();
    const QJsonObject values = it.value().toObject();
    ParameterSet set;
    for (auto v = values.begin(); v != values.end(); ++v) {
      const auto spec = std::find_if(schema.begin(), schema.end(), [&](const ParameterSpec& s) {
        return s.name == v.key().toStdString();
      });
      if (spec == schema.end()) fail(path, id + " has no parameter '" + v.key().toStdString() + "'");
      try {
        set.set(spec->name, parseParameterValue(*spec, toText(v.value())));
        set.validate(schema, id);
      } catch (const Error& e) {
        fail(path, e.reason());
      }
    }
    project.parameters[id] = set;
  }
  project.current = root["current"].toInt(0);
  return project;
}

}  // namespace

void saveProject(const StudioSession& session, const QString& path) {
  const QDir base = QFileInfo(path).absoluteDir();
  QJsonArray scans;
  for (int i = 0; i < session.scanCount(); ++i) {
    const ScanEntry& entry = session.scan(i);
    QJsonObject scan{{"path", base.relativeFilePath(entry.path)}};
    if (!entry.manualLandmarks.empty()) scan["manual_landmarks"] = landmarksJson(entry);
    scans.append(scan);
  }
  QJsonObject steps, parameters;
  for (const std::string& kind : pipelineKinds()) {
    const std::string id = session.chosenStep(kind);
    if (id.empty()) continue;
    steps[QString::fromStdString(kind)] = QString::fromStdString(id);
    QJsonObject values;
    const ParameterSet& set = session.pipeline().parametersFor(id);
    for (const ParameterSpec& spec : session.registry().get(id).parameters()) {
      auto it = set.values().find(spec.name);
      values[QString::fromStdString(spec.name)] =
          toJson(it != set.values().end() ? it->second : spec.defaultValue);
    }
    parameters[QString::fromStdString(id)] = values;
  }
  const QJsonObject root{{"format", kFormat},      {"version", kVersion},
                         {"scans", scans},         {"steps", steps},
                         {"parameters", parameters}, {"current", session.currentIndex()}};
  QSaveFile file(path);  // atomic: a failed save keeps the old project
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(QJsonDocument(root).toJson()) < 0 || !file.commit())
    fail(path, "cannot write the project: " + file.errorString().toStdString());
}

void loadProject(StudioSession& session, const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) fail(path, "cannot open: " + file.errorString().toStdString());
  QJsonParseError error;
  const QJsonDocument document = QJsonDocument::fromJson(file.readAll(), &error);
  if (error.error != QJsonParseError::NoError || !document.isObject())
    fail(path, "not valid JSON: " + error.errorString().toStdString() + " at byte " +
                   std::to_string(error.offset));
  const LoadedProject project = parseProject(document.object(), session, path);

  session.removeAllScans();
  for (const auto& [kind, id] : project.steps) session.chooseStep(kind, id);
  for (const auto& [id, set] : project.parameters) session.setParameters(id, set);
  QStringList missing;
  for (const LoadedScan& scan : project.scans) {
    const int index = session.addScans({scan.path}, &missing);
    if (index >= 0) session.scan(index).manualLandmarks = scan.landmarks;
  }
  if (session.scanCount() > 0)
    session.setCurrentIndex(std::clamp(project.current, 0, session.scanCount() - 1));
  if (!missing.isEmpty())
    fail(path, "scan(s) not found or not readable: " + missing.join(", ").toStdString());
}

}  // namespace sf::studio
