#include "PopulationFit.h"
#include "StudioSession.h"
#include "core/Error.h"
#include <cstdio>
#include <sstream>

namespace sf::studio {
namespace {

bool processed(const ScanEntry& entry) {
  const BodyState& s = entry.state;
  return s.mesh && s.landmarks && s.measurements && !s.mesh->vertices.empty();
}

// The solve needs m + 2 bodies, leave-one-out one more; say so before any work.
void requireBodies(size_t bodies, size_t sizes, size_t extra) {
  if (sizes == 0) throwBadUsage("name at least one size, e.g. bust,waist,hip,stature");
  const size_t needed = sizes + 2 + extra;
  if (bodies < needed)
    throwBadUsage("this needs at least " + std::to_string(needed) + " processed scans for " +
                      std::to_string(sizes) + " sizes; " + std::to_string(bodies) + " are processed",
                  "open more scans and run the pipeline on all of them (Shift+F5)");
}

std::string mm(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f mm", v);
  return text;
}

}  // namespace

std::vector<int> processedScans(const StudioSession& session) {
  std::vector<int> indices;
  for (int i = 0; i < session.scanCount(); ++i)
    if (processed(session.scan(i))) indices.push_back(i);
  return indices;
}

std::vector<shapefactor::PopulationBody> processedBodies(const StudioSession& session) {
  std::vector<shapefactor::PopulationBody> bodies;
  for (int i : processedScans(session)) {
    const ScanEntry& entry = session.scan(i);
    shapefactor::PopulationBody body;
    body.name = entry.displayName().toStdString();
    body.mesh = *entry.state.mesh;
    body.landmarks = *entry.state.landmarks;
    body.sizes = *entry.state.measurements;  // what `measure` reads on its body file
    if (body.sizes.density > 0) body.density = body.sizes.density;
    bodies.push_back(std::move(body));
  }
  return bodies;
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
  requireBodies(processedScans(session).size(), sizes.size(), 0);
  return shapefactor::fitBodies(processedBodies(session), sizes, options);
}

shapefactor::Evaluation evaluateBodies(const std::vector<shapefactor::PopulationBody>& bodies,
                                       const std::vector<std::string>& sizes) {
  requireBodies(bodies.size(), sizes.size(), 1);
  shapefactor::EvaluationOptions options;
  options.sizes = sizes;
  return shapefactor::leaveOneOut(bodies, options);
}

EvaluationOutcome evaluateForLog(const std::vector<shapefactor::PopulationBody>& bodies,
                                 const std::vector<std::string>& sizes) {
  EvaluationOutcome outcome;
  try {
    outcome.summary = evaluationSummary(evaluateBodies(bodies, sizes), sizes);
  } catch (const Error& e) {
    outcome.error = e.message();
  }
  return outcome;
}

std::string evaluationSummary(const shapefactor::Evaluation& e, const std::vector<std::string>& sizes) {
  std::string text = "leave-one-out on " + std::to_string(e.bodies.size()) + " scans: mean vertex error " +
                     mm(e.meanError) + " (p95 " + mm(e.meanP95) + "), scaled mean body " + mm(e.meanBaseline) +
                     "; mean |achieved - target|";
  for (const std::string& size : sizes) {
    const auto gap = e.meanAbsSizeGap.find(size);
    if (gap != e.meanAbsSizeGap.end()) text += " " + size + " " + mm(gap->second);
  }
  return text;
}

}  // namespace sf::studio
