// `shapefactor fit BODY_OR_SCAN... --sizes bust,waist --out MODEL.ply`, and the
// split fit: `--partial SHARD.acc` per part of the population, then
// `fit --merge SHARD.acc... --out MODEL.ply` (docs/scale.md).
#include "BodyMeshFile.h"
#include "Command.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "shapefactor/FitAccumulator.h"
#include "shapefactor/FitShard.h"
#include "shapefactor/LeaveOneOut.h"
#include "shapefactor/ModelFile.h"
#include <optional>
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
           "       shapefactor fit BODY_OR_SCAN... --sizes ... --partial SHARD.acc   (one part of a split fit)\n"
           "       shapefactor fit --merge SHARD.acc... --out MODEL.ply               (the split fit's model)\n"
           "  inputs: <stem>.body.ply (with <stem>.report.json beside it) or scans (processed first)\n"
           "  --sizes LIST            sizes the model is driven by (any measured size name)\n"
           "  --mode paper|joint      paper: one slope per size; joint (default): multivariate fit\n"
           "  --reference mean|STEM   reference body: the population mean (default) or a member\n"
           "  --ridge X               joint mode: ridge term added to the size variances, mm^2\n"
           "  --work DIR              where processed scans' bodies go (default: a temp folder)\n"
           "  --out MODEL.ply         the model; its sidecar MODEL.json goes beside it\n"
           "  --partial SHARD.acc     write the accumulated sums of these bodies instead of a model\n"
           "  --merge                 the inputs are shards (same sizes, options and mesh layout, no\n"
           "                          body twice): writes the model one fit over all their bodies gives\n"
           "Sizes are measured on the body meshes (docs/model-file.md). Format: docs/model-file.md;\n"
           "shards and running the split fit on a cluster: docs/scale.md.\n";
  }

  int run(CommandContext& ctx) const override {
    ArgumentList& args = ctx.args();
    return args.flag("--merge") ? runMerge(ctx) : runFit(ctx);
  }

private:
  static int runFit(CommandContext& ctx) {
    ArgumentList& args = ctx.args();
    const auto sizesText = args.option("--sizes");
    const auto out = args.option("--out");
    const auto partial = args.option("--partial");
    FitOptions fit;
    if (auto mode = args.option("--mode")) fit.mode = parseFitMode(*mode);
    if (auto ref = args.option("--reference")) fit.reference = *ref;
    if (auto ridge = args.option("--ridge")) fit.ridge = parseNumber(*ridge, "--ridge");
    const std::string work = args.option("--work").value_or("");
    const std::vector<std::string> inputs = args.positionals();
    args.finish();
    if (inputs.empty()) throwBadUsage("fit needs body meshes or scans");
    if (!sizesText) throwBadUsage("fit needs --sizes, e.g. --sizes bust,waist");
    if (out && partial) throwBadUsage("fit takes --out MODEL.ply or --partial SHARD.acc, not both");
    if (!out && !partial) throwBadUsage("fit needs --out MODEL.ply (or --partial SHARD.acc for a split fit)");
    if (fit.ridge < 0) throwBadUsage("the ridge parameter must be >= 0");
    const std::string target = out ? *out : *partial;
    for (const std::string& input : inputs) io::ensureNotSameFile(input, target);

    const FitAccumulator sums = accumulate(ctx, inputs, work, parseSizeList(*sizesText), fit);
    if (partial) {
      FitShard(sums, fit).write(*partial);
      ctx.out() << "shard " << *partial << ": " << sums.count() << " bodies, " << sums.pointCount()
                << " points" << (sums.hasReferenceBody() ? ", with the reference body" : "")
                << "\nmerge the shards with: shapefactor fit --merge SHARD.acc... --out MODEL.ply\n";
      return 0;
    }
    const Model model = sums.solve(fit);
    writeModel(*out, model);
    printSummary(ctx.out(), model, *out);
    return 0;
  }

  static int runMerge(CommandContext& ctx) {
    ArgumentList& args = ctx.args();
    const auto out = args.option("--out");
    for (const char* option : {"--sizes", "--mode", "--reference", "--ridge", "--work", "--partial"})
      if (args.option(option))
        throwBadUsage(std::string("fit --merge takes no ") + option,
                      "sizes and fit options are those of the --partial runs, stored in the shards");
    const std::vector<std::string> shards = args.positionals();
    args.finish();
    if (shards.empty()) throwBadUsage("fit --merge needs shard files (from fit --partial)");
    if (!out) throwBadUsage("fit --merge needs --out MODEL.ply");
    for (const std::string& shard : shards) io::ensureNotSameFile(shard, *out);
    const FitShard all = FitShard::readAndMerge(shards);
    const Model model = all.solve();
    writeModel(*out, model);
    ctx.out() << "merged " << shards.size() << " shards\n";
    printSummary(ctx.out(), model, *out);
    return 0;
  }

  // The bodies streamed into the sums one at a time (memory: one body). The
  // model takes the bodies' density (fit.measure).
  static FitAccumulator accumulate(CommandContext& ctx, const std::vector<std::string>& inputs,
                                   const std::string& work, const std::vector<std::string>& sizes,
                                   FitOptions& fit) {
    std::optional<FitAccumulator> sums;
    for (const std::string& file : bodyFilesOf(ctx, inputs, work)) {
      const PopulationBody body = loadPopulationBody(file);
      if (!sums) {
        sums.emplace(sizes, body.mesh, fit.reference);
        fit.measure.density = body.density;
      }
      checkSameDensity(fit.measure.density, body, file);
      sums->add(body.name, fitPoints(body), sizesOf(body, sizes));
    }
    if (!sums) throwBadUsage("fit needs body meshes or scans");
    return std::move(*sums);
  }

  static void printSummary(std::ostream& out, const Model& model, const std::string& path) {
    const ModelData& d = model.data();
    out << "model " << path << " (+ " << modelSidecarPath(path) << "): " << fitModeName(d.mode)
        << " mode, " << d.population.count << " bodies, reference " << d.reference << ", "
        << model.vertexCount() << " vertices\n";
    out << "size            g_ref     min      max     mean |r| mm/unit  mean R^2\n";
    out.setf(std::ios::fixed);
    out.precision(1);
    for (size_t k = 0; k < d.sizes.size(); ++k) {
      const std::vector<float> mag = model.factorMagnitude(d.sizes[k]);
      const std::vector<float> r2 = model.r2(d.sizes[k]);
      double m = 0, r = 0;
      for (size_t v = 0; v < mag.size(); ++v) m += mag[v] / double(mag.size()), r += r2[v] / double(r2.size());
      out << d.sizes[k] << std::string(14 - std::min<size_t>(13, d.sizes[k].size()), ' ') << d.gRef[k]
          << "  " << d.population.min[k] << "  " << d.population.max[k];
      out.precision(3);
      out << "   " << m << "          " << r << "\n";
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
