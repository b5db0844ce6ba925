// Speed of the clean step (modules/clean) on the dense 320k-point scan:
// as it is (no floor, noise below the reference: the noise reduction does
// not run), with a floor and 2 % flying pixels added, and with 1 mm of noise
// added (the noise reduction runs on every body point).
// Run: bench_clean --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "GroundTruth.h"
#include "clean/PointGrid.h"
#include "clean/ScanCleaner.h"
#include "../HeapReuseMain.h"
#include "phantom/ScanDegrader.h"
#include <benchmark/benchmark.h>

namespace {

const sf::test::GroundTruth& dense() {
  static const sf::test::GroundTruth gt =
      sf::test::loadGroundTruth("dense", std::string(SF_SHARED_DATA_DIR) + "/bench");
  return gt;
}

// The dense scan with a floor, and flying pixels or extra noise.
std::vector<sf::Vec3> withFloor(double outlierShare, double extraNoiseMm) {
  sf::DegradeOptions o;
  o.floor = true;
  o.outlierShare = outlierShare;
  o.extraNoiseMm = extraNoiseMm;
  const sf::test::GroundTruth& gt = dense();
  const sf::Vec3d floorPoint = sf::test::canonicalToScan(gt, sf::Vec3::Zero()).cast<double>();
  return sf::degradeScan(gt.scan, gt.upInScan.cast<double>(), floorPoint, o).cloud.points;
}

void run(benchmark::State& state, const std::vector<sf::Vec3>& points) {
  size_t removed = 0;
  for (auto _ : state) {
    const sf::ScanCleaning c = sf::cleanScan(points);
    removed = c.removedPoints.size();
    benchmark::DoNotOptimize(c.cause.data());
  }
  state.counters["points"] = double(points.size());
  state.counters["removed"] = double(removed);
}

void BM_CleanDenseScan(benchmark::State& state) { run(state, dense().scan.points); }

void BM_CleanDenseFloorOutliers(benchmark::State& state) {
  static const std::vector<sf::Vec3> points = withFloor(0.02, 0.0);
  run(state, points);
}

void BM_CleanDenseNoisy(benchmark::State& state) {
  static const std::vector<sf::Vec3> points = withFloor(0.0, 1.0);
  run(state, points);
}

// The floor search alone (8 candidate ups, no floor there).
void BM_FindFloorDense(benchmark::State& state) {
  const std::vector<sf::Vec3>& points = dense().scan.points;
  for (auto _ : state) benchmark::DoNotOptimize(sf::findFloor(points, {}).planes.size());
}

// One grid of the dense scan at its neighbour radius (5.15 mm).
void BM_PointGridDense(benchmark::State& state) {
  const std::vector<sf::Vec3>& points = dense().scan.points;
  for (auto _ : state) benchmark::DoNotOptimize(sf::PointGrid(points, 5.15f).cellCount());
}

}  // namespace

BENCHMARK(BM_PointGridDense)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindFloorDense)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CleanDenseScan)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CleanDenseFloorOutliers)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CleanDenseNoisy)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

// Timed with the heap settings of the CLI.
int main(int argc, char** argv) { return sf::bench::runWithHeapReuse(argc, argv); }
