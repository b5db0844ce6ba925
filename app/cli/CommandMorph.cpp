// `shapefactor morph MODEL --set bust=920 --set waist=700 --out FILE.(ply|obj|stl)`.
#include "BodyMeshFile.h"
#include "Command.h"
#include "core/Error.h"
#include "core/Measurements.h"
#include "io/AtomicFile.h"
#include "shapefactor/BodyFile.h"
#include "shapefactor/ModelFile.h"
#include "shapefactor/Morpher.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace sf::cli {
namespace {

using namespace sf::shapefactor;

std::string extensionOf(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

QJsonObject sizesJson(const std::map<std::string, double>& sizes) {
  QJsonObject o;
  for (const auto& [name, value] : sizes) o[QString::fromStdString(name)] = value;
  return o;
}

class MorphCommand : public Command {
public:
  std::string name() const override { return "morph"; }
  std::string summary() const override { return "model + requested sizes -> new body, re-measured"; }
  std::string help() const override {
    return "usage: shapefactor morph MODEL.ply --set SIZE=VALUE [--set ...] --out FILE.(ply|obj|stl)\n"
           "  --set SIZE=VALUE     a requested size (any of the model's sizes); others stay at g_ref\n"
           "  --predict-unset   unset sizes follow the population's size regression instead\n"
           "  --closed-loop     adjust the model inputs until every requested size is met (0.1 mm)\n"
           "  --json OUT        requested, inputs, achieved and warnings as JSON\n"
           "The body is written in the model's body frame (mm, Z up, floor z=0), with its\n"
           "levels and landmarks, so `shapefactor measure FILE` reads the achieved sizes.\n"
           "Prints requested vs achieved sizes (measured again on the morph).\n";
  }

  int run(CommandContext& ctx) const override {
    ArgumentList& args = ctx.args();
    const std::vector<std::string> sets = args.options("--set");
    const auto out = args.option("--out");
    const auto json = args.option("--json");
    MorphOptions options;
    options.closedLoop = args.flag("--closed-loop");
    options.predictUnset = args.flag("--predict-unset");
    const std::vector<std::string> positionals = args.positionals();
    args.finish();
    if (positionals.size() != 1) throwBadUsage("morph needs exactly one MODEL.ply");
    if (!out) throwBadUsage("morph needs --out FILE.(ply|obj|stl)");
    if (sets.empty()) throwBadUsage("morph needs at least one --set SIZE=VALUE");
    extensionCheck(*out);

    const Model model = readModel(positionals.front());
    std::map<std::string, double> requested;
    for (const std::string& s : sets) {
      const size_t eq = s.find('=');
      if (eq == std::string::npos || eq == 0) throwBadUsage("--set needs SIZE=VALUE, got '" + s + "'");
      requested[s.substr(0, eq)] = parseNumber(s.substr(eq + 1), "--set " + s.substr(0, eq));
    }
    const MorphOutcome outcome = morphToSizes(model, requested, options);
    writeMorphFile(*out, model, outcome.body);
    print(ctx, model, outcome, options);
    if (json) io::writeTextAtomically(*json, outcomeJson(outcome, options));
    return 0;
  }

private:
  static void extensionCheck(const std::string& path) {
    const std::string ext = extensionOf(path);
    if (ext != "ply" && ext != "obj" && ext != "stl")
      throwBadUsage("morph writes .ply, .obj or .stl, not '" + path + "'");
  }

  static void print(CommandContext& ctx, const Model& model, const MorphOutcome& o,
                    const MorphOptions& options) {
    for (const std::string& w : o.warnings) ctx.err() << "warning: " << w << "\n";
    std::ostream& out = ctx.out();
    out.setf(std::ios::fixed);
    out.precision(1);
    out << "size        requested    input  achieved    gap   (" << fitModeName(model.mode()) << " mode"
        << (options.closedLoop ? ", closed loop" : "") << ")\n";
    for (const std::string& name : model.sizes()) {
      const auto req = o.requested.find(name);
      const auto ach = o.achieved.find(name);
      out << name << std::string(12 - std::min<size_t>(11, name.size()), ' ');
      if (req != o.requested.end()) out << pad(req->second) << "  ";
      else out << (std::find(o.predicted.begin(), o.predicted.end(), name) != o.predicted.end()
                       ? " predicted  " : "   at g_ref  ");
      out << pad(o.inputs.at(name));
      out << (ach != o.achieved.end() ? pad(ach->second) : std::string("       n/a"));
      if (req != o.requested.end() && ach != o.achieved.end()) out << pad(ach->second - req->second);
      out << "  " << unitOf(name) << "\n";
    }
    const bool allMm = std::all_of(model.sizes().begin(), model.sizes().end(),
                                   [](const std::string& s) { return std::string(unitOf(s)) == "mm"; });
    out.precision(2);
    out << "max gap " << o.maxGap << (allMm ? " mm" : " (in each size's unit)");
    if (options.closedLoop) out << " after " << o.iterations << " extra measurements";
    out << "\n";
  }

  static std::string pad(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%9.1f", v);
    return text;
  }

  static std::string outcomeJson(const MorphOutcome& o, const MorphOptions& options) {
    QJsonArray warnings, predicted;
    for (const std::string& w : o.warnings) warnings.append(QString::fromStdString(w));
    for (const std::string& p : o.predicted) predicted.append(QString::fromStdString(p));
    const QJsonObject root{{"requested", sizesJson(o.requested)}, {"inputs", sizesJson(o.inputs)},
                           {"achieved", sizesJson(o.achieved)},   {"predicted", predicted},
                           {"closed_loop", options.closedLoop},   {"iterations", o.iterations},
                           {"max_gap_mm", o.maxGap},              {"warnings", warnings}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
  }
};

}  // namespace

std::unique_ptr<Command> makeMorphCommand() { return std::make_unique<MorphCommand>(); }

}  // namespace sf::cli
