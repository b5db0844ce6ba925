#pragma once
// A thin straight structure standing in the body's component: a scanner
// column, a pole, a stand the subject holds. Connectivity keeps it with the
// body when a hand touches it (docs/cleaning.md, "Failure modes"); followed
// along the component's long axis it is what no human part is: a section of
// at most maxWidthMm, at one place, in most slabs over more than minLengthMm.
#include "core/Types.h"
#include <cstdint>
#include <vector>

namespace sf {

struct PoleOptions {
  double slabMm = 50.0;        // sections along the long axis
  double cellMm = 20.0;        // occupancy cells of a section
  double maxWidthMm = 160.0;   // cell box of a pole's section (a column up to ~140 mm; a leg is this narrow over 0.6 m at most)
  double minLengthMm = 1400.0; // followed over at least this (an arm is ~0.7 m, a leg far wider)
  double minCoverage = 0.8;    // share of the slabs over that length where the thin section is seen
  double maxDriftMm = 30.0;    // the section's centre moves at most this from slab to slab
  double marginMm = 5.0;       // points this far outside the pole's section box go with it (noise)
};

// The indices among `candidates` (into `points`) of the points of the poles
// found among them; empty when there is none.
std::vector<uint32_t> polePoints(const std::vector<Vec3>& points, const std::vector<uint32_t>& candidates,
                                 const PoleOptions& options = {});

}  // namespace sf
