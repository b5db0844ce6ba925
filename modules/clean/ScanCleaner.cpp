#include "clean/ScanCleaner.h"
#include "clean/NoiseEstimate.h"
#include "clean/PointGrid.h"
#include "clean/PoleFinder.h"
#include "core/ParallelFor.h"
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace sf {
namespace {

constexpr uint8_t kBody = uint8_t(PointCause::Body);

std::vector<uint8_t> isBody(const std::vector<uint8_t>& cause) {
  std::vector<uint8_t> use(cause.size());
  for (size_t i = 0; i < cause.size(); ++i) use[i] = cause[i] == kBody;
  return use;
}

// The grid whose cell is the neighbour radius: 4 x the point spacing unless
// set. A first grid at a typical radius is kept when the spacing confirms it.
PointGrid neighbourGrid(const std::vector<Vec3>& pts, const CleanOptions& opt, double& spacing) {
  constexpr float kTypicalMm = 8.f;
  PointGrid grid(pts, opt.neighbourRadiusMm > 0 ? float(opt.neighbourRadiusMm) : kTypicalMm);
  spacing = medianSpacing(pts, grid);
  if (opt.neighbourRadiusMm > 0) return grid;
  const float radius = float(std::clamp(4.0 * (spacing > 0 ? spacing : 10.0), 4.0, 40.0));
  if (std::abs(radius - kTypicalMm) < 0.3f * kTypicalMm) return grid;
  PointGrid fitted(pts, radius);
  spacing = medianSpacing(pts, fitted);
  return fitted;
}

// Whether the point at q (its own cell counted already) has at least
// minNeighbours others within the radius among the points of the given cells.
bool hasNeighbours(const PointGrid& grid, const Vec3& q, float r2, int minNeighbours,
                   const uint32_t* cellsBegin, const uint32_t* cellsEnd, int& count) {
  int found = count;  // a local: the count through a reference was reloaded and stored on every point
  for (const uint32_t* n = cellsBegin; n != cellsEnd; ++n) {
    const Vec3 *at = grid.cellPositions(*n), *end = grid.cellPositions(*n + 1);
    for (; at != end && found < minNeighbours; ++at) found += (*at - q).squaredNorm() <= r2;
    if (found >= minNeighbours) {
      count = found;
      return true;
    }
  }
  count = found;
  return false;
}

// The cells of around but own, those next to own in the cell order (its
// column's) first.
CellList othersNearFirst(const CellList& around, uint32_t own) {
  CellList out;
  for (uint32_t c : around)
    if (c != own && c + 1 >= own && c <= own + 1) out.cell[out.count++] = c;
  for (uint32_t c : around)
    if (c + 1 < own || c > own + 1) out.cell[out.count++] = c;
  return out;
}

// Points with fewer than minNeighbours others within the cell size; most
// find them in their own cell, the others in the neighbouring cells (those of
// their own column first: they lie next to it in memory).
void markStrayPoints(const std::vector<Vec3>& pts, const PointGrid& grid, float radius,
                     int minNeighbours, std::vector<uint8_t>& cause) {
  const float r2 = radius * radius;
  for (size_t i = 0; i < pts.size(); ++i)
    if (grid.cellOf(i) < 0) cause[i] = uint8_t(PointCause::Outlier);  // not finite
  auto markCell = [&](size_t c, auto&& around) {
    const uint32_t own = uint32_t(c);
    const Vec3* at = grid.cellPositions(c);
    CellList others;  // built when a point needs them
    for (const uint32_t* p = grid.cellBegin(c); p != grid.cellEnd(c); ++p, ++at) {
      int count = -1;  // the point finds itself
      if (hasNeighbours(grid, *at, r2, minNeighbours, &own, &own + 1, count)) continue;
      if (others.count == 0) others = othersNearFirst(around(c), own);
      if (!hasNeighbours(grid, *at, r2, minNeighbours, others.begin(), others.end(), count))
        cause[*p] = uint8_t(PointCause::Outlier);
    }
  };
  // Cells mark only their own points: ranges of cells run side by side.
  parallelRanges(grid.cellCount(), 8,
                 [&](size_t, size_t first, size_t last) { grid.forEachCellLazy(first, last, false, markCell); });
}

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  // The later root under the earlier: a set's root is its first cell, and
  // the paths stay short when the cells are united in order.
  void unite(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// A connected part of the body points, as the grid cells it is made of (a
// cell belongs to one part; its body points are the part's).
struct Component {
  std::vector<uint32_t> cells;
  size_t pointCount = 0;
  Vec3 lo = Vec3::Constant(1e30f), hi = Vec3::Constant(-1e30f);
  double size() const { return double((hi - lo).norm()); }
  // f(i, position) for each of its points.
  template <class F>
  void forEachPoint(const PointGrid& grid, const std::vector<uint8_t>& cause, F&& f) const {
    for (uint32_t c : cells) {
      const Vec3* at = grid.cellPositions(c);
      for (const uint32_t* p = grid.cellBegin(c); p != grid.cellEnd(c); ++p, ++at)
        if (cause[*p] == kBody) f(*p, *at);
    }
  }
};

// Per cell: how many body points it holds and their box.
struct CellBody {
  uint32_t count = 0;
  Vec3 lo = Vec3::Constant(1e30f), hi = Vec3::Constant(-1e30f);
};

std::vector<CellBody> bodyPerCell(const std::vector<uint8_t>& cause, const PointGrid& grid) {
  std::vector<CellBody> out(grid.cellCount());
  parallelRanges(grid.cellCount(), 8, [&](size_t, size_t first, size_t last) {  // cells write only their own slot
    for (size_t c = first; c < last; ++c) {
      CellBody& b = out[c];
      const Vec3* at = grid.cellPositions(c);
      for (const uint32_t* p = grid.cellBegin(c); p != grid.cellEnd(c); ++p, ++at)
        if (cause[*p] == kBody) {
          ++b.count;
          b.lo = b.lo.cwiseMin(*at);
          b.hi = b.hi.cwiseMax(*at);
        }
    }
  });
  return out;
}

// Unites the touching cells that hold body points (each touching pair once).
// A set's root is its first cell whatever the order of the unions, so the
// cell ranges unite their own pairs side by side (each writes only its own
// cells' links: the roots of pairs within a range lie in it), and the pairs
// that reach past their range's end are united afterwards.
void uniteTouchingCells(const PointGrid& grid, const std::vector<CellBody>& body, UnionFind& uf) {
  constexpr size_t kRanges = 8;
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> across(kRanges);
  parallelRanges(grid.cellCount(), kRanges, [&](size_t r, size_t first, size_t last) {
    grid.forEachCell(first, last, true, [&](size_t c, const CellList& after) {
      if (!body[c].count) return;
      for (uint32_t m : after)
        if (body[m].count) {
          if (m < last) uf.unite(uint32_t(c), m);
          else across[r].emplace_back(uint32_t(c), m);
        }
    });
  });
  for (const auto& pairs : across)
    for (const auto& [a, b] : pairs) uf.unite(a, b);
}

// Connected components of the body points: grid cells that touch (26-neighbours),
// in the order of their first cell.
std::vector<Component> components(const std::vector<uint8_t>& cause, const PointGrid& grid) {
  const std::vector<CellBody> body = bodyPerCell(cause, grid);
  UnionFind uf(grid.cellCount());
  uniteTouchingCells(grid, body, uf);
  std::vector<int> slot(grid.cellCount(), -1);
  std::vector<Component> out;
  for (size_t c = 0; c < grid.cellCount(); ++c) {
    if (!body[c].count) continue;
    const uint32_t root = uf.find(uint32_t(c));
    if (slot[root] < 0) {
      slot[root] = int(out.size());
      out.emplace_back();
    }
    Component& comp = out[size_t(slot[root])];
    comp.cells.push_back(uint32_t(c));
    comp.pointCount += body[c].count;
    comp.lo = comp.lo.cwiseMin(body[c].lo);
    comp.hi = comp.hi.cwiseMax(body[c].hi);
  }
  return out;
}

bool nearFloor(const PointGrid& grid, const std::vector<uint8_t>& cause, const Component& comp,
               const std::optional<FloorPlane>& floor, double heightMm) {
  if (!floor) return false;
  bool near = true;
  comp.forEachPoint(grid, cause, [&](uint32_t, const Vec3& p) { near = near && floor->height(p) <= heightMm; });
  return near;
}

// A small part within attachDistanceMm of the body is the body seen sparsely
// (the crotch and armpit vaults, where the scanner reaches few points), not a
// separate object: removing it moved the demo's phantom07 crotch 17 mm up.
bool attachedToBody(const PointGrid& grid, const std::vector<uint8_t>& cause, const Component& part,
                    const PointGrid& bodyGrid, const CleanOptions& opt) {
  bool attached = false;
  part.forEachPoint(grid, cause, [&](uint32_t, const Vec3& p) {
    attached = attached || bodyGrid.anyWithin(p, float(opt.attachDistanceMm));
  });
  return attached;
}

// f(c, out) for the cells in 8 ranges side by side, each range's out
// appended in order: the list one pass over the cells makes.
template <class F>
std::vector<uint32_t> inCellRanges(const std::vector<uint32_t>& cells, F&& f) {
  constexpr size_t kRanges = 8;
  std::vector<std::vector<uint32_t>> parts(kRanges);
  parallelRanges(cells.size(), kRanges, [&](size_t r, size_t first, size_t last) {
    for (size_t k = first; k < last; ++k) f(cells[k], parts[r]);
  });
  std::vector<uint32_t> out;
  size_t total = 0;
  for (const auto& part : parts) total += part.size();
  out.reserve(total);
  for (const auto& part : parts) out.insert(out.end(), part.begin(), part.end());
  return out;
}

bool mayAttach(const Component& part, const Component& body, const CleanOptions& opt) {
  return &part != &body && part.pointCount <= size_t(opt.maxAttachedPoints);
}

bool inBox(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

// The body's points that can lie within attachDistanceMm of a small part: those
// in the parts' boxes grown by that distance (a grid of all of them cost as
// much as the rest of the step when one stray cluster was near), ascending.
// The body's cells whose box misses them all are passed over.
std::vector<uint32_t> bodyNearSmallParts(const PointGrid& grid, const std::vector<uint8_t>& cause,
                                         const std::vector<Component>& comps, const Component& body,
                                         const CleanOptions& opt) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  const Vec3 grow = Vec3::Constant(float(opt.attachDistanceMm));
  for (const Component& c : comps)
    if (mayAttach(c, body, opt)) boxes.emplace_back(c.lo - grow, c.hi + grow);
  // A cell's points lie within one cell size of its first point on every
  // axis (half a cell more: the cells' rounding, with room to spare).
  const Vec3 cellReach = Vec3::Constant(1.5f * grid.cellSize());
  std::vector<uint32_t> near = inCellRanges(body.cells, [&](uint32_t c, std::vector<uint32_t>& out) {
    const Vec3* at = grid.cellPositions(c);
    const Vec3 cellLo = *at - cellReach, cellHi = *at + cellReach;
    if (std::none_of(boxes.begin(), boxes.end(), [&](const auto& box) {
          return (cellHi.array() >= box.first.array()).all() && (cellLo.array() <= box.second.array()).all();
        }))
      return;
    for (const uint32_t* p = grid.cellBegin(c); p != grid.cellEnd(c); ++p, ++at)
      if (cause[*p] == kBody)
        for (const auto& [lo, hi] : boxes)
          if (inBox(*at, lo, hi)) {
            out.push_back(*p);
            break;
          }
  });
  std::sort(near.begin(), near.end());
  return near;
}

void markObjects(const std::vector<Vec3>& pts, const PointGrid& grid,
                 const std::optional<FloorPlane>& floor, const CleanOptions& opt,
                 std::vector<uint8_t>& cause) {
  const std::vector<Component> comps = components(cause, grid);
  const Component* body = nullptr;
  for (const Component& c : comps)
    if (c.size() >= opt.minBodySizeMm && c.size() <= opt.maxBodySizeMm &&
        (!body || c.pointCount > body->pointCount))
      body = &c;
  if (!body) return;
  std::optional<PointGrid> bodyGrid;  // made only when a small part needs it
  for (const Component& c : comps) {
    if (&c == body) continue;
    if (mayAttach(c, *body, opt)) {
      if (!bodyGrid)
        bodyGrid.emplace(pts, float(opt.attachDistanceMm), bodyNearSmallParts(grid, cause, comps, *body, opt));
      if (attachedToBody(grid, cause, c, *bodyGrid, opt)) continue;
    }
    const PointCause why = nearFloor(grid, cause, c, floor, opt.platformHeightMm) ? PointCause::Floor
                           : c.pointCount < size_t(opt.minObjectPoints)          ? PointCause::Outlier
                                                                                  : PointCause::Object;
    c.forEachPoint(grid, cause, [&](uint32_t i, const Vec3&) { cause[i] = uint8_t(why); });
  }
  // A column the subject touches (a hand on it) is in the body's component.
  std::vector<uint32_t> bodyPoints;  // (gathered in ranges, it cost more: the lists' copy)
  bodyPoints.reserve(body->pointCount);
  body->forEachPoint(grid, cause, [&](uint32_t i, const Vec3&) { bodyPoints.push_back(i); });
  for (uint32_t i : polePoints(pts, bodyPoints, opt.pole)) cause[i] = uint8_t(PointCause::Object);
}

void removeFloor(const std::vector<Vec3>& pts, const CleanOptions& opt, ScanCleaning& out) {
  const FloorResult floor = findFloor(pts, isBody(out.cause), opt.floor);
  if (floor.planes.empty()) return;
  const size_t onFloor = size_t(std::count(floor.onFloor.begin(), floor.onFloor.end(), 1));
  if (double(onFloor) > 0.6 * double(pts.size())) return;  // a plane, not a floor under a body
  for (size_t i = 0; i < pts.size(); ++i)
    if (floor.onFloor[i]) out.cause[i] = uint8_t(PointCause::Floor);
  out.floor = floor.planes.back();
}

}  // namespace

ScanCleaning cleanScan(const std::vector<Vec3>& pts, const CleanOptions& opt) {
  ScanCleaning out;
  out.cause.assign(pts.size(), kBody);
  if (pts.empty()) return out;
  const PointGrid grid = neighbourGrid(pts, opt, out.spacingMm);
  markStrayPoints(pts, grid, grid.cellSize(), opt.minNeighbours, out.cause);
  if (opt.removeFloor) removeFloor(pts, opt, out);
  markObjects(pts, grid, out.floor, opt, out.cause);
  const std::vector<uint8_t> body = isBody(out.cause);
  out.noiseMm = estimateNoise(pts, grid, grid.cellSize(), body);
  if (opt.denoise.targetNoiseMm > 0 && out.noiseMm > opt.denoise.targetNoiseMm) {
    const std::vector<Vec3> moved = bringNoiseTo(pts, grid, grid.cellSize(), out.noiseMm, body, opt.denoise);
    for (size_t i = 0; i < pts.size(); ++i)
      if (body[i]) out.bodyOnSurface.push_back(moved[i]);
  }
  for (size_t i = 0; i < pts.size(); ++i)
    if (out.cause[i] != kBody) out.removedPoints.push_back(pts[i]);
  return out;
}

}  // namespace sf
