// `shapefactor measure FILE [--json]`: the tape measures of a body file (what
// process, morph, grade or the Studio wrote: the same numbers they gave) or of a
// scan (through the whole pipeline).
#include "Command.h"
#include "ScanBatch.h"
#include "core/Error.h"
#include "shapefactor/BodyFile.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <ostream>

namespace sf::cli {
namespace {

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
           "  FILE    a body file (.ply/.obj/.stl written by process, morph, grade or the\n"
           "          Studio: measured at its carried levels and landmarks, so it reads what\n"
           "          they reported) or a scan (runs the whole pipeline)\n"
           "  --json  print {\"file\", \"measurements\": {name: mm}, \"levels\": {name: mm}}\n";
  }
  int run(CommandContext& ctx) const override {
    ArgumentList& args = ctx.args();
    const bool json = args.flag("--json");
    const std::vector<std::string> files = args.positionals();
    args.finish();
    if (files.size() != 1) throwBadUsage("measure takes exactly one file");
    const std::string& file = files.front();
    const std::optional<BodyFile> body = readBodyFile(file);
    const Measurements m = body ? shapefactor::measureBodyFile(*body, file) : measureScan(ctx, file);
    if (json) {
      QJsonObject values, levels;
      for (const auto& [k, v] : m.values) values[QString::fromStdString(k)] = v;
      for (const auto& [k, v] : m.levels) levels[QString::fromStdString(k)] = v;
      QJsonArray fromScan;
      for (const std::string& name : m.fromScan) fromScan.append(QString::fromStdString(name));
      const QJsonObject root{{"file", QString::fromStdString(file)},
                             {"measurements", values}, {"levels", levels}, {"from_scan", fromScan}};
      ctx.out() << QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
      return 0;
    }
    for (const auto& [k, v] : m.values) {
      char line[128];
      const auto level = m.levels.find(k);
      std::snprintf(line, sizeof line, "%-20s %8.1f %s", k.c_str(), v, unitOf(k));
      ctx.out() << line;
      if (level != m.levels.end() && levelIsInformative(k))
        ctx.out() << "   at height " << int(level->second + 0.5) << " mm";
      ctx.out() << "\n";
    }
    return 0;
  }
};

}  // namespace

std::unique_ptr<Command> makeMeasureCommand() { return std::make_unique<MeasureCommand>(); }

}  // namespace sf::cli
