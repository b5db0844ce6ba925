// Slice + resample + mesh end to end on phantom scans (no shared data needed):
// bodies of different statures share the topology and the mesh fits the scan.
#include "mesh/BuildMesh.h"
#include "mesh/MeshDistance.h"
#include "phantom/PhantomScan.h"
#include "resample/Resample.h"
#include "slice/Slice.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>

using namespace sf;

namespace {

struct Result {
  PhantomScan scan;
  BodyMesh mesh;
};

Result ringsOfPhantom(double stature, uint64_t seed) {
  PhantomSizes sizes;
  sizes.stature = stature;
  ScanOptions o;
  o.points = 60000;
  o.seed = seed;
  Result r{makePhantomScan(sizes, o), {}};
  const PhantomTruth& t = r.scan.truth;
  const RingStack rings = resample(slice(t.bodyPoints, t.labels, t.landmarksBody), t.bodyPoints);
  r.mesh = buildMesh(rings, t.landmarksBody);
  return r;
}

}  // namespace

TEST(RingsPhantom, ShortAndTallBodiesShareTopologyAndFitTheirScans) {
  const Result small = ringsOfPhantom(1550, 3), tall = ringsOfPhantom(1750, 4);
  EXPECT_TRUE(small.mesh.sameTopology(tall.mesh));
  EXPECT_EQ(small.mesh.vertices.size(), size_t(1900 * 72 + 12));
  for (const Result* r : {&small, &tall}) {
    const MeshDistance d(r->mesh.vertices, r->mesh.faces);
    const std::vector<float> dist = d.distances(r->scan.truth.bodyPoints);
    const double mean = std::accumulate(dist.begin(), dist.end(), 0.0) / double(dist.size());
    std::printf("phantom scan -> body mesh mean %.3f mm\n", mean);
    EXPECT_LT(mean, 2.0) << "scan to body mesh, mm";
  }
  // The top ring of the torso is higher on the taller body: rings are normalised.
  const int v = small.mesh.vertexIndex(Part::Torso, 324, 0);
  EXPECT_GT(tall.mesh.vertices[v].z(), small.mesh.vertices[v].z() + 50.f);
}
