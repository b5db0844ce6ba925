#include "render/MovingMeshMapper.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>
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

// VTK's headlight alone (its default light, or one the scene set the same way).
bool onlyAHeadlight(vtkRenderer* renderer) {
  vtkLightCollection* lights = renderer->GetLights();
  if (lights->GetNumberOfItems() != 1) return false;
  auto* light = vtkLight::SafeDownCast(lights->GetItemAsObject(0));
  return light && light->GetSwitch() && light->LightTypeIsHeadlight() && !light->GetPositional();
}

bool MovingMeshMapper::drawnByCpu(vtkRenderer* renderer, vtkActor* actor) {
  vtkPolyData* poly = this->GetInput();
  vtkProperty* p = actor->GetProperty();
  int cellFlag = 0;
  const bool scalars = poly && this->GetScalarVisibility() &&
                       vtkAbstractMapper::GetScalars(poly, this->ScalarMode, this->ArrayAccessMode, this->ArrayId,
                                                     this->ArrayName, cellFlag) != nullptr;
  return !renderer->GetSelector() && drawer_.usable() &&
         vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) &&
         poly && poly->GetPoints() && vtkFloatArray::SafeDownCast(poly->GetPoints()->GetData()) &&
         vtkFloatArray::SafeDownCast(poly->GetPointData()->GetNormals()) && !scalars &&
         actor->GetIsIdentity() && !actor->GetTexture() && p->GetRepresentation() == VTK_SURFACE &&
         p->GetLighting() && p->GetInterpolation() != VTK_FLAT && !p->GetEdgeVisibility() &&
         !p->GetVertexVisibility() && p->GetOpacity() >= 1.0 && onlyAHeadlight(renderer) &&
         poly->GetVerts()->GetNumberOfCells() == 0 && poly->GetLines()->GetNumberOfCells() == 0 &&
         poly->GetStrips()->GetNumberOfCells() == 0 && updateTriangles(poly);
}

// The polygons as vertex index triples, while they are all triangles.
bool MovingMeshMapper::updateTriangles(vtkPolyData* poly) {
  vtkCellArray* polys = poly->GetPolys();
  if (polys->GetNumberOfConnectivityIds() != 3 * polys->GetNumberOfCells()) return false;
  if (polys->GetMTime() == trianglesTime_ && triangles_.size() == size_t(polys->GetNumberOfConnectivityIds()))
    return true;
  vtkDataArray* ids = polys->GetConnectivityArray();
  triangles_.resize(size_t(ids->GetNumberOfTuples()));
  const vtkIdType points = poly->GetNumberOfPoints();
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i) {
    const auto id = vtkIdType(ids->GetComponent(i, 0));
    if (id < 0 || id >= points) return false;
    triangles_[size_t(i)] = uint32_t(id);
  }
  trianglesTime_ = polys->GetMTime();
  return true;
}

void MovingMeshMapper::RenderPiece(vtkRenderer* renderer, vtkActor* actor) {
  drewOnCpu_ = drawnByCpu(renderer, actor);
  if (!drewOnCpu_) return Superclass::RenderPiece(renderer, actor);
  vtkPolyData* poly = this->GetInput();
  vtkProperty* p = actor->GetProperty();
  auto* light = vtkLight::SafeDownCast(renderer->GetLights()->GetItemAsObject(0));
  PointSplatter::MeshShading shading;
  for (int k = 0; k < 3; ++k) {
    const double lightColour = light->GetDiffuseColor()[k] * light->GetIntensity();
    shading.ambient[k] = float(p->GetAmbient() * p->GetAmbientColor()[k]);
    shading.diffuse[k] = float(p->GetDiffuse() * p->GetDiffuseColor()[k] * lightColour);
    shading.specular[k] = float(p->GetSpecular() * p->GetSpecularColor()[k] * lightColour);
  }
  shading.specularPower = float(p->GetSpecularPower());
  shading.opacity = float(p->GetOpacity());
  shading.cullBack = p->GetBackfaceCulling();
  shading.cullFront = p->GetFrontfaceCulling();
  int viewport[4];
  currentViewport(renderer, viewport);
  double worldToClip[16], worldToView[16];
  cameraMatrices(renderer, actor, worldToClip, worldToView);
  auto* points = vtkFloatArray::SafeDownCast(poly->GetPoints()->GetData());
  auto* normals = vtkFloatArray::SafeDownCast(poly->GetPointData()->GetNormals());
  splatter_.splatTriangles(points->GetPointer(0), normals->GetPointer(0), size_t(points->GetNumberOfTuples()),
                           triangles_.data(), triangles_.size() / 3, worldToClip, worldToView, shading,
                           viewport[2], viewport[3]);
  if (drawer_.draw(renderer, splatter_, viewport)) return;
  drewOnCpu_ = false;
  Superclass::RenderPiece(renderer, actor);
}

void MovingMeshMapper::ReleaseGraphicsResources(vtkWindow* window) {
  drawer_.release(window);
  Superclass::ReleaseGraphicsResources(window);
}

}  // namespace sf::render
