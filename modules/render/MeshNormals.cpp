#include "render/MeshNormals.h"

#include "core/Error.h"
#include "core/ParallelFor.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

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

// The triangles of a cell array and, per vertex, the triangles using it (in
// triangle order): the normals are then gathered per vertex, so both cores
// can share the work with no two writing the same vertex.
struct VertexTriangles {
  const vtkCellArray* polys = nullptr;
  vtkMTimeType time = 0;
  vtkIdType vertexCount = 0;
  std::vector<uint32_t> corners;    // 3 vertex indices per triangle
  std::vector<uint32_t> first;      // per vertex: its first entry in `triangles` (vertexCount + 1)
  std::vector<uint32_t> triangles;  // triangle indices, grouped by vertex
};

// Kept for the last mesh seen by this thread: a morph moves the vertices of
// the same faces frame after frame (the MTime is VTK's global counter, so a
// new cell array at the same address does not match).
const VertexTriangles& vertexTriangles(vtkCellArray* polys, vtkIdType vertexCount) {
  thread_local VertexTriangles cache;
  if (cache.polys == polys && cache.time == polys->GetMTime() && cache.vertexCount == vertexCount) return cache;
  cache.corners.clear();
  forEachTriangle(polys, [&](vtkIdType i, vtkIdType j, vtkIdType k) {
    for (const vtkIdType v : {i, j, k}) {
      if (v < 0 || v >= vertexCount) throw Error(ErrorKind::Internal, "render: a face refers to a missing vertex");
      cache.corners.push_back(uint32_t(v));
    }
  });
  cache.first.assign(size_t(vertexCount) + 1, 0);
  for (const uint32_t v : cache.corners) ++cache.first[v + 1];
  for (size_t v = 0; v < size_t(vertexCount); ++v) cache.first[v + 1] += cache.first[v];
  cache.triangles.resize(cache.corners.size());
  std::vector<uint32_t> next(cache.first.begin(), cache.first.end() - 1);
  for (size_t c = 0; c < cache.corners.size(); ++c) cache.triangles[next[cache.corners[c]]++] = uint32_t(c / 3);
  cache.polys = polys;
  cache.time = polys->GetMTime();
  cache.vertexCount = vertexCount;
  return cache;
}

// Each triangle's cross product (twice its area along its normal).
void faceCrossProducts(const VertexTriangles& mesh, const float* p, std::vector<float>& cross) {
  const size_t count = mesh.corners.size() / 3;
  cross.resize(3 * count);
  const size_t threads = detail::cores();
  parallelFor(threads, [&](size_t thread) {
    for (size_t t = count * thread / threads, end = count * (thread + 1) / threads; t < end; ++t) {
      const float *a = p + 3 * mesh.corners[3 * t], *b = p + 3 * mesh.corners[3 * t + 1],
                  *d = p + 3 * mesh.corners[3 * t + 2];
      const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const float v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
      float* c = &cross[3 * t];
      c[0] = u[1] * v[2] - u[2] * v[1];
      c[1] = u[2] * v[0] - u[0] * v[2];
      c[2] = u[0] * v[1] - u[1] * v[0];
    }
  });
}

// Per vertex, the sum of its triangles' cross products, normalised; +Z
// without a face of non-zero area.
void gatherNormals(const VertexTriangles& mesh, const std::vector<float>& cross, float* n) {
  const size_t count = size_t(mesh.vertexCount);
  const size_t threads = detail::cores();
  parallelFor(threads, [&](size_t thread) {
    for (size_t v = count * thread / threads, end = count * (thread + 1) / threads; v < end; ++v) {
      float sum[3] = {0.f, 0.f, 0.f};
      for (uint32_t k = mesh.first[v]; k < mesh.first[v + 1]; ++k)
        for (int axis = 0; axis < 3; ++axis) sum[axis] += cross[3 * size_t(mesh.triangles[k]) + size_t(axis)];
      const float length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
      float* out = n + 3 * v;
      if (length > 0.f) {
        out[0] = sum[0] / length, out[1] = sum[1] / length, out[2] = sum[2] / length;
      } else {
        out[0] = 0.f, out[1] = 0.f, out[2] = 1.f;
      }
    }
  });
}

}  // namespace

void updateVertexNormals(vtkPolyData* mesh) {
  if (!mesh || !mesh->GetPoints() || !mesh->GetPolys())
    throwBadUsage("render: vertex normals need a mesh with points and faces");
  auto* points = vtkFloatArray::SafeDownCast(mesh->GetPoints()->GetData());
  if (!points) throw Error(ErrorKind::Internal, "render: mesh points are not float");
  const vtkIdType vertexCount = mesh->GetNumberOfPoints();
  vtkFloatArray* normals = normalsArray(mesh, vertexCount);
  const VertexTriangles& triangles = vertexTriangles(mesh->GetPolys(), vertexCount);
  thread_local std::vector<float> cross;  // per triangle; kept between the frames of a morph
  faceCrossProducts(triangles, points->GetPointer(0), cross);
  gatherNormals(triangles, cross, normals->GetPointer(0));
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
