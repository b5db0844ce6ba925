#include "render/MeshNormals.h"

#include "core/Error.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace sf::render {
namespace {

// The normals array of `mesh`, made once with the right size.
vtkFloatArray* normalsArray(vtkPolyData* mesh, vtkIdType vertexCount) {
  auto* normals = vtkFloatArray::SafeDownCast(mesh->GetPointData()->GetNormals());
  if (normals && normals->GetNumberOfComponents() == 3 && normals->GetNumberOfTuples() == vertexCount)
    return normals;
  vtkNew<vtkFloatArray> fresh;
  fresh->SetName("Normals");
  fresh->SetNumberOfComponents(3);
  fresh->SetNumberOfTuples(vertexCount);
  mesh->GetPointData()->SetNormals(fresh);
  return fresh;
}

// Adds each triangle's cross product (twice its area along its normal) to its
// three vertices. `Ids` is the cell array's 32- or 64-bit connectivity.
template <class Id>
void accumulateFaceNormals(const float* p, const Id* offsets, const Id* ids, vtkIdType cellCount,
                           float* n) {
  for (vtkIdType c = 0; c < cellCount; ++c) {
    if (offsets[c + 1] - offsets[c] != 3) continue;
    const Id* f = ids + offsets[c];
    const float* a = p + 3 * f[0];
    const float* b = p + 3 * f[1];
    const float* d = p + 3 * f[2];
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const float v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const float cross[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                            u[0] * v[1] - u[1] * v[0]};
    for (int k = 0; k < 3; ++k) {
      float* out = n + 3 * f[k];
      out[0] += cross[0];
      out[1] += cross[1];
      out[2] += cross[2];
    }
  }
}

template <class Id>
double sumTripleProducts(const float* p, const Id* offsets, const Id* ids, vtkIdType cellCount) {
  double sum = 0;
  for (vtkIdType c = 0; c < cellCount; ++c) {
    if (offsets[c + 1] - offsets[c] != 3) continue;
    const Id* f = ids + offsets[c];
    const float* a = p + 3 * f[0];
    const float* b = p + 3 * f[1];
    const float* d = p + 3 * f[2];
    sum += double(a[0]) * (double(b[1]) * d[2] - double(b[2]) * d[1]) +
           double(a[1]) * (double(b[2]) * d[0] - double(b[0]) * d[2]) +
           double(a[2]) * (double(b[0]) * d[1] - double(b[1]) * d[0]);
  }
  return sum;
}

void normalise(float* n, vtkIdType vertexCount) {
  for (vtkIdType i = 0; i < vertexCount; ++i, n += 3) {
    const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length > 0.f) {
      n[0] /= length, n[1] /= length, n[2] /= length;
    } else {
      n[0] = 0.f, n[1] = 0.f, n[2] = 1.f;
    }
  }
}

}  // namespace

void updateVertexNormals(vtkPolyData* mesh) {
  if (!mesh || !mesh->GetPoints() || !mesh->GetPolys())
    throwBadUsage("render: vertex normals need a mesh with points and faces");
  auto* points = vtkFloatArray::SafeDownCast(mesh->GetPoints()->GetData());
  if (!points) throw Error(ErrorKind::Internal, "render: mesh points are not float");
  const vtkIdType vertexCount = mesh->GetNumberOfPoints();
  vtkFloatArray* normals = normalsArray(mesh, vertexCount);
  float* n = normals->GetPointer(0);
  std::fill(n, n + 3 * vertexCount, 0.f);
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType cellCount = polys->GetNumberOfCells();
  const float* p = points->GetPointer(0);
  if (polys->IsStorage64Bit())
    accumulateFaceNormals(p, polys->GetOffsetsArray64()->GetPointer(0),
                          polys->GetConnectivityArray64()->GetPointer(0), cellCount, n);
  else
    accumulateFaceNormals(p, polys->GetOffsetsArray32()->GetPointer(0),
                          polys->GetConnectivityArray32()->GetPointer(0), cellCount, n);
  normalise(n, vertexCount);
  normals->Modified();
}

double signedVolume6(vtkPolyData* mesh) {
  auto* points = mesh && mesh->GetPoints() ? vtkFloatArray::SafeDownCast(mesh->GetPoints()->GetData()) : nullptr;
  if (!points || !mesh->GetPolys()) return 0.0;
  vtkCellArray* polys = mesh->GetPolys();
  const float* p = points->GetPointer(0);
  if (polys->IsStorage64Bit())
    return sumTripleProducts(p, polys->GetOffsetsArray64()->GetPointer(0),
                             polys->GetConnectivityArray64()->GetPointer(0), polys->GetNumberOfCells());
  return sumTripleProducts(p, polys->GetOffsetsArray32()->GetPointer(0),
                           polys->GetConnectivityArray32()->GetPointer(0), polys->GetNumberOfCells());
}

}  // namespace sf::render
