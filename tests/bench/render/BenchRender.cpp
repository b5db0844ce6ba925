// Interactive speed of the views (not a test; run under Xvfb):
//   xvfb-run -a -s "-screen 0 1920x1080x24" build/<dir>/bin/bench_render
// Each iteration is one frame of an 800x1200 view with the Studio's window
// settings (render::applyWindowSettings, used by OffscreenView):
//  - BM_RotateDenseCloud: the 320k-point dense scan, camera turning 5 degrees
//    per frame, built as the Studio's cloud view builds it (addCloudView):
//    every point drawn in every frame, still or moving (issue 13). edl:1 adds
//    the Studio's depth shading (eye-dome lighting on the CPU, kept while the
//    camera moves since session 7).
//  - BM_RebuildDenseCloud: what the Studio's cloud view does once a landmark
//    drag's rerun is done (and on each move of the drag's preview): clear the
//    scene, build the cloud view of the dense scan afresh (addCloudView, with
//    its landmarks, one of them moved a millimetre) and draw one frame.
//    cache:1 as the Studio does it (render::CloudViewCache: unchanged actors
//    put back), cache:0 all made anew, cache:2 cached with some points moved
//    to another part each time (a drop's rerun). Issue 13: rerun + this <= 100 ms.
//  - BM_MorphSlider: what one move of a size slider costs in the Studio's
//    morph view: requested size -> Model::inputsFor -> morphInto -> updateMeshVertices
//    (points + normals in place) -> render (the mesh drawn on the CPU by
//    MovingMeshMapper since session 6). The model is $SF_MODEL (a
//    shapefactor model .ply with its .json; default /tmp/sf-bench/model.ply,
//    e.g. made by `shapefactor fit BODIES... --sizes bust,waist,hip,stature`).
//    Re-measuring the morph (morphToSizes, several ms) is not per frame: the
//    Studio does it once the slider pauses (MorphTab's 250 ms timer).
// Counters: fps (frames per second, real time) and cpu_ms_all_threads (CPU
// of the whole process per frame, llvmpipe's threads included; steadier than
// fps when the machine is busy). Targets (issue 13, llvmpipe): cloud while
// rotating >= 30 fps, slider >= 60 fps (docs/performance.md).
#include "io/PartsFile.h"
#include "core/Error.h"
#include "core/Landmarks.h"
#include "io/ScanReader.h"
#include "render/Camera.h"
#include "render/CloudView.h"
#include "render/EyeDomeLighting.h"
#include "render/FigureExport.h"
#include "render/MorphView.h"
#include "render/PointSplatMapper.h"
#include "render/WindowSettings.h"
#include "shapefactor/Model.h"
#include "shapefactor/ModelFile.h"
#include <benchmark/benchmark.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sys/resource.h>

