#include "render/HeatmapView.h"

#include "core/Error.h"
#include "render/VtkData.h"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sf::render {
namespace {

// Diverging only for a truly signed field: both signs with the smaller side at
// least a tenth of the larger (a few negative heights from noise stay viridis).
ColorMapKind chooseMap(const std::vector<float>& values) {
  const std::array<double, 2> range = finiteRange(values);
  const double neg = -range[0], pos = range[1];
  const bool signedField = neg > 0 && pos > 0 && std::min(neg, pos) >= 0.1 * std::max(neg, pos);
  return signedField ? ColorMapKind::Diverging : ColorMapKind::Viridis;
}

std::string barTitle(const HeatmapViewInput& input) {
  std::string title = input.fieldName.empty() ? std::string("value") : input.fieldName;
  if (!input.unit.empty()) title += " (" + input.unit + ")";
  return title;
}

}  // namespace

vtkActor* addHeatmapView(vtkRenderer* renderer, const HeatmapViewInput& input,
                         const HeatmapViewOptions& options) {
  requireInput(renderer, "renderer");
  requireInput(input.vertices, "the mesh vertices");
  requireInput(input.faces, "the mesh faces");
  requireInput(input.values, "the per-vertex field");
  if (input.values->size() != input.vertices->size())
    throwBadUsage("render: field '" + input.fieldName + "' has " +
                  std::to_string(input.values->size()) + " values for " +
                  std::to_string(input.vertices->size()) + " vertices");
  if (input.faces->empty()) throwBadUsage("render: the heatmap mesh has no faces");

  vtkSmartPointer<vtkPolyData> mesh = newTrianglePolyData(*input.vertices, *input.faces);
  mesh->GetPointData()->SetScalars(toFloatArray(*input.values, "field"));
  const ColorMapKind kind = options.colorMap ? *options.colorMap : chooseMap(*input.values);
  std::array<double, 2> range = options.range ? *options.range : finiteRange(*input.values);
  vtkSmartPointer<vtkLookupTable> table;
  table.TakeReference(newLookupTable(kind, range[0], range[1]));
  table->GetTableRange(range.data());  // symmetric for the diverging map

  vtkSmartPointer<vtkActor> actor = newShadedMeshActor(mesh);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(range[0], range[1]);
  mapper->SetScalarModeToUsePointData();
  mapper->SetInterpolateScalarsBeforeMapping(true);  // sharp colour steps, no Gouraud blur
  mapper->ScalarVisibilityOn();
  // Mostly ambient so the colours stay readable against the map; a little
  // diffuse keeps the shape.
  actor->GetProperty()->SetAmbient(0.45);
  actor->GetProperty()->SetDiffuse(0.6);
  actor->GetProperty()->SetSpecular(0.0);
  renderer->AddActor(actor);
  if (options.showScalarBar) addScalarBar(renderer, table, barTitle(input));
  return actor;
}

void updateHeatmapValues(vtkActor* heatmapActor, const std::vector<float>& values) {
  requireInput(heatmapActor, "the heatmap actor");
  vtkPolyData* mesh = shadedMeshSource(heatmapActor);
  auto* field = mesh ? vtkFloatArray::SafeDownCast(mesh->GetPointData()->GetScalars()) : nullptr;
  if (!field) throwBadUsage("render: the actor is not a heatmap made by addHeatmapView");
  if (field->GetNumberOfValues() != vtkIdType(values.size()))
    throwBadUsage("render: " + std::to_string(values.size()) + " values for a heatmap of " +
                  std::to_string(field->GetNumberOfValues()) + " vertices");
  if (!values.empty()) std::memcpy(field->GetPointer(0), values.data(), values.size() * sizeof(float));
  field->Modified();
  mesh->Modified();
}

}  // namespace sf::render
