#pragma once
// Morphing to requested sizes with re-measurement (METHOD.md "beyond the
// paper"): every morph is measured again with measureMesh, requested vs
// achieved is kept, and an optional closed loop adjusts the model inputs
// (Newton steps with a finite-difference, Broyden-updated Jacobian of achieved
// vs input sizes) until every requested size is met.
#include "measure/Measure.h"
#include "shapefactor/Model.h"
#include <map>
#include <string>
#include <vector>

namespace sf::shapefactor {

struct MorphOptions {
  bool closedLoop = false;
  bool predictUnset = false;  // unset sizes from the population's size regression
  double tolerance = 0.1;     // closed loop: stop when every gap is below this, mm
  int maxIterations = 16;     // closed loop: Newton steps after the Jacobian
  double jacobianStep = 10.0; // closed loop: finite-difference step, mm
  MeasureOptions measure = bodyMeshOptions();
};

struct MorphOutcome {
  MorphedBody body;
  std::map<std::string, double> requested;  // as asked
  std::map<std::string, double> inputs;     // the model inputs finally used, every size
  std::map<std::string, double> achieved;   // measured on the morph, every model size
  std::vector<std::string> predicted;       // sizes set by the size regression
  std::vector<std::string> warnings;        // out-of-range requests
  int iterations = 0;                       // closed-loop measurements after the first
  double maxGap = 0;                        // max |achieved - requested|, mm
};

// Throws BadUsage for a size the model does not have.
MorphOutcome morphToSizes(const Model& model, const std::map<std::string, double>& requested,
                          const MorphOptions& options = {});

// The sizes of a morph: girths at its own carried levels, heights from its
// landmarks (measureAtLevels, quick path when the model sizes allow it).
// At the model's density (ModelData::density), whatever options.density says.
Measurements measureMorph(const Model& model, const MorphedBody& body, MeasureOptions options = bodyMeshOptions());

// "bust=1200 mm is outside the population's range 820.1..1050.3 mm" per size.
std::vector<std::string> rangeWarnings(const Model& model, const std::map<std::string, double>& requested);

}  // namespace sf::shapefactor
