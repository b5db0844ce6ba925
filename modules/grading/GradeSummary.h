#pragma once
// The figures of a grading run: how many rows were graded, in range, flagged,
// failed, and the distribution of the worst gap per row in and out of range.
#include "grading/Grader.h"
#include <map>
#include <string>
#include <vector>

namespace sf::grading {

struct GapStatistics {
  int rows = 0;
  double mean = 0, median = 0, p95 = 0, max = 0;  // of max_gap per row, mm
  std::map<std::string, double> meanAbsPerSize, maxAbsPerSize;
};

struct GradeSummary {
  int rows = 0, graded = 0, failed = 0, flagged = 0, inRange = 0, resumed = 0;
  GapStatistics gapInRange, gapOutOfRange;
  std::map<std::string, int> failureReasons;  // the reason's kind ("missing bust ...") -> rows
  double seconds = 0;
};

// `resumed` and `seconds` are left to the caller.
GradeSummary summarise(const std::vector<GradeRow>& rows);

}  // namespace sf::grading
