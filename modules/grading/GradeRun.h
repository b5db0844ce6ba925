#pragma once
// A whole grading run: read the model once and the table, grade every row on
// N threads (skipping rows a previous identical run finished), write one body
// file per row if asked, then DIR/grade.csv and DIR/grade.json atomically.
#include "grading/GradeSummary.h"
#include <iosfwd>
#include <string>

namespace sf::grading {

struct GradeRequest {
  std::string modelPath, tablePath, outDir;
  std::string columns;          // "" (column names = size names), "ansur" or a MAP.json
  std::string bodies = "none";  // "none", "ply", "obj" or "stl"
  bool closedLoop = false;
  int threads = 0;              // 0: one per core
  bool force = false;           // regrade every row
};

// Throws BadUsage for impossible options, BadInput for an unusable model or
// table. Progress lines go to `progress`.
GradeSummary runGrade(const GradeRequest& request, std::ostream& progress);

// DIR/<id>.body.<ext>
std::string bodyPath(const GradeRequest& request, const std::string& id);

}  // namespace sf::grading
