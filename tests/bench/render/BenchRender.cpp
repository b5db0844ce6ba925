// Interactive speed of the views (not a test; run under Xvfb):
//   xvfb-run -a -s "-screen 0 1920x1080x24" build/<dir>/bin/bench_render
// Each iteration is one frame: the camera turns 5 degrees and the window
// re-renders (the 320k-point dense scan: all points, and thinned to 100k as the
// GUI does while the camera moves), or the ~137k-vertex body-layout mesh
// moves all its vertices and re-renders (normals recomputed). The "fps"
// counter is frames per second; targets: cloud >= 10, mesh >= 20 (llvmpipe).
#include "io/PartsFile.h"
#include "io/ScanReader.h"
#include "render/Camera.h"
#include "render/CloudView.h"
#include "render/FigureExport.h"
#include "render/MorphView.h"
#include <benchmark/benchmark.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <cmath>

namespace {

using namespace sf;

constexpr int kWidth = 800, kHeight = 1200;

// A closed tube of 1900 rings x 72 rays (the body mesh's vertex count and
// strip layout), 1700 mm tall, radius wobbling with phase.
std::vector<Vec3> tubeVertices(int rings, int rays, float phase) {
  std::vector<Vec3> v;
  v.reserve(size_t(rings) * rays);
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < rays; ++k) {
      const float a = 2.f * float(M_PI) * float(k) / float(rays);
      const float z = 1700.f * float(r) / float(rings - 1);
      const float radius = 150.f + 30.f * std::sin(z / 120.f + phase) + 10.f * std::cos(3 * a);
      v.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
    }
  return v;
}

std::vector<Triangle> tubeFaces(int rings, int rays) {
  std::vector<Triangle> f;
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < rays; ++k) {
      const int a = r * rays + k, b = r * rays + (k + 1) % rays;
      f.push_back({a, b, a + rays});
      f.push_back({b, b + rays, a + rays});
    }
  return f;
}

void BM_RotateDenseCloud(benchmark::State& state) {
  const std::string base = std::string(SF_SHARED_DATA_DIR) + "/bench/dense.scan";
  const PointCloud scan = io::readScan(base + ".ply");
  const std::vector<uint8_t> parts = io::readParts(base + ".parts", scan.size());
  render::OffscreenView view(kWidth, kHeight);
  render::CloudViewOptions options;
  options.pointSize = 2.f;
  options.maxPoints = size_t(state.range(0));
  render::addCloudView(view.renderer(), {&scan.points, &parts, nullptr, nullptr}, options);
  render::applyCamera(view.renderer(), render::CameraPreset::Front);
  view.render();  // uploads the points once
  for (auto _ : state) {
    view.renderer()->GetActiveCamera()->Azimuth(5);
    view.render();
  }
  state.counters["points"] = double(scan.size());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RotateDenseCloud)->ArgName("max_points")->Arg(0)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

void BM_MoveMeshVertices(benchmark::State& state) {
  constexpr int kRings = 1900, kRays = 72;
  const std::vector<Triangle> faces = tubeFaces(kRings, kRays);
  std::vector<Vec3> vertices = tubeVertices(kRings, kRays, 0.f);
  render::OffscreenView view(kWidth, kHeight);
  render::MorphViewInput in;
  in.vertices = &vertices;
  in.faces = &faces;
  vtkActor* actor = render::addMorphView(view.renderer(), in);
  render::applyCamera(view.renderer(), render::CameraPreset::Iso);
  view.render();
  // Precomputed poses, so the timing is the render module's (copy, normals, draw).
  std::vector<std::vector<Vec3>> poses;
  for (int i = 0; i < 8; ++i) poses.push_back(tubeVertices(kRings, kRays, 0.3f * float(i)));
  size_t frame = 0;
  for (auto _ : state) {
    render::updateMeshVertices(actor, poses[frame++ % poses.size()]);
    view.render();
  }
  state.counters["vertices"] = double(vertices.size());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MoveMeshVertices)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
