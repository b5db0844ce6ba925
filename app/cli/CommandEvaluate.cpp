// `shapefactor evaluate BODY_OR_SCAN... --sizes ... [--mode ...]`: leave-one-out.
#include "BodyMeshFile.h"
#include "Command.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "shapefactor/LeaveOneOut.h"
#include "shapefactor/SurfaceDistance.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <filesystem>
#include <ostream>

namespace sf::cli {
namespace {

using namespace sf::shapefactor;

QJsonObject sizesJson(const std::map<std::string, double>& sizes) {
  QJsonObject o;
  for (const auto& [name, value] : sizes) o[QString::fromStdString(name)] = value;
  return o;
}

QJsonObject errorsJson(const VertexErrors& e) {
  return {{"mean_mm", e.mean}, {"p95_mm", e.p95}, {"max_mm", e.max}};
}

// "f001.scan" -> "<dir>/f001.mesh.ply".
std::string truthFileFor(const std::string& dir, const std::string& bodyName) {
  return dir + "/" + bodyName.substr(0, bodyName.find('.')) + ".mesh.ply";
}

class EvaluateCommand : public Command {
public:
  std::string name() const override { return "evaluate"; }
  std::string summary() const override {
    return "leave-one-out: fit on the others, morph to the left-out sizes, vertex errors";
  }
  std::string help() const override {
    return "usage: shapefactor evaluate BODY_OR_SCAN... --sizes LIST [options]\n"
           "  --sizes LIST          sizes to fit and morph to, e.g. bust,waist,hip,stature\n"
           "  --mode paper|joint    fit mode (default joint)\n"
           "  --ridge X             joint mode ridge term, mm^2\n"
           "  --baseline            also the baseline: mean body scaled to the body's stature\n"
           "  --closed-loop         morph with the closed loop (sizes met within 0.1 mm)\n"
           "  --truth DIR           also the mean distance of each morph to DIR/<id>.mesh.ply\n"
           "                        (clean ground-truth surface in the scan frame)\n"
           "  --work DIR            where processed scans' bodies go\n"
           "  --json OUT            per-body and mean results as JSON\n";
  }

  int run(CommandContext& ctx) const override {
    ArgumentList& args = ctx.args();
    const auto sizesText = args.option("--sizes");
    EvaluationOptions opt;
    if (auto mode = args.option("--mode")) opt.fit.mode = parseFitMode(*mode);
    if (auto ridge = args.option("--ridge")) opt.fit.ridge = parseNumber(*ridge, "--ridge");
    opt.baseline = args.flag("--baseline");
    opt.morph.closedLoop = args.flag("--closed-loop");
    const auto truth = args.option("--truth");
    const auto json = args.option("--json");
    const std::string work = args.option("--work").value_or("");
    const std::vector<std::string> inputs = args.positionals();
    args.finish();
    if (!sizesText) throwBadUsage("evaluate needs --sizes, e.g. --sizes bust,waist,hip,stature");
    opt.sizes = parseSizeList(*sizesText);
    if (truth && !std::filesystem::is_directory(*truth)) throwBadUsage("--truth needs a directory: " + *truth);

    const std::vector<PopulationBody> bodies = loadBodies(ctx, inputs, work);
    std::vector<double> truthModel(bodies.size(), -1), truthBaseline(bodies.size(), -1);
    if (truth)
      opt.inspect = [&](size_t i, const MorphedBody& morph, const std::vector<Vec3>& baseline) {
        const SurfaceDistance surface(truthFileFor(*truth, bodies[i].name), bodies[i].scanToBody);
        truthModel[i] = surface.meanDistance(morph.vertices);
        if (!baseline.empty()) truthBaseline[i] = surface.meanDistance(baseline);
      };
    const Evaluation result = leaveOneOut(bodies, opt);
    print(ctx.out(), result, opt, truthModel, truthBaseline);
    if (json) io::writeTextAtomically(*json, resultJson(result, opt, truthModel, truthBaseline));
    return 0;
  }

private:
  static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x / double(v.size());
    return s;
  }

