#pragma once
// Test-only evaluation of slice + resample + mesh against the ground truth:
// scan-to-mesh distance, mesh-to-truth distance, nearest truth vertex per mesh
// vertex (for correspondence drift) and ring quality totals.
#include "PopulationData.h"
#include "mesh/BuildMesh.h"
#include "mesh/MeshDistance.h"
#include "resample/Resample.h"
#include "slice/Slice.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sf::testdata {

struct RingsOptions {
  SliceOptions slice;
  ResampleOptions resample;
  MeshOptions mesh;
};

struct BodyFigures {
  BodyMesh mesh;
  double scanMean = 0, scanP95 = 0;        // scan points -> body mesh, mm
  double truthMean = 0;                    // body-mesh vertices -> truth mesh, mm
  std::array<double, kPartCount> truthMeanPerPart{};
  std::array<double, kPartCount> scanMeanPerPart{};
  std::vector<int> nearestTruthVertex;     // per body-mesh vertex
  int rings = 0, emptyRays = 0, filledRays = 0, multiHitRays = 0, outliers = 0;
  std::array<int, kPartCount> ringsPerPart{}, filledPerPart{}, multiHitPerPart{};
  double meanCentreJump = 0;
};

inline BodyMesh runRings(const Body& b, const RingsOptions& o) {
  const ContourStack c = slice(b.points, b.labels, b.landmarks, o.slice);
  const RingStack r = resample(c, b.points, o.resample);
  return buildMesh(r, b.landmarks, o.mesh);
}

inline BodyFigures evaluateBody(const Body& b, const RingsOptions& o) {
  BodyFigures f;
  const ContourStack c = slice(b.points, b.labels, b.landmarks, o.slice);
  const RingStack r = resample(c, b.points, o.resample);
  f.mesh = buildMesh(r, b.landmarks, o.mesh);
  double jump = 0;
  for (const PartRings& pr : r.parts)
    for (const Ring& ring : pr.rings) {
      const int p = int(pr.part);
      ++f.ringsPerPart[p];
      f.filledPerPart[p] += ring.quality.filledRays;
      f.multiHitPerPart[p] += ring.quality.multiHitRays;
      ++f.rings;
      f.emptyRays += ring.quality.emptyRays;
      f.filledRays += ring.quality.filledRays;
      f.multiHitRays += ring.quality.multiHitRays;
      f.outliers += ring.quality.radiusOutliers;
      jump += ring.quality.centreJump;
    }
  f.meanCentreJump = jump / std::max(1, f.rings);

  const MeshDistance body(f.mesh.vertices, f.mesh.faces);
  std::vector<float> d = body.distances(b.points);
  std::array<double, kPartCount> sum{};
  std::array<int, kPartCount> count{};
  for (size_t i = 0; i < d.size(); ++i) {
    sum[b.labels.labels[i]] += d[i];
    ++count[b.labels.labels[i]];
  }
  for (int p = 0; p < kPartCount; ++p) f.scanMeanPerPart[p] = sum[p] / std::max(1, count[p]);
  f.scanMean = std::accumulate(d.begin(), d.end(), 0.0) / double(d.size());
  std::nth_element(d.begin(), d.begin() + long(0.95 * double(d.size())), d.end());
  f.scanP95 = d[size_t(0.95 * double(d.size()))];

  const MeshDistance truth(b.meshVertices, b.meshFaces);
  double t = 0;
  std::array<int, kPartCount> perPart{};
  f.nearestTruthVertex.resize(f.mesh.vertices.size());
  for (size_t v = 0; v < f.mesh.vertices.size(); ++v) {
    const double dv = truth.distance(f.mesh.vertices[v]);
    t += dv;
    f.truthMeanPerPart[f.mesh.part[v]] += dv;
    ++perPart[f.mesh.part[v]];
    f.nearestTruthVertex[v] = truth.nearestVertex(f.mesh.vertices[v]);
  }
  for (int p = 0; p < kPartCount; ++p) f.truthMeanPerPart[p] /= std::max(1, perPart[p]);
  f.truthMean = t / double(f.mesh.vertices.size());
  return f;
}

// Mean over body-mesh vertices of the RMS spread, on one common truth body, of
// the truth vertices the same body-mesh vertex maps to on every body.
inline std::vector<double> driftPerVertex(const std::vector<std::vector<int>>& nearest,
                                          const std::vector<Vec3>& commonTruth) {
  if (nearest.empty()) return {};
  const size_t nv = nearest.front().size();
  std::vector<double> out(nv);
  for (size_t v = 0; v < nv; ++v) {
    Vec3d mean = Vec3d::Zero();
    for (const auto& body : nearest) mean += commonTruth[body[v]].cast<double>();
    mean /= double(nearest.size());
    double ss = 0;
    for (const auto& body : nearest) ss += (commonTruth[body[v]].cast<double>() - mean).squaredNorm();
    out[v] = std::sqrt(ss / double(nearest.size()));
  }
  return out;
}

inline double correspondenceDrift(const std::vector<std::vector<int>>& nearest,
                                  const std::vector<Vec3>& commonTruth) {
  const std::vector<double> d = driftPerVertex(nearest, commonTruth);
  return d.empty() ? 0 : std::accumulate(d.begin(), d.end(), 0.0) / double(d.size());
}

}  // namespace sf::testdata
