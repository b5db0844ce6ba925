#pragma once
// One chart row -> one morphed body, re-measured: requested vs achieved per
// size, whether the request lies in the population's range, and the body's
// plausibility. Sizes the table has no column for follow the population's
// size regression (morph --predict-unset), so the body stays a likely one.
#include "grading/SizeChart.h"
#include "grading/SurfaceCheck.h"
#include "shapefactor/Morpher.h"
#include <map>
#include <string>

namespace sf::grading {

struct GradeRow {
  std::string id;
  std::map<std::string, double> requested, achieved;  // mm (body_mass_kg in kg)
  double maxGap = 0;         // max |achieved - requested|
  bool inRange = false;      // every request inside the population's range
  SurfaceReport surface;
  std::string status = "ok"; // "ok", "flagged: ..." (graded, implausible) or why it failed
  bool graded = false;       // a body was made and measured
};

struct GradeOptions {
  bool closedLoop = false;
};

// The population range widened to [min / 2, max x 2]: anything outside is a
// typing or unit error, not a body.
PlausibleRanges plausibleRanges(const shapefactor::Model& model);

class Grader {
public:
  Grader(const shapefactor::Model& model, GradeOptions options);
  // Values are rounded to 0.001 so that a row read back from grade.csv is the same.
  // `body` receives the morph (untouched for a row that fails).
  GradeRow grade(const ChartRow& row, shapefactor::MorphedBody& body) const;
  const shapefactor::Model& model() const { return model_; }

private:
  const shapefactor::Model& model_;
  shapefactor::MorphOptions morph_;
  SurfaceCheck surface_;
};

double roundedToMicrons(double mm);

}  // namespace sf::grading