  static void print(std::ostream& out, const Evaluation& r, const EvaluationOptions& opt,
                    const std::vector<double>& truthModel, const std::vector<double>& truthBaseline) {
    const bool truth = !truthModel.empty() && truthModel.front() >= 0;
    char line[256];
    out << "leave-one-out, " << fitModeName(opt.fit.mode) << " mode, " << r.bodies.size() << " bodies\n";
    out << "body          mean mm   p95 mm   max gap mm" << (opt.baseline ? "   baseline mean/p95" : "")
        << (truth ? "   to truth mm" : "") << "\n";
    for (size_t i = 0; i < r.bodies.size(); ++i) {
      const BodyEvaluation& e = r.bodies[i];
      std::snprintf(line, sizeof line, "%-12s %8.2f %8.2f %10.2f", e.name.c_str(), e.model.mean,
                    e.model.p95, e.maxSizeGap);
      out << line;
      if (opt.baseline) {
        std::snprintf(line, sizeof line, "   %8.2f / %6.2f", e.baseline.mean, e.baseline.p95);
        out << line;
      }
      if (truth) {
        std::snprintf(line, sizeof line, "   %6.2f", truthModel[i]);
        out << line;
        if (opt.baseline) {
          std::snprintf(line, sizeof line, " (baseline %.2f)", truthBaseline[i]);
          out << line;
        }
      }
      out << "\n";
    }
    std::snprintf(line, sizeof line, "mean vertex error %.2f mm, mean p95 %.2f mm", r.meanError, r.meanP95);
    out << line;
    if (opt.baseline) {
      std::snprintf(line, sizeof line, "; baseline %.2f mm (p95 %.2f)", r.meanBaseline, r.meanBaselineP95);
      out << line;
    }
    out << "\n";
    if (truth) {
      std::snprintf(line, sizeof line, "mean distance to the ground-truth surface %.2f mm", mean(truthModel));
      out << line;
      if (opt.baseline) {
        std::snprintf(line, sizeof line, "; baseline %.2f mm", mean(truthBaseline));
        out << line;
      }
      out << "\n";
    }
    out << "mean |achieved - target| per size:";
    for (const auto& [name, gap] : r.meanAbsSizeGap) {
      std::snprintf(line, sizeof line, " %s %.2f mm", name.c_str(), gap);
      out << line;
    }
    out << "\n";
  }

  static std::string resultJson(const Evaluation& r, const EvaluationOptions& opt,
                                const std::vector<double>& truthModel,
                                const std::vector<double>& truthBaseline) {
    QJsonArray bodies, sizes;
    for (const std::string& s : opt.sizes) sizes.append(QString::fromStdString(s));
    for (size_t i = 0; i < r.bodies.size(); ++i) {
      const BodyEvaluation& e = r.bodies[i];
      QJsonObject b{{"name", QString::fromStdString(e.name)}, {"vertex_error", errorsJson(e.model)},
                    {"target", sizesJson(e.target)},        {"achieved", sizesJson(e.achieved)},
                    {"max_size_gap_mm", e.maxSizeGap}};
      if (opt.baseline) b["baseline_vertex_error"] = errorsJson(e.baseline);
      if (truthModel[i] >= 0) b["truth_distance_mm"] = truthModel[i];
      if (truthBaseline[i] >= 0) b["baseline_truth_distance_mm"] = truthBaseline[i];
      bodies.append(b);
    }
    QJsonObject root{{"mode", fitModeName(opt.fit.mode)},
                     {"sizes", sizes},
                     {"ridge", opt.fit.ridge},
                     {"closed_loop", opt.morph.closedLoop},
                     {"bodies", bodies},
                     {"mean_vertex_error_mm", r.meanError},
                     {"mean_p95_mm", r.meanP95},
                     {"mean_abs_size_gap_mm", sizesJson(r.meanAbsSizeGap)}};
    if (opt.baseline) {
      root["baseline_mean_vertex_error_mm"] = r.meanBaseline;
      root["baseline_mean_p95_mm"] = r.meanBaselineP95;
    }
    if (!truthModel.empty() && truthModel.front() >= 0) root["mean_truth_distance_mm"] = mean(truthModel);
    if (!truthBaseline.empty() && truthBaseline.front() >= 0)
      root["baseline_mean_truth_distance_mm"] = mean(truthBaseline);
    return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
  }
};

}  // namespace

std::unique_ptr<Command> makeEvaluateCommand() { return std::make_unique<EvaluateCommand>(); }

}  // namespace sf::cli
