// `shapefactor fit BODY_OR_SCAN... --sizes bust,waist --out MODEL.ply`.
#include "BodyMeshFile.h"
#include "Command.h"
#include "core/Error.h"
#include "shapefactor/FitAccumulator.h"
#include "shapefactor/LeaveOneOut.h"
#include "shapefactor/ModelFile.h"
#include <ostream>

namespace sf::cli {
namespace {

using namespace sf::shapefactor;

class FitCommand : public Command {
public:
  std::string name() const override { return "fit"; }
  std::string summary() const override {
    return "population of bodies -> shape-factor model (MODEL.ply + MODEL.json)";
  }
  std::string help() const override {
    return "usage: shapefactor fit BODY_OR_SCAN... --sizes bust,waist[,hip,stature] --out MODEL.ply\n"
           "  inputs: <stem>.body.ply (with <stem>.report.json beside it) or scans (processed first)\n"
           "  --sizes LIST            sizes the model is driven by (any measured size name)\n"
           "  --mode paper|joint      paper: one slope per size; joint (default): multivariate fit\n"
           "  --reference mean|STEM   reference body: the population mean (default) or a member\n"
           "  --ridge X               joint mode: ridge term added to the size variances, mm^2\n"
           "  --work DIR              where processed scans' bodies go (default: a temp folder)\n"
           "  --out MODEL.ply         the model; its sidecar MODEL.json goes beside it\n"
           "Sizes are measured on the body meshes (docs/model-file.md). Format: docs/model-file.md.\n";
  }

  int run(CommandContext& ctx) const override {
    ArgumentList& args = ctx.args();
    const auto sizesText = args.option("--sizes");
    const auto out = args.option("--out");
    FitOptions fit;
    if (auto mode = args.option("--mode")) fit.mode = parseFitMode(*mode);
    if (auto ref = args.option("--reference")) fit.reference = *ref;
    if (auto ridge = args.option("--ridge")) fit.ridge = parseNumber(*ridge, "--ridge");
    const std::string work = args.option("--work").value_or("");
    const std::vector<std::string> inputs = args.positionals();
    args.finish();
    if (inputs.empty()) throwBadUsage("fit needs body meshes or scans");
    if (!sizesText) throwBadUsage("fit needs --sizes, e.g. --sizes bust,waist");
    if (!out) throwBadUsage("fit needs --out MODEL.ply");
    const std::vector<std::string> sizes = parseSizeList(*sizesText);

    const std::vector<PopulationBody> bodies = loadBodies(ctx, inputs, work);
    const Model model = fitBodies(bodies, sizes, fit);
    writeModel(*out, model);
    printSummary(ctx.out(), model, *out);
    return 0;
  }

private:
  static void printSummary(std::ostream& out, const Model& model, const std::string& path) {
    const ModelData& d = model.data();
    out << "model " << path << " (+ " << modelSidecarPath(path) << "): " << fitModeName(d.mode)
        << " mode, " << d.population.count << " bodies, reference " << d.reference << ", "
        << model.vertexCount() << " vertices\n";
    out << "size        g_ref     min      max     mean |r| mm/mm  mean R^2\n";
    out.setf(std::ios::fixed);
    out.precision(1);
    for (size_t k = 0; k < d.sizes.size(); ++k) {
      const std::vector<float> mag = model.factorMagnitude(d.sizes[k]);
      const std::vector<float> r2 = model.r2(d.sizes[k]);
      double m = 0, r = 0;
      for (size_t v = 0; v < mag.size(); ++v) m += mag[v] / double(mag.size()), r += r2[v] / double(r2.size());
      out << d.sizes[k] << std::string(10 - std::min<size_t>(9, d.sizes[k].size()), ' ') << d.gRef[k]
          << "  " << d.population.min[k] << "  " << d.population.max[k];
      out.precision(3);
      out << "   " << m << "        " << r << "\n";
      out.precision(1);
    }
    double rms = 0, r2 = 0;
    const std::vector<float> res = model.residualRms(), r2f = model.r2Fit();
    for (size_t v = 0; v < res.size(); ++v) rms += res[v] / double(res.size()), r2 += r2f[v] / double(res.size());
    out.precision(2);
    out << "per-vertex fit: mean residual RMS " << rms << " mm, mean R^2 " << r2 << "\n";
  }
};

}  // namespace

std::unique_ptr<Command> makeFitCommand() { return std::make_unique<FitCommand>(); }

}  // namespace sf::cli
