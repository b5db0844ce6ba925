#include "grading/Grader.h"
#include "core/Error.h"
#include <cmath>

namespace sf::grading {

double roundedToMicrons(double mm) { return std::round(mm * 1000.0) / 1000.0; }

namespace {

std::string flagText(const SurfaceReport& surface) {
  std::string text = "flagged:";
  if (surface.flippedTriangles > 0)
    text += " " + std::to_string(surface.flippedTriangles) + " triangles flipped against the reference";
  if (surface.volumeLitres <= 0) text += std::string(surface.flippedTriangles > 0 ? "," : "") + " volume not positive";
  return text;
}

}  // namespace

PlausibleRanges plausibleRanges(const shapefactor::Model& model) {
  PlausibleRanges ranges;
  const shapefactor::PopulationSizes& pop = model.data().population;
  for (size_t k = 0; k < model.sizes().size() && k < pop.min.size(); ++k)
    ranges[model.sizes()[k]] = {pop.min[k] / 2.0, pop.max[k] * 2.0};
  return ranges;
}

Grader::Grader(const shapefactor::Model& model, GradeOptions options)
    : model_(model), surface_(model.referenceMesh()) {
  morph_.closedLoop = options.closedLoop;
  morph_.predictUnset = true;
}

GradeRow Grader::grade(const ChartRow& row, shapefactor::MorphedBody& body) const {
  GradeRow out;
  out.id = row.id;
  for (const auto& [size, value] : row.sizes) out.requested[size] = roundedToMicrons(value);
  if (!row.problem.empty()) {
    out.status = row.problem;
    return out;
  }
  try {
    shapefactor::MorphOutcome outcome = shapefactor::morphToSizes(model_, out.requested, morph_);
    for (const auto& [size, value] : outcome.achieved) out.achieved[size] = roundedToMicrons(value);
    for (const auto& [size, value] : out.requested) {
      const auto achieved = out.achieved.find(size);
      if (achieved == out.achieved.end()) throwBadInput("", "the morph has no measurable " + size);
      out.maxGap = std::max(out.maxGap, roundedToMicrons(std::abs(achieved->second - value)));
    }
    out.inRange = outcome.warnings.empty();
    out.surface = surface_.check(outcome.body.vertices);
    out.surface.volumeLitres = roundedToMicrons(out.surface.volumeLitres);
    out.graded = true;
    if (!out.surface.plausible()) out.status = flagText(out.surface);
    body = std::move(outcome.body);
  } catch (const Error& e) {
    out.status = "morph failed: " + e.reason();
    out.achieved.clear();
  }
  return out;
}

}  // namespace sf::grading
