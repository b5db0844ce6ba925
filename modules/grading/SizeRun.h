#pragma once
// A size run: the rows of a size chart graded into bodies kept in memory (the
// line-up figure of a grading report) with each body's tape lines at bust,
// waist and hip (the nested horizontal contours of the classic grading
// figure). The Studio's size-run view draws these; no Qt here.
#include "grading/Grader.h"
#include <functional>
#include <string>
#include <vector>

namespace sf::grading {

// The tape line of one girth: the convex hull of the arms-excluded horizontal
// section at the level the girth is measured at (body frame x, y in mm,
// counter-clockwise). Its perimeter is the girth `measure` reads.
struct GirthContour {
  std::string size;  // "bust", "waist_navel", "hip", ...
  double level = 0;  // body-frame z, mm
  std::vector<Vec2> outline;
};

// The girths a size run draws: bust, the model's waist (waist_navel when the
// model is driven by it and not by waist, else waist) and hip.
std::vector<std::string> contourGirths(const shapefactor::Model& model);

// The contours of a body in the model's layout at the levels `measured` took
// `girths` at; a girth without a level there is left out.
std::vector<GirthContour> girthContours(const std::vector<Vec3>& vertices, const BodyMesh& layout,
                                        const Measurements& measured, const std::vector<std::string>& girths);

struct SizeRunBody {
  GradeRow row;
  std::vector<Vec3> vertices;          // the graded body; empty when the row failed
  std::vector<GirthContour> contours;  // in SizeRun::girths order; empty when the row failed
};

struct SizeRun {
  std::vector<std::string> sizes;   // the model's
  std::vector<std::string> girths;  // contourGirths
  std::vector<SizeRunBody> bodies;  // chart order (the rows graded before a cancel)
  std::vector<std::string> predictedSizes;  // model sizes the chart has no column for
  int skippedRows = 0;              // rows over the row limit, not graded
  bool cancelled = false;
};

// Called after each row with (rows done, rows to do); returning false stops the
// run after that row (SizeRun::cancelled).
using SizeRunProgress = std::function<bool(int done, int total)>;

// A size chart has a handful of rows; a customer table may have thousands,
// whose bodies (1.6 MB each) do not belong in one view: `shapefactor grade`.
constexpr int kMaxSizeRunRows = 30;

// Grades the first `maxRows` rows of `chart` one after the other (the caller
// runs it off the GUI thread).
SizeRun gradeSizeRun(const shapefactor::Model& model, const SizeChart& chart, GradeOptions options = {},
                     const SizeRunProgress& progress = {}, int maxRows = kMaxSizeRunRows);

// The chart at `path` read for `model`: columns named like its sizes, plus
// `columns` ("ansur", a MAP.json, or "" for size names only). Throws like
// readSizeChart.
SizeChart readChartForModel(const shapefactor::Model& model, const std::string& path,
                            const std::string& columns = "ansur");

}  // namespace sf::grading
