// `shapefactor grade MODEL --table CHART.csv --out DIR`: one morphed,
// re-measured body per row of a size chart or customer table (modules/grading).
#include "BodyMeshFile.h"
#include "Command.h"
#include "core/Error.h"
#include "grading/GradeRun.h"
#include <cmath>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <ostream>

namespace sf::cli {
namespace {

// Every row allocates and frees body-sized buffers (morph, mesh sections, a
// few MB). glibc hands such blocks back to the kernel with each free, and the
// next row page-faults them in again: two thirds of the run time. Kept in the
// heap instead, 1,986 ANSUR rows take a third of the time.
void keepFreedMemoryInTheHeap() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
}

class GradeCommand : public Command {
public:
  std::string name() const override { return "grade"; }
  std::string summary() const override { return "size chart or customer table -> one body per row, re-measured"; }
  std::string help() const override {
    return "usage: shapefactor grade MODEL.ply --table CHART.csv --out DIR [--columns ansur|MAP.json]\n"
           "                         [--bodies none|ply|obj|stl] [--closed-loop] [--threads N] [--force]\n"
           "  --table CHART   one row per size or person: an id column (size, id, else the first),\n"
           "                  one column per model size in mm (',' or ';', header row, extra columns ignored)\n"
           "  --columns MAP   other column names to size names: 'ansur' (ANSUR II) or a JSON file\n"
           "                  {\"column\": \"size\", \"column\": {\"size\": \"size\", \"scale\": 0.1}}\n"
           "  --bodies EXT    one DIR/<id>.body.EXT per graded row (default none: tables only)\n"
           "  --closed-loop   adjust the model inputs until every requested size is met (0.1 mm)\n"
           "  --threads N     rows graded in parallel (default: one per core)\n"
           "  --force         regrade rows an earlier identical run finished (DIR/.grade-state)\n"
           "Writes DIR/grade.csv (id, <size>_requested/_achieved/_gap, max_gap, in_range, volume_l,\n"
           "flipped_triangles, status) and DIR/grade.json (summary). Sizes without a column follow the\n"
           "population's size regression. A bad row gets its reason in status; exit 3 if no row is graded.\n";
  }

  int run(CommandContext& ctx) const override {
    ArgumentList& args = ctx.args();
    grading::GradeRequest request;
    const auto table = args.option("--table");
    const auto out = args.option("--out");
    request.columns = args.option("--columns").value_or("");
    request.bodies = args.option("--bodies").value_or("none");
    request.closedLoop = args.flag("--closed-loop");
    request.force = args.flag("--force");
    if (const auto threads = args.option("--threads")) request.threads = parseThreads(*threads);
    const std::vector<std::string> positionals = args.positionals();
    args.finish();
    if (positionals.size() != 1) throwBadUsage("grade needs exactly one MODEL.ply");
    if (!table) throwBadUsage("grade needs --table CHART.csv");
    if (!out) throwBadUsage("grade needs --out DIR");
    request.modelPath = positionals.front();
    request.tablePath = *table;
    request.outDir = *out;

    keepFreedMemoryInTheHeap();
    const grading::GradeSummary s = grading::runGrade(request, ctx.err());
    ctx.out().setf(std::ios::fixed);
    ctx.out().precision(2);
    ctx.out() << s.rows << " rows: " << s.graded << " graded (" << s.inRange << " in the population's range, "
              << s.flagged << " flagged), " << s.failed << " failed; worst gap in range "
              << s.gapInRange.max << " mm, median " << s.gapInRange.median << " mm; " << s.seconds << " s";
    if (s.resumed > 0) ctx.out() << " (" << s.resumed << " rows from an earlier run)";
    ctx.out() << "\n"
              << "wrote " << request.outDir << "/grade.csv and grade.json\n";
    if (s.graded == 0) throwBadInput(request.tablePath, "no row could be graded", "see status in grade.csv");
    return 0;
  }

private:
  static int parseThreads(const std::string& text) {
    const double n = parseNumber(text, "--threads");
    if (n < 1 || n > 256 || n != std::floor(n)) throwBadUsage("--threads needs a whole number 1..256");
    return int(n);
  }
};

}  // namespace

std::unique_ptr<Command> makeGradeCommand() { return std::make_unique<GradeCommand>(); }

}  // namespace sf::cli
