// `shapefactor measure FILE [--json]`: the tape measures of a scan (through the
// whole pipeline) or of a body mesh written by `process` (with its report).
#include "Command.h"
#include "ScanBatch.h"
#include "core/Error.h"
#include "io/ScanReader.h"
#include "measure/Measure.h"
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <filesystem>
#include <ostream>

namespace sf::cli {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Vec3 vec3(const QJsonValue& v) {
  const QJsonArray a = v.toArray();
  return Vec3(float(a[0].toDouble()), float(a[1].toDouble()), float(a[2].toDouble()));
}

// A body mesh needs the scan->body transform and landmarks from its report.
Measurements measureBodyMesh(const std::string& meshPath) {
  const std::string reportPath =
      meshPath.substr(0, meshPath.size() - std::string(".body.ply").size()) + ".report.json";
  QFile f(QString::fromStdString(reportPath));
  if (!f.open(QIODevice::ReadOnly))
    throwBadInput(meshPath, "a body mesh is measured with its report, and " + reportPath +
                                " cannot be read");
  const QJsonObject report = QJsonDocument::fromJson(f.readAll()).object();
  BodyFrame frame;
  const QJsonArray m = report.value("scan_to_body").toArray();
  if (m.size() != 4) throwBadInput(reportPath, "no scan_to_body matrix");
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) frame.scanToBody(r, c) = m[r].toArray()[c].toDouble();
  const PointCloud mesh = io::readScan(meshPath);
  if (mesh.faces.empty() || !mesh.extra.count("part"))
    throwBadInput(meshPath, "not a body mesh (needs faces and a 'part' property)");
  std::vector<Vec3> vertices;
  for (const Vec3& p : mesh.points) vertices.push_back(frame.toBody(p));
  const std::vector<float>& partValues = mesh.extra.at("part");
  const std::vector<uint8_t> parts(partValues.begin(), partValues.end());
  const QJsonObject lmJson = report.value("landmarks").toObject();
  Landmarks lm;
  lm.leftArmpit.position = frame.toBody(vec3(lmJson.value("left_armpit")));
  lm.rightArmpit.position = frame.toBody(vec3(lmJson.value("right_armpit")));
  lm.crotch.position = frame.toBody(vec3(lmJson.value("crotch")));
  lm.neck.position = frame.toBody(vec3(lmJson.value("neck")));
  lm.valid = lmJson.contains("crotch");
  Measurements result = measureMesh(vertices, mesh.faces, parts, &lm);
  if (const double stature = report.value("stature_estimate").toDouble(); stature > 0)
    result.set("stature", stature, stature);
  return result;
}

Measurements measureScan(CommandContext& ctx, const std::string& scan) {
  Pipeline pipeline(ctx.registry());
  BodyState state;
  state.scan.sourcePath = scan;
  pipeline.run(state);
  for (const std::string& w : state.warnings) ctx.err() << "warning: " << w << "\n";
  return *state.measurements;
}

class MeasureCommand : public Command {
public:
  std::string name() const override { return "measure"; }
  std::string summary() const override { return "tape measures of a scan or a body mesh"; }
  std::string help() const override {
    return "usage: shapefactor measure FILE [--json]\n"
           "  FILE    a scan (runs the whole pipeline) or a <stem>.body.ply from `process`\n"
           "          (measured with the landmarks and frame of its <stem>.report.json)\n"
           "  --json  print {\"file\", \"measurements\": {name: mm}, \"levels\": {name: mm}}\n";
  }
  int run(CommandContext& ctx) const override {
    ArgumentList& args = ctx.args();
    const bool json = args.flag("--json");
    const std::vector<std::string> files = args.positionals();
    args.finish();
    if (files.size() != 1) throwBadUsage("measure takes exactly one file");
    const std::string& file = files.front();
    const Measurements m =
        endsWith(file, ".body.ply") ? measureBodyMesh(file) : measureScan(ctx, file);
    if (json) {
      QJsonObject values, levels;
      for (const auto& [k, v] : m.values) values[QString::fromStdString(k)] = v;
      for (const auto& [k, v] : m.levels) levels[QString::fromStdString(k)] = v;
      const QJsonObject root{{"file", QString::fromStdString(file)},
                             {"measurements", values}, {"levels", levels}};
      ctx.out() << QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
      return 0;
    }
    for (const auto& [k, v] : m.values) {
      char line[128];
      const auto level = m.levels.find(k);
      std::snprintf(line, sizeof line, "%-20s %8.1f mm", k.c_str(), v);
      ctx.out() << line;
      if (level != m.levels.end() && k.find("height") == std::string::npos && k != "stature")
        ctx.out() << "   at height " << int(level->second + 0.5) << " mm";
      ctx.out() << "\n";
    }
    return 0;
  }
};

}  // namespace

std::unique_ptr<Command> makeMeasureCommand() { return std::make_unique<MeasureCommand>(); }

}  // namespace sf::cli
