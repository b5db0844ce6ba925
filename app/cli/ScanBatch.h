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

struct ScanOutcome {
  std::string scan;
  enum class Status { Done, Skipped, Failed } status = Status::Done;
  std::string message = {};  // error line, or a summary
  int exitCode = 0;
  double seconds = 0;
};

// The output stem of a scan: its file name without the last extension.
std::string scanStem(const std::string& scanPath);

// Calls report() (serialised) after each scan, in completion order.
std::vector<ScanOutcome> processScans(const std::vector<std::string>& scans, const Pipeline& pipeline,
                                      const ScanBatchOptions& options,
                                      const std::function<void(const ScanOutcome&, int done, int total)>& report);

}  // namespace sf::cli
