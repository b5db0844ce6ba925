#include "grading/SizeRun.h"
#include "measure/ConvexHull.h"
#include "measure/MeshSections.h"
#include "shapefactor/Morpher.h"
#include <algorithm>

namespace sf::grading {

std::vector<std::string> contourGirths(const shapefactor::Model& model) {
  const bool navel = model.sizeIndex("waist_navel") >= 0 && model.sizeIndex("waist") < 0;
  return {"bust", navel ? "waist_navel" : "waist", "hip"};
}

std::vector<GirthContour> girthContours(const std::vector<Vec3>& vertices, const BodyMesh& layout,
                                        const Measurements& measured, const std::vector<std::string>& girths) {
  // The same sections (and arm rule) as the measurement, so each outline's
  // perimeter is the girth measured.
  const MeshSections sections(vertices, layout.faces, layout.part, MeasureOptions{}.armRule);
  std::vector<GirthContour> contours;
  for (const std::string& girth : girths) {
    const auto level = measured.levels.find(girth);
    if (level == measured.levels.end()) continue;
    contours.push_back({girth, level->second, convexHull(sections.section(level->second))});
  }
  return contours;
}

SizeRun gradeSizeRun(const shapefactor::Model& model, const SizeChart& chart, GradeOptions options,
                     const SizeRunProgress& progress, int maxRows) {
  SizeRun run;
  run.sizes = model.sizes();
  run.girths = contourGirths(model);
  run.predictedSizes = chart.missingSizes;
  const int total = std::min(int(chart.rows.size()), std::max(maxRows, 0));
  run.skippedRows = int(chart.rows.size()) - total;
  const Grader grader(model, options);
  for (int i = 0; i < total; ++i) {
    SizeRunBody body;
    shapefactor::MorphedBody morph;
    body.row = grader.grade(chart.rows[size_t(i)], morph);
    if (body.row.graded) {
      const Measurements measured = shapefactor::measureMorph(model, morph);
      body.contours = girthContours(morph.vertices, model.referenceMesh(), measured, run.girths);
      body.vertices = std::move(morph.vertices);
    }
    run.bodies.push_back(std::move(body));
    if (progress && !progress(i + 1, total) && i + 1 < total) {
      run.cancelled = true;
      break;
    }
  }
  return run;
}

SizeChart readChartForModel(const shapefactor::Model& model, const std::string& path, const std::string& columns) {
  const ColumnMap map = columns.empty() ? ColumnMap() : ColumnMap::fromSpec(columns);
  return readSizeChart(path, map, model.sizes(), plausibleRanges(model));
}

}  // namespace sf::grading
