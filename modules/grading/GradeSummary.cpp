#include "grading/GradeSummary.h"
#include <algorithm>
#include <cmath>

namespace sf::grading {
namespace {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double at = q * double(values.size() - 1);
  const size_t low = size_t(std::floor(at));
  const size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (values[high] - values[low]) * (at - double(low));
}

GapStatistics gapStatistics(const std::vector<const GradeRow*>& rows) {
  GapStatistics s;
  s.rows = int(rows.size());
  if (rows.empty()) return s;
  std::vector<double> gaps;
  std::map<std::string, int> counts;
  for (const GradeRow* row : rows) {
    gaps.push_back(row->maxGap);
    for (const auto& [size, requested] : row->requested) {
      const double gap = std::abs(row->achieved.at(size) - requested);
      s.meanAbsPerSize[size] += gap;
      s.maxAbsPerSize[size] = std::max(s.maxAbsPerSize[size], gap);
      ++counts[size];
    }
  }
  for (auto& [size, sum] : s.meanAbsPerSize) sum /= counts[size];
  for (double g : gaps) s.mean += g / double(gaps.size());
  s.median = quantile(gaps, 0.5);
  s.p95 = quantile(gaps, 0.95);
  s.max = *std::max_element(gaps.begin(), gaps.end());
  return s;
}

// "missing: bust (column x)" -> "missing": the kinds of failure, not every row's.
std::string reasonKind(const std::string& status) { return status.substr(0, status.find(':')); }

}  // namespace

GradeSummary summarise(const std::vector<GradeRow>& rows) {
  GradeSummary s;
  s.rows = int(rows.size());
  std::vector<const GradeRow*> inside, outside;
  for (const GradeRow& row : rows) {
    if (!row.graded) {
      ++s.failed;
      ++s.failureReasons[reasonKind(row.status)];
      continue;
    }
    ++s.graded;
    s.flagged += !row.surface.plausible();
    (row.inRange ? inside : outside).push_back(&row);
  }
  s.inRange = int(inside.size());
  s.gapInRange = gapStatistics(inside);
  s.gapOutOfRange = gapStatistics(outside);
  return s;
}

}  // namespace sf::grading
