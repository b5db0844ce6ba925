#pragma once
// Runs the scan pipeline over many scans on a few worker threads, writing each
// body's outputs as soon as it is done, going on past bad scans.
#include "pipeline/Pipeline.h"
#include <functional>
#include <string>
#include <vector>

namespace sf::cli {

struct ScanBatchOptions {
  std::string outDir;
  bool labels = false;   // also write <stem>.parts
  bool force = false;    // redo scans whose outputs exist
  int jobs = 2;
};

// A scan's state after the pipeline's first steps, run ahead (ScanHeadStart):
// the batch goes on from the step after `lastKind` for that scan.
struct ScanStarted {
  std::string scan;
  std::string lastKind;
  BodyState state;
};

struct ScanOutcome {
  std::string scan;
  enum class Status { Done, Skipped, Failed } status = Status::Done;
  std::string message = {};  // error line, or a summary
  int exitCode = 0;
  double seconds = 0;
};

// The output stem of a scan: its file name without the last extension.
std::string scanStem(const std::string& scanPath);

// False when the scan's outputs exist and options.force is not set (skipped).
bool needsProcessing(const std::string& scan, const ScanBatchOptions& options);

// Calls report() (serialised) after each scan, in completion order. `started`,
// when given, is the first scan's head start.
std::vector<ScanOutcome> processScans(const std::vector<std::string>& scans, const Pipeline& pipeline,
                                      const ScanBatchOptions& options,
                                      const std::function<void(const ScanOutcome&, int done, int total)>& report,
                                      ScanStarted* started = nullptr);

}  // namespace sf::cli
