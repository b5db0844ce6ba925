#include "io/SurfaceSampler.h"
#include "core/Error.h"
#include <algorithm>
#include <cmath>
#include <random>

namespace sf::io {
namespace {

constexpr uint32_t kNone = UINT32_MAX;

double area(const std::vector<Vec3>& v, const Triangle& t) {
  const Vec3d a = v[size_t(t[0])].cast<double>();
  return 0.5 * (v[size_t(t[1])].cast<double>() - a).cross(v[size_t(t[2])].cast<double>() - a).norm();
}

// Uniform in [0, 1) from the engine, portable across standard libraries.
double uniform(std::mt19937_64& engine) { return double(engine() >> 11) / double(1ull << 53); }

// Appends one sample at barycentric (1 - s - t, s, t) of triangle `tri`.
void addSample(const PointCloud& mesh, const Triangle& tri, double s, double t, PointCloud& out) {
  const double w[3] = {1 - s - t, s, t};
  Vec3d p = Vec3d::Zero();
  for (int c = 0; c < 3; ++c) p += w[c] * mesh.points[size_t(tri[c])].cast<double>();
  out.points.push_back(p.cast<float>());
  if (!mesh.normals.empty()) {
    Vec3d n = Vec3d::Zero();
    for (int c = 0; c < 3; ++c) n += w[c] * mesh.normals[size_t(tri[c])].cast<double>();
    out.normals.push_back((n.norm() > 0 ? Vec3d(n.normalized()) : n).cast<float>());
  }
  const int nearest = int(std::max_element(w, w + 3) - w);
  for (const auto& [name, values] : mesh.extra) out.extra[name].push_back(values[size_t(tri[nearest])]);
}

// Appends mesh vertex v itself as a sample.
void addVertex(const PointCloud& mesh, size_t v, PointCloud& out) {
  out.points.push_back(mesh.points[v]);
  if (!mesh.normals.empty()) out.normals.push_back(mesh.normals[v]);
  for (const auto& [name, values] : mesh.extra) out.extra[name].push_back(values[v]);
}

// The samples sorted by grid cell, to find the nearest one to a vertex
// among the 27 cells round it.
class SampleGrid {
public:
  SampleGrid(const std::vector<Vec3>& samples, float cellMm) : samples_(samples), cell_(cellMm) {
    order_.resize(samples.size());
    for (uint32_t i = 0; i < samples.size(); ++i) order_[i] = {keyOf(coordOf(samples[i])), i};
    std::sort(order_.begin(), order_.end());
  }
  // Offers every sample in the cells round p to `offer`.
  template <class F>
  void around(const Vec3& p, F&& offer) const {
    const Eigen::Vector3i c = coordOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const uint64_t key = keyOf(c + Eigen::Vector3i(dx, dy, dz));
          auto it = std::lower_bound(order_.begin(), order_.end(), std::pair<uint64_t, uint32_t>{key, 0});
          for (; it != order_.end() && it->first == key; ++it) offer(it->second);
        }
  }

private:
  Eigen::Vector3i coordOf(const Vec3& p) const {
    return (p / cell_).array().floor().cast<int>();
  }
  static uint64_t keyOf(const Eigen::Vector3i& c) {
    // 21 bits per axis: cells of a few mm over +-4 km of coordinates.
    auto bits = [](int v) { return uint64_t(uint32_t(v + (1 << 20)) & 0x1FFFFF); };
    return (bits(c.x()) << 42) | (bits(c.y()) << 21) | bits(c.z());
  }
  const std::vector<Vec3>& samples_;
  float cell_;
  std::vector<std::pair<uint64_t, uint32_t>> order_;
};

// Each vertex takes the nearest sample within a few sample spacings; one
// further away (a vertex far from any sampled area, e.g. among tiny
// triangles) the nearest on its own triangles, or else one its neighbours
// took, ring by ring.
void mapVertices(const PointCloud& mesh, const std::vector<uint32_t>& firstSample,
                 const std::vector<Vec3>& samples, double spacingMm, std::vector<uint32_t>& sampleOf) {
  std::vector<float> best(mesh.points.size(), INFINITY);
  auto offer = [&](size_t v, uint32_t sample) {
    const float d = (samples[sample] - mesh.points[v]).squaredNorm();
    if (d < best[v]) best[v] = d, sampleOf[v] = sample;
  };
  const SampleGrid grid(samples, float(3 * spacingMm));
  for (size_t v = 0; v < mesh.points.size(); ++v)
    if (std::isfinite(mesh.points[v].squaredNorm()))
      grid.around(mesh.points[v], [&](uint32_t k) { offer(v, k); });
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (uint32_t k = firstSample[f]; k < firstSample[f + 1]; ++k)
      for (int32_t v : mesh.faces[f])
        if (sampleOf[size_t(v)] == kNone) offer(size_t(v), k);
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<uint32_t> before = sampleOf;
    for (const Triangle& t : mesh.faces)
      for (int32_t a : t)
        for (int32_t b : t)
          if (before[size_t(a)] == kNone && before[size_t(b)] != kNone) {
            offer(size_t(a), before[size_t(b)]);
            changed = true;
          }
  }
}

}  // namespace

