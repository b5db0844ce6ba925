// Prints the ground-truth figures of slice + resample + mesh for option variants
// (docs/rings.md). Usage: rings_eval [bodies] [vertical|limb] [smoothIterations]
// [windowDeg] [landmarkEnds 0|1] [gatherHalfWidth] [reassignAtJunctions 0|1] [noNeck 0|1]
#include "RingsEvaluation.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace sf;
using namespace sf::testdata;

int main(int argc, char** argv) {
  const int bodies = argc > 1 ? std::atoi(argv[1]) : 30;
  RingsOptions o;
  if (argc > 2) o.slice.armSlicing = std::strcmp(argv[2], "vertical") == 0 ? ArmSlicing::Vertical : ArmSlicing::LimbAxis;
  if (argc > 3) o.resample.smoothIterations = std::atoi(argv[3]);
  if (argc > 4) o.resample.windowDeg = float(std::atof(argv[4]));
  if (argc > 5) o.mesh.ends = std::atoi(argv[5]) ? PartEnds::Landmarks : PartEnds::DataExtent;
  if (argc > 6) o.slice.gatherHalfWidth = float(std::atof(argv[6]));
  if (argc > 7) o.slice.reassignAtJunctions = std::atoi(argv[7]) != 0;
  const bool noNeck = argc > 8 && std::atoi(argv[8]) != 0;  // as if there were no neck landmark
  std::vector<std::vector<int>> nearest;
  std::vector<Vec3> common;
  double scan = 0, p95 = 0, truth = 0;
  std::array<double, kPartCount> perPart{}, truthPerPart{};
  double armRings = 0, armFilled = 0, armMulti = 0;
  BodyMesh layout;
  for (int i = 1; i <= bodies; ++i) {
    Body b = loadBody(bodyId(i));
    if (noNeck) b.landmarks.neck.position = Vec3::Zero();
    if (i == 1) common = b.meshVertices;
    const auto t0 = std::chrono::steady_clock::now();
    BodyFigures f = evaluateBody(b, o);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s scan %.3f p95 %.3f truth %.3f | rings %d empty %d filled %d multi %d outl %d jump %.2f | arms %.2f %.2f | %.0f ms\n",
                b.id.c_str(), f.scanMean, f.scanP95, f.truthMean, f.rings, f.emptyRays, f.filledRays,
                f.multiHitRays, f.outliers, f.meanCentreJump, f.scanMeanPerPart[2], f.scanMeanPerPart[3], ms);
    scan += f.scanMean; p95 += f.scanP95; truth += f.truthMean;
    for (int p = 0; p < kPartCount; ++p) perPart[p] += f.scanMeanPerPart[p];
    for (int p = 0; p < kPartCount; ++p) truthPerPart[p] += f.truthMeanPerPart[p];
    if (i == 1) layout = f.mesh;
    for (int p : {2, 3}) {
      armRings += f.ringsPerPart[p];
      armFilled += f.filledPerPart[p];
      armMulti += f.multiHitPerPart[p];
    }
    nearest.push_back(std::move(f.nearestTruthVertex));
  }
  std::printf("MEAN scan %.3f p95 %.3f truth %.3f drift %.3f\nper part scan mean:", scan / bodies,
              p95 / bodies, truth / bodies, correspondenceDrift(nearest, common));
  for (int p = 0; p < kPartCount; ++p) std::printf(" %s %.3f", kPartNames[p], perPart[p] / bodies);
  std::printf("\nper part truth mean:");
  for (int p = 0; p < kPartCount; ++p) std::printf(" %s %.3f", kPartNames[p], truthPerPart[p] / bodies);
  const std::vector<double> drift = driftPerVertex(nearest, common);
  std::array<double, kPartCount> driftSum{};
  std::array<int, kPartCount> driftCount{};
  for (size_t v = 0; v < drift.size(); ++v) { driftSum[layout.part[v]] += drift[v]; ++driftCount[layout.part[v]]; }
  std::printf("\narm rings: filled rays per ring %.2f, non-star rays per ring %.2f",
              armFilled / armRings, armMulti / armRings);
  std::printf("\nper part drift:");
  for (int p = 0; p < kPartCount; ++p) std::printf(" %s %.3f", kPartNames[p], driftSum[p] / driftCount[p]);
  std::printf("\n");
}
