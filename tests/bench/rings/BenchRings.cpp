// Speed of slice + resample + mesh on one population body (ground-truth labels).
// Budget: the whole pipeline has 1.5 s for a 320k-point scan; these three steps
// aim at <= 300 ms together.
#include "PopulationData.h"
#include "../HeapReuseMain.h"
#include "measure/Measure.h"
#include "mesh/BuildMesh.h"
#include "resample/Resample.h"
#include "segment/Segmenter.h"
#include "slice/Slice.h"

#include <benchmark/benchmark.h>

using namespace sf;

namespace {

const testdata::Body& body() {
  static const testdata::Body b = testdata::loadBody("f001", false);
  return b;
}

// The dense 320k-point scan of the bench folder, same formats.
const testdata::Body& denseBody() {
  static const testdata::Body b =
      testdata::loadBody("dense", false, std::string(SF_SHARED_DATA_DIR) + "/bench/");
  return b;
}

void BM_Slice(benchmark::State& s) {
  const auto& b = body();
  for (auto _ : s) benchmark::DoNotOptimize(slice(b.points, b.labels, b.landmarks));
}

// The two steps before resample that a landmark drop reruns, on the dense scan
// (CPU of all threads: both run parts of their work on every core).
void BM_SegmentDense320k(benchmark::State& s) {
  const auto& b = denseBody();
  for (auto _ : s) benchmark::DoNotOptimize(segmentBody(b.points, b.landmarks));
}

void BM_SliceDense320k(benchmark::State& s) {
  const auto& b = denseBody();
  const PartLabels labels = segmentBody(b.points, b.landmarks);
  for (auto _ : s) benchmark::DoNotOptimize(slice(b.points, labels, b.landmarks));
}

void BM_Resample(benchmark::State& s) {
  const auto& b = body();
  const ContourStack c = slice(b.points, b.labels, b.landmarks);
  for (auto _ : s) benchmark::DoNotOptimize(resample(c, b.points));
}

// Resample alone on the dense scan; CPU time is the whole process's (resample
// runs its slabs on every core), so CPU / real time shows the parallel use.
void BM_ResampleDense320k(benchmark::State& s) {
  const auto& b = denseBody();
  const ContourStack c = slice(b.points, b.labels, b.landmarks);
  for (auto _ : s) benchmark::DoNotOptimize(resample(c, b.points));
}

void BM_Mesh(benchmark::State& s) {
  const auto& b = body();
  const RingStack r = resample(slice(b.points, b.labels, b.landmarks), b.points);
  for (auto _ : s) benchmark::DoNotOptimize(buildMesh(r, b.landmarks));
}

// What the Studio reruns when a landmark is dropped (issue target: <= 100 ms
// with the redraw; bench_studio times the whole drop): segment -> slice ->
// resample -> mesh -> measure on the dense scan, from the aligned points and
// the edited landmarks, with the rings before the drag (the parts the crotch
// does not change, arms and head, keep theirs).
void BM_LandmarkDragRerunDense320k(benchmark::State& s) {
  const auto& b = denseBody();
  const RingStack before = resample(slice(b.points, segmentBody(b.points, b.landmarks), b.landmarks), b.points);
  Landmarks edited = b.landmarks;
  edited.crotch.position.z() += 5.f;  // the crotch dragged 5 mm up
  for (auto _ : s) {
    const PartLabels labels = segmentBody(b.points, edited);
    const RingStack rings = resample(slice(b.points, labels, edited), b.points, {}, &before);
    const BodyMesh mesh = buildMesh(rings, edited);
    benchmark::DoNotOptimize(measureMesh(mesh.vertices, mesh.faces, mesh.part, &edited));
  }
}

// Measure alone on the dense scan's body mesh (what process measures; the
// sections of a real mesh sort unlike bench_measure's tubes).
void BM_MeasureDense320k(benchmark::State& s) {
  const auto& b = denseBody();
  const BodyMesh mesh = buildMesh(resample(slice(b.points, b.labels, b.landmarks), b.points), b.landmarks);
  for (auto _ : s) benchmark::DoNotOptimize(measureMesh(mesh.vertices, mesh.faces, mesh.part, &b.landmarks));
}

void runAll(benchmark::State& s, const testdata::Body& b) {
  for (auto _ : s) {
    const RingStack r = resample(slice(b.points, b.labels, b.landmarks), b.points);
    benchmark::DoNotOptimize(buildMesh(r, b.landmarks));
  }
}
void BM_SliceResampleMesh(benchmark::State& s) { runAll(s, body()); }
void BM_SliceResampleMeshDense320k(benchmark::State& s) { runAll(s, denseBody()); }

}  // namespace

BENCHMARK(BM_Slice)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SegmentDense320k)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SliceDense320k)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Resample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ResampleDense320k)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Mesh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SliceResampleMesh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeasureDense320k)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LandmarkDragRerunDense320k)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SliceResampleMeshDense320k)->Unit(benchmark::kMillisecond);

// Timed with the heap settings of the CLI and the Studio.
int main(int argc, char** argv) { return sf::bench::runWithHeapReuse(argc, argv); }