SurfaceSampling sampleSurface(const PointCloud& mesh, double pointsPerCm2, size_t maxPoints,
                              uint64_t seed) {
  std::vector<double> cumulative(mesh.faces.size() + 1, 0.0);
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    cumulative[f + 1] = cumulative[f] + area(mesh.points, mesh.faces[f]);
  const double mm2PerSample = 100.0 / pointsPerCm2;
  const double expected = cumulative.back() / mm2PerSample;
  if (!(expected <= double(maxPoints)))
    throwBadInput(mesh.sourcePath, "sampling the mesh's " + std::to_string(int(cumulative.back() / 1e4)) +
                                       " cm2 at " + std::to_string(pointsPerCm2) + " points per cm2 gives " +
                                       std::to_string(size_t(expected)) + " points, more than " +
                                       std::to_string(maxPoints),
                  "lower the load step's mesh_points_per_cm2");
  SurfaceSampling out;
  out.cloud.sourcePath = mesh.sourcePath;
  out.cloud.sourceUnits = mesh.sourceUnits;
  out.cloud.comments = mesh.comments;
  out.cloud.extraTypes = mesh.extraTypes;
  out.cloud.points.reserve(size_t(expected) + 1);
  std::mt19937_64 engine(seed);
  // Sample k sits at (offset + k) * mm2PerSample along the cumulative area.
  const double offset = uniform(engine);
  std::vector<uint32_t> firstSample(mesh.faces.size() + 1, 0);
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    firstSample[f] = uint32_t(out.cloud.points.size());
    const auto end = int64_t(std::floor(cumulative[f + 1] / mm2PerSample - offset));
    const auto begin = int64_t(std::floor(cumulative[f] / mm2PerSample - offset));
    for (int64_t k = begin; k < end; ++k) {
      double s = uniform(engine), t = uniform(engine);
      if (s + t > 1) s = 1 - s, t = 1 - t;
      addSample(mesh, mesh.faces[f], s, t, out.cloud);
    }
  }
  firstSample.back() = uint32_t(out.cloud.points.size());
  out.sampleOfVertex.assign(mesh.points.size(), kNone);
  mapVertices(mesh, firstSample, out.cloud.points, std::sqrt(mm2PerSample), out.sampleOfVertex);
  // What no triangle covers is kept as it is: a point of the scan.
  for (size_t v = 0; v < mesh.points.size(); ++v)
    if (out.sampleOfVertex[v] == kNone) {
      out.sampleOfVertex[v] = uint32_t(out.cloud.points.size());
      addVertex(mesh, v, out.cloud);
    }
  return out;
}

}  // namespace sf::io
