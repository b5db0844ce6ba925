// `shapefactor measure FILE [--json]`: the tape measures of a scan (through the
// whole pipeline) or of a body mesh written by `process` (with its report).
#include "Command.h"
#include "ScanBatch.h"
#include "core/Error.h"
#include "shapefactor/PopulationBody.h"
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <ostream>

namespace sf::cli {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A body mesh is measured in the frame and with the landmarks of its report;
// stature is the report's (align restores the crown the mesh's cap misses).
Measurements measureBodyMesh(const std::string& meshPath) {
  const shapefactor::PopulationBody body = shapefactor::loadPopulationBody(meshPath);
  Measurements result = body.sizes;
  if (const auto stature = body.reportSizes.get("stature")) result.set("stature", *stature, *stature);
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
