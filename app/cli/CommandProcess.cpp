// `shapefactor process SCAN... --out DIR`: the scan pipeline in batch.
#include "Command.h"
#include "ScanBatch.h"
#include "core/Error.h"
#include "pipeline/StepArguments.h"
#include <algorithm>
#include <filesystem>
#include <ostream>

namespace sf::cli {
namespace {

class ProcessCommand : public Command {
public:
  std::string name() const override { return "process"; }
  std::string summary() const override {
    return "scans -> consistent-topology body meshes, landmarks, sizes (report JSON)";
  }
  std::string help() const override {
    return "usage: shapefactor process SCAN... --out DIR [options]\n"
           "  --out DIR               where <stem>.body.ply and <stem>.report.json go\n"
           "  --units auto|mm|cm|m    units of the scans (default auto: from the height)\n"
           "  --labels                also write <stem>.parts (uint8 part per input point)\n"
           "  --landmarks PLUGIN-ID   the landmark detector to use (see `shapefactor plugins`)\n"
           "  --landmarks-file JSON   manual left_armpit/right_armpit/crotch (scan frame, mm)\n"
           "  --density KG_PER_L      body density for body_mass_kg (default 1.04)\n"
           "  --force                 redo scans whose outputs exist\n"
           "  --jobs N                scans processed at once (default 2)\n"
           "  --<step>.<param>=VALUE  any step parameter, e.g. --slice.step_mm=3\n"
           "Exit code: 0 all done, 3 if a scan was bad data, 2 bad usage, 1 other failures.\n";
  }

  int run(CommandContext& ctx) const override {
    ArgumentList& args = ctx.args();
    const auto out = args.option("--out");
    const auto units = args.option("--units");
    const auto detector = args.option("--landmarks");
    const auto landmarkFile = args.option("--landmarks-file");
    const auto density = args.option("--density");
    ScanBatchOptions opt;
    opt.labels = args.flag("--labels");
    opt.force = args.flag("--force");
    if (auto jobs = args.option("--jobs")) opt.jobs = std::max(1, std::atoi(jobs->c_str()));
    const std::vector<std::string> stepArgs = args.stepArguments();
    const std::vector<std::string> scans = args.positionals();
    args.finish();
    if (scans.empty()) throwBadUsage("process needs at least one scan file");
    if (!out) throwBadUsage("process needs --out DIR");
    opt.outDir = *out;
    std::error_code ec;
    std::filesystem::create_directories(opt.outDir, ec);
    if (!std::filesystem::is_directory(opt.outDir))
      throwBadUsage("cannot create the output directory " + opt.outDir);

    Pipeline pipeline(ctx.registry());
    if (detector) pipeline.choose("landmarks", *detector);
    pipeline.addParameters(parseStepArguments(stepArgs, pipeline));
    if (units) setStepParameter(pipeline, "load", "units", *units);
    if (landmarkFile) setStepParameter(pipeline, "landmarks", "landmarks_file", *landmarkFile);
    if (density) setStepParameter(pipeline, "measure", "density", *density);

    int exitCode = 0, failed = 0;
    processScans(scans, pipeline, opt, [&](const ScanOutcome& o, int done, int total) {
      const char* status = o.status == ScanOutcome::Status::Done      ? "done"
                           : o.status == ScanOutcome::Status::Skipped ? "skipped"
                                                                      : "FAILED";
      ctx.err() << "[" << done << "/" << total << "] " << o.scan << ": " << status;
      if (o.status == ScanOutcome::Status::Done) ctx.err() << " (" << o.seconds << " s)  ";
      else ctx.err() << ": ";
      ctx.err() << o.message << "\n";
      if (o.status == ScanOutcome::Status::Failed) {
        ++failed;
        exitCode = exitCode == 0 ? o.exitCode : std::max(exitCode, o.exitCode);
      }
    });
    if (failed) ctx.err() << failed << " of " << scans.size() << " scans failed\n";
    return exitCode;
  }
};

}  // namespace

std::unique_ptr<Command> makeProcessCommand() { return std::make_unique<ProcessCommand>(); }

}  // namespace sf::cli
