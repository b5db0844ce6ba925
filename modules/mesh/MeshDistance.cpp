#include "mesh/MeshDistance.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sf {

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Voronoi regions of the triangle's vertices, edges and face (Ericson, RTCD 5.1.5).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.f && d2 <= 0.f) return a;
  const Vec3 bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.f && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.f && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = va + vb + vc;
  if (!(std::fabs(denom) > 0.f)) return a;  // degenerate triangle
  const float v = vb / denom, w = vc / denom;
  return a + ab * v + ac * w;
}

Eigen::Vector3i MeshDistance::Grid::cellOf(const Vec3& p) const {
  Eigen::Vector3i c;
  for (int i = 0; i < 3; ++i)
    c[i] = std::clamp(int(std::floor((p[i] - origin[i]) / cell)), 0, dims[i] - 1);
  return c;
}

void MeshDistance::buildGrid(Grid& g, int itemCount, float cell, const std::vector<Vec3>& lo,
                             const std::vector<Vec3>& hi) {
  Vec3 bmin = lo.front(), bmax = hi.front();
  for (int i = 0; i < itemCount; ++i) {
    bmin = bmin.cwiseMin(lo[i]);
    bmax = bmax.cwiseMax(hi[i]);
  }
  g.origin = bmin;
  g.cell = cell;
  for (int i = 0; i < 3; ++i) g.dims[i] = std::max(1, int(std::ceil((bmax[i] - bmin[i]) / cell)) + 1);
  const int cells = g.dims.prod();
  std::vector<int> count(cells + 1, 0);
  auto forCells = [&](int i, auto f) {
    const Eigen::Vector3i a = g.cellOf(lo[i]), b = g.cellOf(hi[i]);
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) f(g.index({x, y, z}));
  };
  for (int i = 0; i < itemCount; ++i) forCells(i, [&](int c) { ++count[c + 1]; });
  for (int c = 0; c < cells; ++c) count[c + 1] += count[c];
  g.start = count;
  g.items.resize(count[cells]);
  for (int i = 0; i < itemCount; ++i) forCells(i, [&](int c) { g.items[count[c]++] = i; });
}

MeshDistance::MeshDistance(std::vector<Vec3> vertices, std::vector<Triangle> faces, float cellMm)
    : vertices_(std::move(vertices)), faces_(std::move(faces)) {
  if (vertices_.empty() || faces_.empty()) throwBadInput("", "mesh distance: the mesh is empty");
  const int nv = int(vertices_.size());
  std::vector<Vec3> lo(faces_.size()), hi(faces_.size());
  for (size_t f = 0; f < faces_.size(); ++f) {
    for (int i : faces_[f])
      if (i < 0 || i >= nv)
        throwBadInput("", "mesh distance: face " + std::to_string(f) + " names vertex " +
                              std::to_string(i) + " of " + std::to_string(nv));
    const Vec3 &a = vertices_[faces_[f][0]], &b = vertices_[faces_[f][1]], &c = vertices_[faces_[f][2]];
    lo[f] = a.cwiseMin(b).cwiseMin(c);
    hi[f] = a.cwiseMax(b).cwiseMax(c);
  }
  if (cellMm <= 0.f) {
    // A triangle and a half across a cell: few triangles per cell, few empty shells.
    double extent = 0;
    for (size_t f = 0; f < faces_.size(); ++f) extent += (hi[f] - lo[f]).maxCoeff();
    cellMm = std::max(1.f, 1.5f * float(extent / double(faces_.size())));
    Vec3 bmin = vertices_.front(), bmax = bmin;
    for (const Vec3& v : vertices_) { bmin = bmin.cwiseMin(v); bmax = bmax.cwiseMax(v); }
    // Keep the grid below ~4M cells whatever the mesh.
    const Vec3 size = (bmax - bmin).cwiseMax(Vec3::Constant(1.f));
    cellMm = std::max(cellMm, std::cbrt(size.prod() / 4e6f));
  }
  buildGrid(faceGrid_, int(faces_.size()), cellMm, lo, hi);
  buildGrid(vertexGrid_, nv, cellMm, vertices_, vertices_);
}

namespace {

// Distance from p to the box of cell c (0 inside).
float boxDistanceImpl(const Vec3& origin, float cell, const Eigen::Vector3i& c, const Vec3& p) {
  float d2 = 0.f;
  for (int i = 0; i < 3; ++i) {
    const float lo = origin[i] + float(c[i]) * cell, hi = lo + cell;
    const float d = p[i] < lo ? lo - p[i] : (p[i] > hi ? p[i] - hi : 0.f);
    d2 += d * d;
  }
  return std::sqrt(d2);
}

}  // namespace

float MeshDistance::boxDistance(const Grid& g, const Eigen::Vector3i& c, const Vec3& p) {
  return boxDistanceImpl(g.origin, g.cell, c, p);
}

template <class Visit>
void MeshDistance::search(const Grid& g, const Vec3& p, float& best, Visit visit) const {
  const Eigen::Vector3i c = g.cellOf(p);
  const int maxShell = g.dims.maxCoeff();
  for (int s = 0; s <= maxShell; ++s) {
    const Eigen::Vector3i a = (c.array() - s).max(0), b = (c.array() + s).min(g.dims.array() - 1);
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) {
          // Only the new shell: cells at Chebyshev distance s from c.
          if (std::max({std::abs(x - c.x()), std::abs(y - c.y()), std::abs(z - c.z())}) != s) continue;
          if (boxDistance(g, {x, y, z}, p) > best) continue;  // nothing in it can be closer
          const int cell = g.index({x, y, z});
          for (int j = g.start[cell]; j < g.start[cell + 1]; ++j) visit(g.items[j]);
        }
    // Distance from p to the nearest point outside the searched block.
    float reach = std::numeric_limits<float>::max();
    bool whole = true;
    for (int i = 0; i < 3; ++i) {
      if (a[i] > 0) { reach = std::min(reach, p[i] - (g.origin[i] + a[i] * g.cell)); whole = false; }
      if (b[i] < g.dims[i] - 1) { reach = std::min(reach, g.origin[i] + (b[i] + 1) * g.cell - p[i]); whole = false; }
    }
    if (whole || best <= reach) return;
  }
}

float MeshDistance::distance(const Vec3& p, int* face) const {
  float best2 = std::numeric_limits<float>::max(), best = best2;
  int bestFace = -1;
  search(faceGrid_, p, best, [&](int f) {
    const Triangle& t = faces_[f];
    const float d2 = (closestPointOnTriangle(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]) - p)
                         .squaredNorm();
    if (d2 < best2) { best2 = d2; best = std::sqrt(d2); bestFace = f; }
  });
  if (face) *face = bestFace;
  return best;
}

std::vector<float> MeshDistance::distances(const std::vector<Vec3>& points) const {
  std::vector<float> out(points.size());
  for (size_t i = 0; i < points.size(); ++i) out[i] = distance(points[i]);
  return out;
}

int MeshDistance::nearestVertex(const Vec3& p) const {
  float best2 = std::numeric_limits<float>::max(), best = best2;
  int bestVertex = -1;
  search(vertexGrid_, p, best, [&](int v) {
    const float d2 = (vertices_[v] - p).squaredNorm();
    if (d2 < best2) { best2 = d2; best = std::sqrt(d2); bestVertex = v; }
  });
  return bestVertex;
}

}  // namespace sf
