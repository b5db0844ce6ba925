#pragma once
// Leave-one-out evaluation: for each body, fit on the others (the streaming
// sums minus that body), morph to the left-out body's measured sizes and
// compare with its own mesh vertex by vertex; optionally also the baseline
// "population mean body scaled uniformly to the body's stature".
#include "shapefactor/FitAccumulator.h"
#include "shapefactor/Morpher.h"
#include "shapefactor/PopulationBody.h"
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sf::shapefactor {

struct VertexErrors {
  double mean = 0, p95 = 0, max = 0;  // Euclidean vertex distances, mm
};
VertexErrors vertexErrors(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

struct BodyEvaluation {
  std::string name;
  VertexErrors model, baseline;
  std::map<std::string, double> target, achieved;  // sizes: the body's own vs the morph's
  double maxSizeGap = 0;                           // max |achieved - target|, mm
};

struct Evaluation {
  std::vector<BodyEvaluation> bodies;
  double meanError = 0, meanP95 = 0, meanBaseline = 0, meanBaselineP95 = 0;
  std::map<std::string, double> meanAbsSizeGap;
};

struct EvaluationOptions {
  std::vector<std::string> sizes;
  FitOptions fit;
  bool baseline = true;
  MorphOptions morph;  // closedLoop etc. for the morph to the left-out sizes
  // Called per body with the morph and the baseline body (vertices, body frame),
  // e.g. to compare them with a ground-truth surface.
  std::function<void(size_t body, const MorphedBody& morph, const std::vector<Vec3>& baseline)> inspect;
};

// The mean body scaled uniformly about its floor centre to `stature`.
std::vector<Vec3> scaledMeanBody(const Model& meanModel, double stature);

// Needs >= sizes + 3 bodies of one topology, each with every chosen size measured.
Evaluation leaveOneOut(const std::vector<PopulationBody>& bodies, const EvaluationOptions& options);

// Each body's chosen sizes in order; BadInput naming the body if one is missing.
std::vector<double> sizesOf(const PopulationBody& body, const std::vector<std::string>& sizes);

// The bodies' common density (checkSameDensity); bodies must not be empty.
double populationDensity(const std::vector<PopulationBody>& bodies);

// The model of `bodies` for `sizes` (streamed through a FitAccumulator), at
// the bodies' density whatever options.measure says.
Model fitBodies(const std::vector<PopulationBody>& bodies, const std::vector<std::string>& sizes,
                FitOptions options);

}  // namespace sf::shapefactor
