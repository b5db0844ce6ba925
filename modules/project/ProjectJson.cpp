#include "project/ProjectJson.h"

#include "core/Error.h"
#include "pipeline/StepRegistry.h"
#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sf::project {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QJsonValue toJson(const ParameterValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b;
  if (const int* i = std::get_if<int>(&value)) return *i;
  if (const double* d = std::get_if<double>(&value)) return *d;
  return q(std::get<std::string>(value));
}

// A JSON value as the text parseParameterValue() reads (the CLI's syntax).
std::string toText(const QJsonValue& value) {
  if (value.isBool()) return value.toBool() ? "true" : "false";
  if (value.isDouble()) return QString::number(value.toDouble(), 'g', 17).toStdString();
  return value.toString().toStdString();
}

QJsonObject scanJson(const ProjectScan& scan) {
  QJsonObject object{{"path", q(scan.path)}};
  if (scan.manualLandmarks.empty()) return object;
  QJsonObject marks;
  for (const auto& [name, p] : scan.manualLandmarks) marks[q(name)] = QJsonArray{p.x(), p.y(), p.z()};
  object["manual_landmarks"] = marks;
  return object;
}

// Parsing, with the file name in every error.
class ProjectParser {
public:
  ProjectParser(const std::string& name, const StepRegistry& registry)
      : name_(name), registry_(registry) {}

  StudioProject parse(std::string_view json) const {
    const QJsonObject root = document(json);
    if (root["format"].toString() != kProjectFormat) fail("not a ShapeFactor studio project");
    const int version = root["version"].toInt();
    if (version > kProjectVersion)
      fail("made by a newer studio (version " + std::to_string(version) + ")");
    StudioProject project;
    const QJsonArray scans = root["scans"].toArray();
    for (qsizetype i = 0; i < scans.size(); ++i) project.scans.push_back(scan(scans[i], int(i)));
    const QJsonObject steps = root["steps"].toObject();
    for (auto it = steps.begin(); it != steps.end(); ++it)
      project.steps[it.key().toStdString()] = step(it.key().toStdString(), it.value());
    const QJsonObject parameters = root["parameters"].toObject();
    for (auto it = parameters.begin(); it != parameters.end(); ++it)
      project.parameters[it.key().toStdString()] = parameterSet(it.key().toStdString(), it.value());
    project.current = root["current"].toInt(0);
    return project;
  }

private:
  [[noreturn]] void fail(const std::string& reason) const { throwBadInput(name_, reason); }

  QJsonObject document(std::string_view json) const {
    QJsonParseError error{};
    const QJsonDocument doc =
        QJsonDocument::fromJson(QByteArray(json.data(), qsizetype(json.size())), &error);
    if (error.error != QJsonParseError::NoError)
      fail("not valid JSON: " + error.errorString().toStdString() + " at byte " +
           std::to_string(error.offset));
    if (!doc.isObject()) fail("not valid JSON: the project is not a JSON object");
    return doc.object();
  }

  ProjectScan scan(const QJsonValue& value, int index) const {
    const QJsonObject object = value.toObject();
    if (!object["path"].isString() || object["path"].toString().isEmpty())
      fail("scan " + std::to_string(index + 1) + " has no \"path\"");
    ProjectScan loaded{object["path"].toString().toStdString(), {}};
    const QJsonObject marks = object["manual_landmarks"].toObject();
    for (auto it = marks.begin(); it != marks.end(); ++it)
      loaded.manualLandmarks[it.key().toStdString()] = position(it.key().toStdString(), it.value());
    return loaded;
  }

  Vec3 position(const std::string& landmark, const QJsonValue& value) const {
    const QJsonArray xyz = value.toArray();
    // Stored as float: 1e300 is a finite double but no float (found by fuzz_project).
    const auto finite = [](const QJsonValue& v) {
      return v.isDouble() && std::abs(v.toDouble()) <= double(std::numeric_limits<float>::max());
    };
    if (xyz.size() != 3 || !std::all_of(xyz.begin(), xyz.end(), finite))
      fail("landmark '" + landmark + "' needs [x, y, z] numbers (mm, within float range)");
    return Vec3(float(xyz[0].toDouble()), float(xyz[1].toDouble()), float(xyz[2].toDouble()));
  }

  std::string step(const std::string& kind, const QJsonValue& value) const {
    const std::string id = value.toString().toStdString();
    const Step* found = registry_.find(id);
    if (!found) fail("step '" + id + "' is not offered by any loaded plugin");
    if (found->info().kind != kind) fail("step '" + id + "' is not a '" + kind + "' step");
    return id;
  }

  ParameterSet parameterSet(const std::string& id, const QJsonValue& value) const {
    const Step* found = registry_.find(id);
    if (!found) fail("parameters for unknown step '" + id + "'");
    const ParameterSchema schema = found->parameters();
    const QJsonObject values = value.toObject();
    ParameterSet set;
    for (auto v = values.begin(); v != values.end(); ++v) {
      const std::string name = v.key().toStdString();
      const auto spec = std::find_if(schema.begin(), schema.end(),
                                     [&](const ParameterSpec& s) { return s.name == name; });
      if (spec == schema.end()) fail(id + " has no parameter '" + name + "'");
      try {
        set.set(spec->name, parseParameterValue(*spec, toText(v.value())));
        set.validate(schema, id);
      } catch (const Error& e) {
        fail(e.reason());
      }
    }
    return set;
  }

  const std::string& name_;
  const StepRegistry& registry_;
};

}  // namespace

std::string projectToJson(const StudioProject& project) {
  QJsonArray scans;
  for (const ProjectScan& scan : project.scans) scans.append(scanJson(scan));
  QJsonObject steps, parameters;
  for (const auto& [kind, id] : project.steps) steps[q(kind)] = q(id);
  for (const auto& [id, set] : project.parameters) {
    QJsonObject values;
    for (const auto& [name, value] : set.values()) values[q(name)] = toJson(value);
    parameters[q(id)] = values;
  }
  const QJsonObject root{{"format", kProjectFormat}, {"version", kProjectVersion},
                         {"scans", scans},           {"steps", steps},
                         {"parameters", parameters}, {"current", project.current}};
  return QJsonDocument(root).toJson().toStdString();
}

StudioProject parseProject(std::string_view json, const std::string& nameForErrors,
                           const StepRegistry& registry) {
  return ProjectParser(nameForErrors, registry).parse(json);
}

}  // namespace sf::project
