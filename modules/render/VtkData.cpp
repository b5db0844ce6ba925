#include "render/VtkData.h"
#include "render/MovingMeshMapper.h"

#include "core/Error.h"
#include "render/MeshNormals.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <cstring>

namespace sf::render {

vtkSmartPointer<vtkPoints> toVtkPoints(const std::vector<Vec3>& points) {
  auto result = vtkSmartPointer<vtkPoints>::New();
  result->SetDataTypeToFloat();
  result->SetNumberOfPoints(vtkIdType(points.size()));
  copyIntoVtkPoints(points, result);
  return result;
}

void copyIntoVtkPoints(const std::vector<Vec3>& points, vtkPoints* target) {
  if (target->GetNumberOfPoints() != vtkIdType(points.size()))
    throwBadUsage("render: vertex count changed (" + std::to_string(points.size()) + " vs " +
                  std::to_string(target->GetNumberOfPoints()) + ")");
  auto* data = vtkFloatArray::SafeDownCast(target->GetData());
  if (!data) throw Error(ErrorKind::Internal, "render: points are not float");
  static_assert(sizeof(Vec3) == 3 * sizeof(float), "Vec3 must be three packed floats");
  if (!points.empty()) std::memcpy(data->GetPointer(0), points.data(), points.size() * sizeof(Vec3));
  target->Modified();
}

namespace {

// Offsets 0..n*k step k and the given connectivity, without a per-cell insert loop.
vtkSmartPointer<vtkCellArray> uniformCells(vtkIdType cellCount, int perCell,
                                           vtkSmartPointer<vtkIdTypeArray> connectivity) {
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(cellCount + 1);
  for (vtkIdType i = 0; i <= cellCount; ++i) offsets->SetValue(i, i * perCell);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

}  // namespace

vtkSmartPointer<vtkPolyData> newVertexPolyData(const std::vector<Vec3>& points) {
  const vtkIdType n = vtkIdType(points.size());
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(toVtkPoints(points));
  poly->SetVerts(uniformCells(n, 1, connectivity));
  return poly;
}

vtkSmartPointer<vtkPolyData> newTrianglePolyData(const std::vector<Vec3>& vertices,
                                                 const std::vector<Triangle>& faces) {
  const vtkIdType n = vtkIdType(faces.size());
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfValues(3 * n);
  for (vtkIdType f = 0; f < n; ++f)
    for (int k = 0; k < 3; ++k) {
      const int32_t v = faces[size_t(f)][size_t(k)];
      if (v < 0 || size_t(v) >= vertices.size())
        throwBadUsage("render: face " + std::to_string(f) + " names vertex " + std::to_string(v) +
                      " of " + std::to_string(vertices.size()));
      connectivity->SetValue(3 * f + k, v);
    }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(toVtkPoints(vertices));
  poly->SetPolys(uniformCells(n, 3, connectivity));
  return poly;
}

vtkSmartPointer<vtkFloatArray> toFloatArray(const std::vector<float>& values, const char* name) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(vtkIdType(values.size()));
  if (!values.empty()) std::memcpy(array->GetPointer(0), values.data(), values.size() * sizeof(float));
  return array;
}

void addScalarBar(vtkRenderer* renderer, vtkLookupTable* table, const std::string& title) {
  // Font sizes in points (scaled by the window's DPI, so a 2x export keeps the
  // proportions); the title is a separate, right-aligned text in the top-right
  // corner, because the bar's own title is centred over the narrow bar and
  // leaves the figure when it is long.
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(table);
  bar->SetNumberOfLabels(5);
  bar->SetOrientationToVertical();
  bar->SetPosition(0.82, 0.06);
  bar->SetWidth(0.14);
  bar->SetHeight(0.84);
  bar->SetBarRatio(0.35);
  bar->UnconstrainedFontSizeOn();
  // Few digits for the range at hand (a "-6.697e-05" label would leave the figure).
  const double span = table->GetRange()[1] - table->GetRange()[0];
  bar->SetLabelFormat(span >= 100 ? "%.0f" : span >= 1 ? "%.1f" : "%.3g");
  vtkTextProperty* labels = bar->GetLabelTextProperty();
  labels->SetColor(0.1, 0.1, 0.1);
  labels->ShadowOff();
  labels->ItalicOff();
  labels->BoldOff();
  labels->SetFontSize(12);
  renderer->AddActor2D(bar);

  auto caption = vtkSmartPointer<vtkTextActor>::New();
  caption->SetInput(title.c_str());
  vtkTextProperty* text = caption->GetTextProperty();
  text->SetColor(0.1, 0.1, 0.1);
  text->SetFontSize(13);
  text->BoldOn();
  text->ShadowOff();
  text->SetJustificationToRight();
  text->SetVerticalJustificationToTop();
  caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  caption->GetPositionCoordinate()->SetValue(0.985, 0.985);
  renderer->AddActor2D(caption);
}

namespace {

// A closed mesh (the body's parts are capped tubes) never shows the inside of
// its faces: culling them halves the triangles llvmpipe rasterises, the main
// cost of a morph frame. The winding decides which side is the inside; an
// open or degenerate mesh keeps both sides (lit from both, so an inward-wound
// one does not render black).
void cullHiddenSide(vtkPolyData* mesh, vtkProperty* property) {
  double bounds[6];
  mesh->GetBounds(bounds);
  const double box = (bounds[1] - bounds[0]) * (bounds[3] - bounds[2]) * (bounds[5] - bounds[4]);
  const double volume = signedVolume6(mesh) / 6.0;
  property->BackfaceCullingOff();
  property->FrontfaceCullingOff();
  if (!(box > 0) || std::abs(volume) < 0.05 * box) return;
  if (volume > 0) property->BackfaceCullingOn();
  else property->FrontfaceCullingOn();
}

}  // namespace

// Smooth shading: normals are computed per vertex, without splitting at sharp
// edges, into the mesh's own array (updateVertexNormals): the topology stays
// the input's, so moving vertices re-uploads only the vertex buffer.
vtkSmartPointer<vtkActor> newShadedMeshActor(vtkSmartPointer<vtkPolyData> mesh) {
  updateVertexNormals(mesh);
  auto mapper = vtkSmartPointer<MovingMeshMapper>::New();
  mapper->SetInputData(mesh);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToPhong();
  cullHiddenSide(mesh, actor->GetProperty());
  return actor;
}

vtkPolyData* shadedMeshSource(vtkActor* actor) {
  auto* mapper = actor ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
  vtkPolyData* mesh = mapper ? mapper->GetInput() : nullptr;
  const bool shaded = mesh && mesh->GetNumberOfPolys() > 0 && mesh->GetPointData()->GetNormals();
  return shaded ? mesh : nullptr;
}

void requireInput(const void* pointer, const char* what) {
  if (!pointer) throwBadUsage(std::string("render: ") + what + " is missing");
}

}  // namespace sf::render
