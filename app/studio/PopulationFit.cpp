#include "PopulationFit.h"
#include "StudioSession.h"
#include "core/Error.h"
#include "shapefactor/PopulationBody.h"
#include <sstream>

namespace sf::studio {
namespace {

bool processed(const ScanEntry& entry) {
  const BodyState& s = entry.state;
  return s.mesh && s.landmarks && s.measurements && !s.mesh->vertices.empty();
}

std::string scanName(const ScanEntry& entry) { return entry.displayName().toStdString(); }

}  // namespace

std::vector<int> processedScans(const StudioSession& session) {
  std::vector<int> indices;
  for (int i = 0; i < session.scanCount(); ++i)
    if (processed(session.scan(i))) indices.push_back(i);
  return indices;
}

std::vector<std::string> suggestedFitSizes(const StudioSession& session) {
  std::vector<std::string> sizes;
  for (const char* size : {"bust", "waist", "hip", "stature"}) {
    bool everyScan = true;
    for (int i : processedScans(session)) everyScan = everyScan && session.scan(i).state.measurements->get(size);
    if (everyScan) sizes.push_back(size);
  }
  return sizes;
}

std::vector<std::string> parseSizeList(const std::string& text) {
  std::vector<std::string> sizes;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const size_t first = item.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    sizes.push_back(item.substr(first, item.find_last_not_of(" \t") - first + 1));
  }
  return sizes;
}

shapefactor::Model fitProcessedScans(const StudioSession& session, const std::vector<std::string>& sizes,
                                     const shapefactor::FitOptions& options) {
  if (sizes.empty()) throwBadUsage("name at least one size to fit, e.g. bust,waist,hip,stature");
  const std::vector<int> scans = processedScans(session);
  // FitAccumulator::solve needs m + 2 bodies; say so before any work.
  if (scans.size() < sizes.size() + 2)
    throwBadUsage("a fit on " + std::to_string(sizes.size()) + " sizes needs at least " +
                      std::to_string(sizes.size() + 2) + " processed scans; " + std::to_string(scans.size()) +
                      " are processed",
                  "open more scans and run the pipeline on all of them (Shift+F5)");
  shapefactor::FitAccumulator sums(sizes, *session.scan(scans.front()).state.mesh);
  for (int i : scans) {
    const ScanEntry& entry = session.scan(i);
    std::vector<double> g;
    for (const std::string& size : sizes) {
      const auto value = entry.state.measurements->get(size);
      if (!value) throwBadUsage(scanName(entry) + " has no measured size '" + size + "'");
      g.push_back(*value);
    }
    const BodyState& s = entry.state;
    sums.add(scanName(entry), shapefactor::fitPoints(*s.mesh, *s.landmarks, *s.measurements, scanName(entry)), g);
  }
  return sums.solve(options);
}

}  // namespace sf::studio
