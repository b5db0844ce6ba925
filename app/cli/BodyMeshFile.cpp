#include "BodyMeshFile.h"
#include "ScanBatch.h"
#include "bodyfile/BodyFile.h"
#include "core/Error.h"
#include <cmath>
#include <filesystem>
#include <ostream>
#include <unistd.h>

namespace sf::cli {
namespace {

namespace fs = std::filesystem;

// Runs the pipeline on the scans; returns the body mesh paths in input order.
std::vector<std::string> processToBodies(CommandContext& ctx, const std::vector<std::string>& scans,
                                         const std::string& dir) {
  Pipeline pipeline(ctx.registry());
  ScanBatchOptions options;
  options.outDir = dir;
  const std::vector<ScanOutcome> outcomes =
      processScans(scans, pipeline, options, [&](const ScanOutcome& o, int done, int total) {
        ctx.err() << "[" << done << "/" << total << "] " << o.scan
                  << (o.status == ScanOutcome::Status::Failed ? ": FAILED: " : ": processed ")
                  << (o.status == ScanOutcome::Status::Failed ? o.message : std::string()) << "\n";
      });
  std::vector<std::string> bodies;
  for (const ScanOutcome& o : outcomes) {
    if (o.status == ScanOutcome::Status::Failed)
      throwBadInput(o.scan, "the scan pipeline failed: " + o.message);
    bodies.push_back(dir + "/" + scanStem(o.scan) + ".body.ply");
  }
  return bodies;
}

}  // namespace

bool isBodyMeshFile(const std::string& path) { return isBodyFile(path); }

std::vector<shapefactor::PopulationBody> loadBodies(CommandContext& ctx,
                                                    const std::vector<std::string>& inputs,
                                                    const std::string& workDir) {
  std::vector<std::string> bodyFiles, scans;
  for (const std::string& input : inputs) {
    if (!fs::exists(input)) throwBadInput(input, "no such file");
    (isBodyMeshFile(input) ? bodyFiles : scans).push_back(input);
  }
  if (!scans.empty()) {
    const bool temporary = workDir.empty();
    const std::string dir = temporary ? (fs::temp_directory_path() /
                                         ("shapefactor-bodies-" + std::to_string(::getpid()))).string()
                                      : workDir;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir)) throwBadUsage("cannot create the work directory " + dir);
    for (const std::string& body : processToBodies(ctx, scans, dir)) bodyFiles.push_back(body);
    if (temporary) ctx.err() << "bodies of the scans are in " << dir << " (--work DIR to choose)\n";
  }
  std::vector<shapefactor::PopulationBody> bodies;
  for (const std::string& file : bodyFiles) bodies.push_back(shapefactor::loadPopulationBody(file));
  return bodies;
}

std::vector<std::string> parseSizeList(const std::string& text) {
  std::vector<std::string> sizes;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) sizes.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  if (sizes.empty()) throwBadUsage("--sizes needs at least one size name, e.g. bust,waist");
  return sizes;
}

double parseNumber(const std::string& text, const std::string& what) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throwBadUsage(what + " needs a number, got '" + text + "'");
}

}  // namespace sf::cli
