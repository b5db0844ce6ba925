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

// Calls visit(i, j, k) with the vertex indices of every triangle of `polys`,
// reading the cell array's 32- or 64-bit storage directly.
template <class Visit>
void forEachTriangle(vtkCellArray* polys, Visit&& visit) {
  const vtkIdType cellCount = polys->GetNumberOfCells();
  auto run = [&](const auto* offsets, const auto* ids) {
    for (vtkIdType c = 0; c < cellCount; ++c) {
      if (offsets[c + 1] - offsets[c] != 3) continue;
      const auto* f = ids + offsets[c];
      visit(vtkIdType(f[0]), vtkIdType(f[1]), vtkIdType(f[2]));
    }
  };
  if (polys->IsStorage64Bit())
    run(polys->GetOffsetsArray64()->GetPointer(0), polys->GetConnectivityArray64()->GetPointer(0));
  else
    run(polys->GetOffsetsArray32()->GetPointer(0), polys->GetConnectivityArray32()->GetPointer(0));
}

// Adds each triangle's cross product (twice its area along its normal) to its
// three vertices.
void accumulateFaceNormals(vtkCellArray* polys, const float* p, float* n) {
  forEachTriangle(polys, [&](vtkIdType i, vtkIdType j, vtkIdType k) {
    const float *a = p + 3 * i, *b = p + 3 * j, *d = p + 3 * k;
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const float v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const float cross[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                            u[0] * v[1] - u[1] * v[0]};
    for (const vtkIdType vertex : {i, j, k})
      for (int axis = 0; axis < 3; ++axis) n[3 * vertex + axis] += cross[axis];
  });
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
  accumulateFaceNormals(mesh->GetPolys(), points->GetPointer(0), n);
  normalise(n, vertexCount);
  normals->Modified();
}

double signedVolume6(vtkPolyData* mesh) {
  auto* points = mesh && mesh->GetPoints() ? vtkFloatArray::SafeDownCast(mesh->GetPoints()->GetData()) : nullptr;
  if (!points || !mesh->GetPolys()) return 0.0;
  const float* p = points->GetPointer(0);
  double sum = 0;  // a . (b x d) per triangle: six times the signed volume
  forEachTriangle(mesh->GetPolys(), [&](vtkIdType i, vtkIdType j, vtkIdType k) {
    const float *a = p + 3 * i, *b = p + 3 * j, *d = p + 3 * k;
    sum += double(a[0]) * (double(b[1]) * d[2] - double(b[2]) * d[1]) +
           double(a[1]) * (double(b[2]) * d[0] - double(b[0]) * d[2]) +
           double(a[2]) * (double(b[0]) * d[1] - double(b[1]) * d[0]);
  });
  return sum;
}

}  // namespace sf::render
