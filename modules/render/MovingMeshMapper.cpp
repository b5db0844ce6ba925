#include "render/MovingMeshMapper.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace sf::render {

vtkStandardNewMacro(MovingMeshMapper);

bool MovingMeshMapper::IndexState::operator==(const IndexState& o) const {
  return std::equal(cells, cells + 4, o.cells) && representation == o.representation &&
         edges == o.edges && vertices == o.vertices;
}

void MovingMeshMapper::ComputeBounds() {
  vtkPolyData* mesh = this->GetInput();
  auto* points = mesh && mesh->GetPoints() ? vtkFloatArray::SafeDownCast(mesh->GetPoints()->GetData()) : nullptr;
  if (!points || points->GetNumberOfTuples() == 0) return Superclass::ComputeBounds();
  const float* p = points->GetPointer(0);
  float lo[3] = {p[0], p[1], p[2]}, hi[3] = {p[0], p[1], p[2]};
  for (vtkIdType i = 0, n = points->GetNumberOfTuples(); i < n; ++i, p += 3)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  for (int a = 0; a < 3; ++a) {
    this->Bounds[2 * a] = lo[a];
    this->Bounds[2 * a + 1] = hi[a];
  }
}

void MovingMeshMapper::BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) {
  vtkCellArray* cells[4] = {poly->GetVerts(), poly->GetLines(), poly->GetPolys(), poly->GetStrips()};
  IndexState state;
  for (int k = 0; k < 4; ++k) state.cells[k] = cells[k]->GetNumberOfCells() ? cells[k]->GetMTime() : 0;
  state.representation = actor->GetProperty()->GetRepresentation();
  state.edges = actor->GetProperty()->GetEdgeVisibility();
  state.vertices = actor->GetProperty()->GetVertexVisibility();
  // Polygons of more than 3 corners are split by their points' positions,
  // and picking draws its own ids: then the index buffer follows the points.
  const bool trianglesOnly =
      cells[2]->GetNumberOfConnectivityIds() == 3 * cells[2]->GetNumberOfCells() &&
      cells[3]->GetNumberOfCells() == 0 && !renderer->GetSelector() &&
      !poly->GetPointData()->GetAttribute(vtkDataSetAttributes::EDGEFLAG);
  if (trianglesOnly && haveBuilt_ && state == built_) return;
  Superclass::BuildIBO(renderer, actor, poly);
  built_ = state;
  haveBuilt_ = trianglesOnly;
}

}  // namespace sf::render
