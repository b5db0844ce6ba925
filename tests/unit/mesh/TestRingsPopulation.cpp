// Slice + resample + mesh on the ground-truth population with ground-truth part
// labels and landmarks: the figures the project must reach (docs/rings.md).
#include "RingsEvaluation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

using namespace sf;
using namespace sf::testdata;

namespace {

int bodyCount() {
  const char* env = std::getenv("SF_RINGS_BODIES");  // fewer bodies for a quick look
  const int n = env ? std::atoi(env) : 30;
  return n >= 2 && n <= 30 ? n : 30;
}

}  // namespace

TEST(RingsPopulation, FiguresOnTheGroundTruthBodies) {
  const RingsOptions options;
  const int n = bodyCount();
  std::vector<std::vector<int>> nearest;
  std::vector<Vec3> commonTruth;
  BodyMesh first;
  double scanMean = 0, scanP95 = 0, truthMean = 0;
  for (int i = 1; i <= n; ++i) {
    const Body b = loadBody(bodyId(i));
    BodyFigures f = evaluateBody(b, options);
    std::printf("%s: scan->mesh mean %.2f p95 %.2f, mesh->truth mean %.2f mm; rings %d, filled rays %d, "
                "non-star rays %d, outliers %d\n",
                b.id.c_str(), f.scanMean, f.scanP95, f.truthMean, f.rings, f.filledRays, f.multiHitRays,
                f.outliers);
    if (i == 1) {
      commonTruth = b.meshVertices;
      first = f.mesh;
    } else {
      EXPECT_TRUE(f.mesh.sameTopology(first)) << b.id << ": topology differs from f001";
    }
    EXPECT_LE(f.scanMean, 2.0) << b.id;
    EXPECT_LE(f.scanP95, 5.0) << b.id;
    EXPECT_LE(f.truthMean, 3.0) << b.id;
    scanMean += f.scanMean / n;
    scanP95 += f.scanP95 / n;
    truthMean += f.truthMean / n;
    nearest.push_back(std::move(f.nearestTruthVertex));
  }
  const double drift = correspondenceDrift(nearest, commonTruth);
  std::printf("ALL %d bodies: vertices %zu, faces %zu; scan->mesh mean %.3f p95 %.3f; mesh->truth %.3f; "
              "correspondence drift %.3f mm\n",
              n, first.vertices.size(), first.faces.size(), scanMean, scanP95, truthMean, drift);
  EXPECT_LE(scanMean, 2.0);
  EXPECT_LE(scanP95, 5.0);
  EXPECT_LE(truthMean, 3.0);
  EXPECT_LE(drift, 10.0);
}
