#include "ScanBatch.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "report/BodyReport.h"
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

namespace sf::cli {
namespace {

std::string summary(const BodyState& s) {
  std::ostringstream text;
  text.precision(4);
  if (s.measurements)
    for (const char* name : {"stature", "bust", "waist", "hip"})
      if (auto v = s.measurements->get(name)) text << name << ' ' << *v << "  ";
  for (const std::string& w : s.warnings) text << "\n    warning: " << w;
  return text.str();
}

// An output may not land on any scan of the batch (e.g. a.ply's a.body.ply
// given as a scan too, with --out next to the inputs): refused before running.
void ensureNoInputIsOverwritten(const BodyOutputs& outputs, const std::vector<std::string>& inputs) {
  for (const std::string* path : {&outputs.mesh, &outputs.report, &outputs.parts})
    if (!path->empty())
      for (const std::string& input : inputs) io::ensureNotSameFile(input, *path);
}

// Two scans with one stem (a/x.ply, b/x.ply) would share out/x.*: the later
// one is refused rather than skipped as "done" or written over the first.
bool sharesStemWithEarlierScan(const std::vector<std::string>& scans, size_t i, ScanOutcome& outcome) {
  for (size_t j = 0; j < i; ++j)
    if (scanStem(scans[j]) == scanStem(scans[i])) {
      outcome = {scans[i], ScanOutcome::Status::Failed,
                 scans[i] + ": same output name '" + scanStem(scans[i]) + "' as " + scans[j] +
                     " (process them into different --out folders)", 2};
      return true;
    }
  return false;
}

ScanOutcome processOne(const std::string& scan, const Pipeline& pipeline,
                       const ScanBatchOptions& opt, const std::vector<std::string>& inputs) {
  ScanOutcome outcome{scan};
  const auto start = std::chrono::steady_clock::now();
  const BodyOutputs outputs = bodyOutputPaths(opt.outDir, scanStem(scan), opt.labels);
  const bool finished = std::filesystem::exists(outputs.report) &&
                        std::filesystem::exists(outputs.mesh) &&
                        (outputs.parts.empty() || std::filesystem::exists(outputs.parts));
  if (finished && !opt.force) {
    outcome.status = ScanOutcome::Status::Skipped;
    outcome.message = "outputs exist (use --force to redo)";
    return outcome;
  }
  try {
    ensureNoInputIsOverwritten(outputs, inputs);
    BodyState state;
    state.name = scanStem(scan);
    state.scan.sourcePath = scan;
    pipeline.run(state);
    writeBodyOutputs(state, outputs);
    outcome.message = summary(state);
  } catch (const Error& e) {
    outcome.status = ScanOutcome::Status::Failed;
    outcome.message = e.file().empty() ? e.withFile(scan).message() : e.message();
    outcome.exitCode = e.exitCode();
  } catch (const std::exception& e) {
    outcome.status = ScanOutcome::Status::Failed;
    outcome.message = scan + ": " + e.what();
    outcome.exitCode = 1;
  }
  outcome.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace

std::string scanStem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

std::vector<ScanOutcome> processScans(
    const std::vector<std::string>& scans, const Pipeline& pipeline, const ScanBatchOptions& opt,
    const std::function<void(const ScanOutcome&, int, int)>& report) {
  std::vector<ScanOutcome> outcomes(scans.size());
  std::atomic<size_t> next{0};
  std::mutex reportMutex;
  int done = 0;
  auto worker = [&] {
    for (size_t i = next++; i < scans.size(); i = next++) {
      if (!sharesStemWithEarlierScan(scans, i, outcomes[i]))
        outcomes[i] = processOne(scans[i], pipeline, opt, scans);
      std::lock_guard<std::mutex> lock(reportMutex);
      report(outcomes[i], ++done, int(scans.size()));
    }
  };
  const int threads = std::max(1, std::min<int>(opt.jobs, int(scans.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return outcomes;
}

}  // namespace sf::cli