namespace {

using namespace sf;

constexpr int kWidth = 800, kHeight = 1200;

double processCpuMs() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

// Runs `frame` once per iteration and sets the fps and CPU counters.
template <class Frame>
void timeFrames(benchmark::State& state, Frame frame) {
  const double cpuStart = processCpuMs();
  for (auto _ : state) frame();
  state.counters["cpu_ms_all_threads"] = (processCpuMs() - cpuStart) / double(state.iterations());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RotateDenseCloud(benchmark::State& state) {
  const std::string base = std::string(SF_SHARED_DATA_DIR) + "/bench/dense.scan";
  const PointCloud scan = io::readScan(base + ".ply");
  const std::vector<uint8_t> parts = io::readParts(base + ".parts", scan.size());
  render::OffscreenView view(kWidth, kHeight);
  render::CloudViewOptions options;  // the Studio's defaults (part colours, 2 px points)
  vtkActor* cloud = render::addCloudView(view.renderer(), {&scan.points, &parts, nullptr, nullptr}, options);
  render::setEyeDomeLighting(view.renderer(), state.range(0) != 0);  // the Studio's depth shading
  render::applyCamera(view.renderer(), render::CameraPreset::Front);
  view.render();  // uploads the points once
  timeFrames(state, [&] {
    view.renderer()->GetActiveCamera()->Azimuth(5);
    view.render();
  });
  state.counters["points"] = double(scan.size());
  state.counters["points_drawn"] = double(cloud->GetMapper()->GetInput()->GetNumberOfPoints());
}
BENCHMARK(BM_RotateDenseCloud)->ArgNames({"edl"})->Arg(0)->Arg(1)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

void BM_RebuildDenseCloud(benchmark::State& state) {
  const std::string base = std::string(SF_SHARED_DATA_DIR) + "/bench/dense.scan";
  const PointCloud scan = io::readScan(base + ".ply");
  std::vector<uint8_t> parts = io::readParts(base + ".parts", scan.size());
  Landmarks landmarks;  // a few spheres with names, like the Studio's
  landmarks.valid = true;
  const Vec3 centre = scan.points.front();
  for (size_t i = 0; i < Landmarks::kCount; ++i) {
    landmarks.at(i).position = centre + Vec3(float(i) * 20.f, 0.f, 0.f);
    landmarks.at(i).confidence = 1.0;
    landmarks.at(i).located = true;
  }
  render::OffscreenView view(kWidth, kHeight);
  render::CloudViewCache cache;  // the Studio's cloud tab keeps one
  const bool cached = state.range(0) != 0;
  const bool relabelled = state.range(0) == 2;
  int frame = 0;
  const auto build = [&] {
    // As the Studio's view clears its scene (VtkView::clearScene).
    if (cached) render::removeViewPropsKeepingResources(view.renderer());
    else view.renderer()->RemoveAllViewProps();
    // The drag's preview moves one landmark a frame; the rest stay.
    landmarks.at(frame % Landmarks::kCount).position += Vec3(0.f, 0.f, frame % 2 ? 1.f : -1.f);
    ++frame;
    // After a drop's rerun the segment step has moved some points to another part.
    if (relabelled) parts[size_t(frame) * 7919 % parts.size()] ^= 1;
    render::addCloudView(view.renderer(), {&scan.points, &parts, nullptr, &landmarks}, {},
                         cached ? &cache : nullptr);
  };
  build();
  render::applyCamera(view.renderer(), render::CameraPreset::Front);
  view.render();
  timeFrames(state, [&] {
    build();
    view.render();
  });
}
BENCHMARK(BM_RebuildDenseCloud)->ArgNames({"cache"})->Arg(0)->Arg(1)->Arg(2)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

// The CPU half of the cloud's drawing alone (render::PointSplatter): project
// and depth-test the 320k points, then take the covered pixels out.
void BM_SplatDenseCloud(benchmark::State& state) {
  const PointCloud scan = io::readScan(std::string(SF_SHARED_DATA_DIR) + "/bench/dense.scan.ply");
  render::OffscreenView view(kWidth, kHeight);
  render::CloudViewOptions heights;
  heights.coloring = render::CloudColoring::Height;
  vtkActor* cloud = render::addCloudView(view.renderer(), {&scan.points, nullptr, nullptr, nullptr}, heights);
  render::applyCamera(view.renderer(), render::CameraPreset::Front);
  vtkMatrix4x4* toClip = view.renderer()->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      double(kWidth) / kHeight, -1, 1);
  // The points as the cloud view hands them to its mapper (in Z order).
  vtkDataArray* points = vtkPolyData::SafeDownCast(cloud->GetMapper()->GetInput())->GetPoints()->GetData();
  std::vector<float> xyz(size_t(points->GetNumberOfValues()));
  for (size_t k = 0; k < xyz.size(); ++k) xyz[k] = float(points->GetVariantValue(vtkIdType(k)).ToDouble());
  render::PointSplatter splatter;
  std::vector<uint32_t> rgba;
  std::vector<float> depth;
  timeFrames(state, [&] {
    splatter.splat(xyz.data(), scan.size(), nullptr, 0xff0000ffu, toClip->GetData(), kWidth, kHeight, 2);
    splatter.takeCovered(rgba, depth);
  });
}
BENCHMARK(BM_SplatDenseCloud)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

std::string modelPath() {
  const char* env = std::getenv("SF_MODEL");
  return env ? env : "/tmp/sf-bench/model.ply";
}

void BM_MorphSlider(benchmark::State& state) {
  if (!std::filesystem::exists(modelPath())) {
    state.SkipWithError(("no model at " + modelPath() + " (set $SF_MODEL)").c_str());
    return;
  }
  std::optional<shapefactor::Model> loaded;
  try {
    loaded.emplace(shapefactor::readModel(modelPath()));
  } catch (const Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  const shapefactor::Model& model = *loaded;
  const std::string size = model.sizes().front();
  std::map<std::string, double> requested;
  for (size_t k = 0; k < model.sizes().size(); ++k) requested[model.sizes()[k]] = model.data().gRef[k];
  shapefactor::MorphedBody body;
  model.morphInto(model.inputsFor(model.sizeVector(requested)), body);

  render::OffscreenView view(kWidth, kHeight);
  render::MorphViewInput input;
  input.vertices = &body.vertices;
  input.faces = &model.referenceMesh().faces;
  vtkActor* actor = render::addMorphView(view.renderer(), input);
  render::applyCamera(view.renderer(), render::CameraPreset::Front);
  view.render();
  // The slider sweeps the first size over +-60 mm around the reference, 1 mm a step.
  const double reference = requested[size];
  int step = 0;
  timeFrames(state, [&] {
    requested[size] = reference + double((step++ % 240) - 120) * 0.5;
    model.morphInto(model.inputsFor(model.sizeVector(requested)), body);
    render::updateMeshVertices(actor, body.vertices);
    view.render();
  });
  state.counters["vertices"] = double(model.vertexCount());
}
BENCHMARK(BM_MorphSlider)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace

// BENCHMARK_MAIN with the Studio's process settings (its main() applies them too).
int main(int argc, char** argv) {
  sf::render::applyProcessSettings();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
