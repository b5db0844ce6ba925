#pragma once
// Model > Fit model from population: the session's processed scans (mesh,
// landmarks, measurements) fitted into a shape-factor model, as `shapefactor
// fit` does with body files. No widgets: the main window and the tests call it.
#include "shapefactor/FitAccumulator.h"
#include <string>
#include <vector>

namespace sf::studio {

class StudioSession;

// Indices of the scans the pipeline has taken to a measured mesh.
std::vector<int> processedScans(const StudioSession& session);
// The sizes to offer: bust, waist, hip, stature as far as every processed scan has them.
std::vector<std::string> suggestedFitSizes(const StudioSession& session);
// Throws sf::Error (BadUsage) with the reason when the fit cannot be made:
// too few processed scans for the sizes, a size a scan lacks, unknown size.
shapefactor::Model fitProcessedScans(const StudioSession& session, const std::vector<std::string>& sizes,
                                     const shapefactor::FitOptions& options = {});
// "bust, waist,hip" -> {"bust", "waist", "hip"}.
std::vector<std::string> parseSizeList(const std::string& text);

}  // namespace sf::studio
