#include "measure/BodyVolume.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sf {
namespace {

struct Box {  // in float, as the vertices: exact
  Vec3 lo = Vec3::Constant(std::numeric_limits<float>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<float>::infinity());
  void add(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Box meet(const Box& o) const { return {lo.cwiseMax(o.lo), hi.cwiseMin(o.hi)}; }
  Box join(const Box& o) const { return {lo.cwiseMin(o.lo), hi.cwiseMax(o.hi)}; }
  bool empty() const { return !(lo.x() < hi.x() && lo.y() < hi.y() && lo.z() < hi.z()); }
};

// The faces of one part of the body (grouped by their first vertex's part
// label), as runs of up to kRun consecutive faces of the mesh with their
// bounds (a fifth of a tube's ring: the runs let a box skip most faces), with
// their 6 x signed volume, bounds and closedness.
constexpr uint32_t kRun = 32;
struct FaceRun {
  uint32_t first = 0, count = 0;
  Box box;
};
struct Component {
  std::vector<FaceRun> runs;
  double sixVolume = 0;  // signed: > 0 when the faces point outwards
  Box box;
  Vec3d areaSum = Vec3d::Zero();  // of the faces' area vectors (x 2)
  double area = 0;                // of their L1 norms (x 2; no square root per face)
  // A closed surface's area vectors sum to zero; an open one's do not (by the
  // area of its holes, seen along their axis). Cheaper than matching edges.
  bool closed() const { return areaSum.norm() <= 1e-6 * area; }
};

// One pass over the faces: the parts' runs, volumes, bounds and closedness.
// Volumes relative to a point on the body, not the origin: the tetrahedra
// stay small and the double sums exact to far below a millilitre.
std::vector<Component> partsOf(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                               const std::vector<uint8_t>& vertexPart) {
  std::vector<Component> parts;
  int index[256];
  std::fill(std::begin(index), std::end(index), -1);
  const Vec3d ref = vertices.empty() ? Vec3d(Vec3d::Zero()) : Vec3d(vertices.front().cast<double>());
  Component* c = nullptr;
  for (uint32_t k = 0; k < uint32_t(faces.size()); ++k) {
    const Triangle& t = faces[k];
    int& slot = index[vertexPart[size_t(t[0])]];
    if (slot < 0) {
      slot = int(parts.size());
      parts.emplace_back();
      c = nullptr;  // the vector may have moved
    }
    Component& part = parts[size_t(slot)];
    if (c != &part || part.runs.back().count == kRun || part.runs.back().first + part.runs.back().count != k)
      part.runs.push_back({k, 0, {}});
    c = &part;
    FaceRun& run = part.runs.back();
    ++run.count;
    const Vec3d a = vertices[size_t(t[0])].cast<double>() - ref;
    const Vec3d b = vertices[size_t(t[1])].cast<double>() - ref;
    const Vec3d d = vertices[size_t(t[2])].cast<double>() - ref;
    part.sixVolume += a.dot(b.cross(d));
    // The area vectors in float: only their sum's size against the area matters.
    const Vec3 n = (vertices[size_t(t[1])] - vertices[size_t(t[0])]).cross(vertices[size_t(t[2])] - vertices[size_t(t[0])]);
    part.areaSum += n.cast<double>();
    part.area += double(n.lpNorm<1>());
    for (int32_t v : t) run.box.add(vertices[size_t(v)]);
  }
  for (Component& part : parts)
    for (const FaceRun& run : part.runs) part.box = part.box.join(run.box);
  return parts;
}

bool meets(const Box& a, const Box& b) {
  return a.lo.x() <= b.hi.x() && a.hi.x() >= b.lo.x() && a.lo.y() <= b.hi.y() && a.hi.y() >= b.lo.y() &&
         a.lo.z() <= b.hi.z() && a.hi.z() >= b.lo.z();
}

// Calls visit(face index) for the component's faces whose bounds meet the box.
template <class Visit>
void forFacesIn(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces, const Component& c,
                const Box& box, Visit&& visit) {
  for (const FaceRun& run : c.runs) {
    if (!meets(run.box, box)) continue;
    for (uint32_t k = run.first; k < run.first + run.count; ++k) {
      Box face;
      for (int32_t v : faces[k]) face.add(vertices[size_t(v)]);
      if (meets(face, box)) visit(k);
    }
  }
}

// Edge function of the directed edge p->q at r (> 0: r left of it), computed
// from the edge's lower endpoint either way round, so that the two faces
// sharing an edge get exactly opposite values and a ray through the edge
// crosses exactly one of them.
double edgeFunction(const Vec2& p, const Vec2& q, const Vec2& r) {
  const bool forward = p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  const Vec2& s = forward ? p : q;
  const Vec2& e = forward ? q : p;
  const double value = (double(e.x()) - s.x()) * (double(r.y()) - s.y()) -
                       (double(e.y()) - s.y()) * (double(r.x()) - s.x());
  return forward ? value : -value;
}

// The top-left fill rule for a counter-clockwise triangle: points on its left
// and top edges are inside, those on the others are not.
bool topLeft(const Vec2& p, const Vec2& q) {
  return q.y() < p.y() || (q.y() == p.y() && q.x() < p.x());
}

struct RayHit {
  uint32_t cell;
  float z;
  uint8_t part;  // 0 or 1: which of the pair
  bool enters;   // going up, the ray enters the part's solid here
};

// Vertical rays through the centres of a grid of cells over a box's footprint.
struct RayGrid {
  double x0, y0, dx, dy;
  size_t nx, ny;
  RayGrid(const Box& box, double step)
      : x0(box.lo.x()), y0(box.lo.y()),
        nx(size_t(std::max(1.0, std::ceil((box.hi.x() - box.lo.x()) / step)))),
        ny(size_t(std::max(1.0, std::ceil((box.hi.y() - box.lo.y()) / step)))) {
    dx = (box.hi.x() - box.lo.x()) / double(nx);
    dy = (box.hi.y() - box.lo.y()) / double(ny);
  }
  Vec2 centre(size_t i, size_t j) const {
    return Vec2(float(x0 + (double(i) + 0.5) * dx), float(y0 + (double(j) + 0.5) * dy));
  }
  size_t cells() const { return nx * ny; }
};

// The crossings, with z inside the box, of the grid's rays with the
// component's faces (a face's hits are where the ray passes through it).
void addHits(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces, const Component& c,
             uint8_t part, const Box& box, const RayGrid& grid, std::vector<RayHit>& hits) {
  const double orientation = c.sixVolume > 0 ? 1.0 : -1.0;
  forFacesIn(vertices, faces, c, box, [&](uint32_t k) {
    const Triangle& t = faces[k];
    const Vec3 &A = vertices[size_t(t[0])], &B = vertices[size_t(t[1])], &C = vertices[size_t(t[2])];
    const double xLo = std::min({A.x(), B.x(), C.x()}), xHi = std::max({A.x(), B.x(), C.x()});
    const double yLo = std::min({A.y(), B.y(), C.y()}), yHi = std::max({A.y(), B.y(), C.y()});
    const long i0 = std::max(0L, long(std::ceil((xLo - grid.x0) / grid.dx - 0.5)));
    const long i1 = std::min(long(grid.nx) - 1, long(std::floor((xHi - grid.x0) / grid.dx - 0.5)));
    const long j0 = std::max(0L, long(std::ceil((yLo - grid.y0) / grid.dy - 0.5)));
    const long j1 = std::min(long(grid.ny) - 1, long(std::floor((yHi - grid.y0) / grid.dy - 0.5)));
    if (i0 > i1 || j0 > j1) return;  // no ray centre under the face (most wall faces)
    Vec2 a(A.x(), A.y()), b(B.x(), B.y()), cc(C.x(), C.y());
    float za = A.z(), zb = B.z(), zc = C.z();
    double area = edgeFunction(a, b, cc);
    if (area == 0) return;  // seen edge-on: no ray crosses it
    // The outward normal's z has the sign of area x orientation: up and out = leaving.
    const bool enters = area * orientation < 0;
    if (area < 0) {  // counter-clockwise for the fill rule
      std::swap(b, cc);
      std::swap(zb, zc);
      area = -area;
    }
    auto inside = [](double w, const Vec2& p, const Vec2& q) { return w > 0 || (w == 0 && topLeft(p, q)); };
    for (long i = i0; i <= i1; ++i)
      for (long j = j0; j <= j1; ++j) {
        const Vec2 r = grid.centre(size_t(i), size_t(j));
        const double w0 = edgeFunction(b, cc, r), w1 = edgeFunction(cc, a, r), w2 = edgeFunction(a, b, r);
        if (!inside(w0, b, cc) || !inside(w1, cc, a) || !inside(w2, a, b)) continue;
        const double z = (w0 * za + w1 * zb + w2 * zc) / area;
        if (z >= box.lo.z() && z < box.hi.z())
          hits.push_back({uint32_t(size_t(i) * grid.ny + size_t(j)), float(z), part, enters});
      }
  });
}

// Per ray: inside the component at the box's floor (z = box.lo.z)? From the
// component's horizontal section there: a ray is inside where a line along x
// through it crosses the section an odd number of times to its left.
std::vector<bool> insideAtFloor(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                                const Component& c, const Box& box, const RayGrid& grid) {
  const double z = box.lo.z();
  std::vector<std::pair<Vec2, Vec2>> section;  // (x, y) segments
  Box plane;  // all of the plane z: the section's faces anywhere in x and y
  plane.lo = Vec3(-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(), float(z));
  plane.hi = Vec3(std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(), float(z));
  forFacesIn(vertices, faces, c, plane, [&](uint32_t k) {
    const Triangle& t = faces[k];
    Vec2 ends[2];
    int found = 0;
    for (int e = 0; e < 3; ++e) {  // half-open: z >= plane is above
      const Vec3& p = vertices[size_t(t[e])];
      const Vec3& q = vertices[size_t(t[(e + 1) % 3])];
      if ((p.z() >= z) == (q.z() >= z) || found == 2) continue;
      const double s = (z - p.z()) / (double(q.z()) - p.z());
      ends[found++] = Vec2(float(p.x() + s * (double(q.x()) - p.x())), float(p.y() + s * (double(q.y()) - p.y())));
    }
    if (found == 2) section.emplace_back(ends[0], ends[1]);
  });
  std::vector<bool> inside(grid.cells(), false);
  std::vector<double> xs;
  for (size_t j = 0; j < grid.ny; ++j) {
    const double y = grid.centre(0, j).y();
    xs.clear();
    for (const auto& [p, q] : section)
      if ((p.y() >= y) != (q.y() >= y))
        xs.push_back(p.x() + (y - p.y()) / (double(q.y()) - p.y()) * (double(q.x()) - p.x()));
    std::sort(xs.begin(), xs.end());
    size_t left = 0;
    for (size_t i = 0; i < grid.nx; ++i) {
      const double x = grid.centre(i, j).x();
      while (left < xs.size() && xs[left] < x) ++left;
      inside[i * grid.ny + j] = left % 2 == 1;
    }
  }
  return inside;
}

// The volume inside both components within the box, mm^3: along each ray,
// the length inside both solids, times the cell's area.
double sharedVolume(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                    const Component& first, const Component& second, const Box& box, double step) {
  const RayGrid grid(box, step);
  std::vector<RayHit> hits;
  addHits(vertices, faces, first, 0, box, grid, hits);
  addHits(vertices, faces, second, 1, box, grid, hits);
  // By ray (counting sort), then by height within each ray (a few hits each).
  std::vector<uint32_t> rayStart(grid.cells() + 1, 0);
  for (const RayHit& h : hits) ++rayStart[h.cell + 1];
  for (size_t c = 0; c < grid.cells(); ++c) rayStart[c + 1] += rayStart[c];
  std::vector<RayHit> byRay(hits.size());
  std::vector<uint32_t> fill(rayStart.begin(), rayStart.end() - 1);
  for (const RayHit& h : hits) byRay[fill[h.cell]++] = h;
  for (size_t c = 0; c < grid.cells(); ++c)
    std::sort(byRay.begin() + rayStart[c], byRay.begin() + rayStart[c + 1],
              [](const RayHit& p, const RayHit& q) { return p.z < q.z; });
  hits.swap(byRay);
  const std::vector<bool> start[2] = {insideAtFloor(vertices, faces, first, box, grid),
                                      insideAtFloor(vertices, faces, second, box, grid)};
  double length = 0;
  size_t k = 0;
  for (uint32_t cell = 0; cell < grid.cells(); ++cell) {
    int depth[2] = {int(start[0][cell]), int(start[1][cell])};
    double z = box.lo.z();
    for (; k < hits.size() && hits[k].cell == cell; ++k) {
      if (depth[0] > 0 && depth[1] > 0) length += double(hits[k].z) - z;
      z = hits[k].z;
      depth[hits[k].part] += hits[k].enters ? 1 : -1;
    }
    if (depth[0] > 0 && depth[1] > 0) length += box.hi.z() - z;
  }
  return length * grid.dx * grid.dy;
}

}  // namespace

double enclosedVolume(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces) {
  // Relative to a point on the body, as partsOf.
  const Vec3d ref = vertices.empty() ? Vec3d(Vec3d::Zero()) : Vec3d(vertices.front().cast<double>());
  double sixTimes = 0;
  for (const Triangle& t : faces) {
    const Vec3d a = vertices[size_t(t[0])].cast<double>() - ref;
    const Vec3d b = vertices[size_t(t[1])].cast<double>() - ref;
    const Vec3d c = vertices[size_t(t[2])].cast<double>() - ref;
    sixTimes += a.dot(b.cross(c));
  }
  return std::abs(sixTimes) / 6.0;
}

double unionVolume(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                   const std::vector<uint8_t>& vertexPart, double rayStep) {
  const std::vector<Component> parts = partsOf(vertices, faces, vertexPart);
  double sixTimes = 0;
  for (const Component& c : parts) sixTimes += c.sixVolume;
  // One surface, or pieces that only close together (the truth meshes' and
  // the phantom's parts): what they enclose.
  if (!std::all_of(parts.begin(), parts.end(), [](const Component& c) { return c.closed(); }))
    return std::abs(sixTimes) / 6.0;
  double volume = 0;
  for (const Component& c : parts) volume += std::abs(c.sixVolume) / 6.0;
  for (size_t a = 0; a < parts.size(); ++a)
    for (size_t b = a + 1; b < parts.size(); ++b) {
      Box both = parts[a].box.meet(parts[b].box);
      if (both.empty() || parts[a].sixVolume == 0 || parts[b].sixVolume == 0) continue;
      // 1 mm below and above: the floor is then below one of the two parts
      // (outside it on every ray) and off any vertex's height, and no hit on
      // the lowest or highest faces falls outside by rounding.
      both.lo.z() -= 1.f;
      both.hi.z() += 1.f;
      volume -= sharedVolume(vertices, faces, parts[a], parts[b], both, rayStep);
    }
  return volume;
}

}  // namespace sf
