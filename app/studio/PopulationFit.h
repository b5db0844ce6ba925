#pragma once
// Model > Fit model from population and Model > Evaluate: the session's
// processed scans (mesh, landmarks, measurements) as the population that
// `shapefactor fit` and `shapefactor evaluate` read from body files. No
// widgets: the main window and the tests call it.
#include "shapefactor/LeaveOneOut.h"
#include <string>
#include <vector>

namespace sf::studio {

class StudioSession;

// Indices of the scans the pipeline has taken to a measured mesh.
std::vector<int> processedScans(const StudioSession& session);
// Those scans as population bodies (copies: they may go to another thread).
std::vector<shapefactor::PopulationBody> processedBodies(const StudioSession& session);
// The sizes to offer: bust, waist, hip, stature as far as every processed scan has them.
std::vector<std::string> suggestedFitSizes(const StudioSession& session);
// Throws sf::Error with the reason when the fit cannot be made: too few
// processed scans for the sizes, a size a scan lacks.
shapefactor::Model fitProcessedScans(const StudioSession& session, const std::vector<std::string>& sizes,
                                     const shapefactor::FitOptions& options = {});
// Leave-one-out on `bodies` (fit on the others, morph to the left-out sizes);
// throws like fitProcessedScans, needing one body more.
shapefactor::Evaluation evaluateBodies(const std::vector<shapefactor::PopulationBody>& bodies,
                                       const std::vector<std::string>& sizes);
// evaluateBodies for a background thread: the summary, or the reason it failed.
struct EvaluationOutcome {
  std::string summary, error;
};
EvaluationOutcome evaluateForLog(const std::vector<shapefactor::PopulationBody>& bodies,
                                 const std::vector<std::string>& sizes);
// One paragraph for the log: mean vertex error, p95, baseline, size gaps.
std::string evaluationSummary(const shapefactor::Evaluation& evaluation, const std::vector<std::string>& sizes);
// "bust, waist,hip" -> {"bust", "waist", "hip"}.
std::vector<std::string> parseSizeList(const std::string& text);

}  // namespace sf::studio
