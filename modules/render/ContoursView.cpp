#include "render/ContoursView.h"

#include "core/Error.h"
#include "render/ColorMap.h"
#include "render/VtkData.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkLookupTable.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace sf::render {
namespace {

// Closed polylines of rings, one cell per ring, with the field as cell data.
struct RingLines {
  std::vector<Vec3> points;
  vtkSmartPointer<vtkCellArray> lines = vtkSmartPointer<vtkCellArray>::New();
  std::vector<float> values;

  void add(const Ring& ring, float value) {
    if (ring.samples.size() < 2) return;
    const vtkIdType first = vtkIdType(points.size());
    const vtkIdType n = vtkIdType(ring.samples.size());
    lines->InsertNextCell(n + 1);
    for (vtkIdType k = 0; k < n; ++k) lines->InsertCellPoint(first + k);
    lines->InsertCellPoint(first);  // close the ring
    points.insert(points.end(), ring.samples.begin(), ring.samples.end());
    values.push_back(value);
  }

  vtkSmartPointer<vtkPolyData> polyData(const char* name) const {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(toVtkPoints(points));
    poly->SetLines(lines);
    poly->GetCellData()->SetScalars(toFloatArray(values, name));
    return poly;
  }
};

void addSlabPoints(vtkRenderer* renderer, const ContourStack& contours,
                   const std::vector<Vec3>& bodyPoints, double opacity) {
  std::vector<Vec3> points;
  for (const PartContours& part : contours.parts)
    for (const Slab& slab : part.slabs)
      for (int32_t i : slab.points)
        if (i >= 0 && size_t(i) < bodyPoints.size()) points.push_back(bodyPoints[size_t(i)]);
  if (points.empty()) return;
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(newVertexPolyData(points));
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.45, 0.45, 0.45);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->SetPointSize(1);
  actor->GetProperty()->SetLighting(false);
  renderer->AddActor(actor);
}

const Ring& findRing(const RingStack& rings, const RingRef& ref) {
  const auto& list = rings.parts[static_cast<int>(ref.part)].rings;
  if (ref.index < 0 || size_t(ref.index) >= list.size())
    throwBadUsage("render: no ring " + std::to_string(ref.index) + " in part " +
                  partName(ref.part) + " (" + std::to_string(list.size()) + " rings)");
  return list[size_t(ref.index)];
}

void addHighlight(vtkRenderer* renderer, const Ring& ring, float lineWidth) {
  RingLines line;
  line.add(ring, 0.f);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(line.polyData("highlight"));
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.0, 1.0);
  actor->GetProperty()->SetLineWidth(3 * lineWidth);
  actor->GetProperty()->SetLighting(false);
  renderer->AddActor(actor);
}

}  // namespace

const char* ringFieldName(RingField field) {
  switch (field) {
    case RingField::Badness: return "badness";
    case RingField::EmptyRays: return "empty_rays";
    case RingField::FilledRays: return "filled_rays";
    case RingField::MultiHitRays: return "multi_hit_rays";
    case RingField::RadiusOutliers: return "radius_outliers";
    case RingField::CentreJump: return "centre_jump";
  }
  return "?";
}

double ringFieldValue(const RingQuality& q, RingField field, int rays) {
  switch (field) {
    case RingField::Badness: return q.badness(rays);
    case RingField::EmptyRays: return q.emptyRays;
    case RingField::FilledRays: return q.filledRays;
    case RingField::MultiHitRays: return q.multiHitRays;
    case RingField::RadiusOutliers: return q.radiusOutliers;
    case RingField::CentreJump: return q.centreJump;
  }
  return 0;
}

vtkActor* addContoursView(vtkRenderer* renderer, const ContoursViewInput& input,
                          const ContoursViewOptions& options) {
  requireInput(renderer, "renderer");
  requireInput(input.rings, "the ring stack");
  const RingStack& rings = *input.rings;
  RingLines lines;
  for (const PartRings& part : rings.parts)
    for (const Ring& ring : part.rings)
      lines.add(ring, float(ringFieldValue(ring.quality, options.field, rings.rays)));
  if (lines.values.empty()) throwBadUsage("render: the ring stack has no rings");
  const Ring* highlighted = options.highlight ? &findRing(rings, *options.highlight) : nullptr;

  // Range starts at 0 so that perfect rings are always the map's low end.
  std::array<double, 2> range = finiteRange(lines.values);
  if (!options.range) range = {std::min(0.0, range[0]), std::max(range[1], 1e-6)};
  else range = *options.range;
  vtkSmartPointer<vtkLookupTable> table;
  table.TakeReference(newLookupTable(ColorMapKind::Viridis, range[0], range[1]));
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(lines.polyData(ringFieldName(options.field)));
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(range[0], range[1]);
  mapper->SetScalarModeToUseCellData();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(options.lineWidth);
  actor->GetProperty()->SetLighting(false);
  renderer->AddActor(actor);

  if (options.showSlabPoints && input.contours && input.bodyPoints)
    addSlabPoints(renderer, *input.contours, *input.bodyPoints, options.slabPointOpacity);
  if (highlighted) addHighlight(renderer, *highlighted, options.lineWidth);
  if (options.showScalarBar)
    addScalarBar(renderer, table, std::string("ring ") + ringFieldName(options.field));
  return actor;
}

}  // namespace sf::render
