#pragma once
// What `shapefactor process` writes for one body (DESIGN.md contract):
// <stem>.body.ply (the consistent-topology mesh in the scan's own frame, mm,
// uchar 'part' per vertex), <stem>.report.json and optionally <stem>.parts.
#include "pipeline/BodyState.h"
#include <string>

namespace sf {
struct BodyFileMeta;

// What the body file carries to be measured alike (frame, landmarks, levels,
// the sizes taken on the scan); needs a measured body.
BodyFileMeta bodyFileMeta(const BodyState& state);

// One part per point of the scan file (per vertex of a mesh scan, from the
// sample standing for it), kNotBodyPart for what clean removed.
std::vector<uint8_t> partsPerInputPoint(const BodyState& state);

// The report: landmarks and levels in the scan frame (mm), scan_to_body,
// units, measurements, part counts, ring-quality summary, warnings, timings.
std::string bodyReportJson(const BodyState& state);

struct BodyOutputs {
  std::string mesh, report, parts;  // paths; parts empty unless written
};
BodyOutputs bodyOutputPaths(const std::string& outDir, const std::string& stem, bool labels);

// Writes every output atomically (never over the input scan).
void writeBodyOutputs(const BodyState& state, const BodyOutputs& outputs);

}  // namespace sf
