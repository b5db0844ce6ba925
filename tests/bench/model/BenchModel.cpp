// Speed of the shape-factor model on real body meshes: fit of 30 bodies, one
// morph of the full mesh, one re-measurement, and the streaming fit of 10,000
// generated bodies (peak RSS reported). The bodies come from
// `shapefactor process /work/shared/data/population/*.scan.ply --out DIR`;
// DIR is $SF_BODIES_DIR (default /tmp/model-bodies).
#include "shapefactor/FitAccumulator.h"
#include "shapefactor/LeaveOneOut.h"
#include "shapefactor/Morpher.h"
#include "shapefactor/PopulationBody.h"
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sys/resource.h>

namespace {

using namespace sf;
using namespace sf::shapefactor;

const std::vector<std::string> kSizes = {"bust", "waist", "hip", "stature"};

struct Population {
  std::vector<PopulationBody> bodies;
  std::vector<std::vector<Vec3>> points;
  std::vector<std::vector<double>> sizes;
};

const Population& population() {
  static const Population pop = [] {
    Population p;
    const char* env = std::getenv("SF_BODIES_DIR");
    const std::string dir = env ? env : "/tmp/model-bodies";
    for (int i = 1; i <= 30; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "/f%03d.scan.body.ply", i);
      if (!std::filesystem::exists(dir + name)) continue;
      p.bodies.push_back(loadPopulationBody(dir + name));
      p.points.push_back(fitPoints(p.bodies.back()));
      p.sizes.push_back(sizesOf(p.bodies.back(), kSizes));
    }
    return p;
  }();
  return pop;
}

bool ready(benchmark::State& state) {
  if (population().bodies.size() == 30) return true;
  state.SkipWithError("need 30 processed bodies in $SF_BODIES_DIR (default /tmp/model-bodies)");
  return false;
}

Model fit(FitOptions options) {
  const Population& p = population();
  FitAccumulator sums(kSizes, p.bodies.front().mesh);
  for (size_t i = 0; i < p.bodies.size(); ++i) sums.add(p.bodies[i].name, p.points[i], p.sizes[i]);
  return sums.solve(options);
}

// The fit as `shapefactor fit` does it (joint, re-measured reference, calibration).
void BM_Fit30Bodies(benchmark::State& state) {
  if (!ready(state)) return;
  for (auto _ : state) benchmark::DoNotOptimize(fit(FitOptions{}).vertexCount());
}
BENCHMARK(BM_Fit30Bodies)->Unit(benchmark::kMillisecond);

// The least squares alone (no measurement of the reference and the calibration morphs).
void BM_Fit30BodiesLeastSquaresOnly(benchmark::State& state) {
  if (!ready(state)) return;
  FitOptions options;
  options.measureReference = options.calibrateSizes = false;
  for (auto _ : state) benchmark::DoNotOptimize(fit(options).vertexCount());
}
BENCHMARK(BM_Fit30BodiesLeastSquaresOnly)->Unit(benchmark::kMillisecond);

void BM_MorphFullMesh(benchmark::State& state) {
  if (!ready(state)) return;
  const Model model = fit(FitOptions{});
  const std::vector<double> g = model.sizeVector({{"bust", 920}, {"waist", 700}});
  MorphedBody body;
  for (auto _ : state) {
    model.morphInto(g, body);
    benchmark::DoNotOptimize(body.vertices.data());
  }
  state.counters["vertices"] = double(model.vertexCount());
}
BENCHMARK(BM_MorphFullMesh)->Unit(benchmark::kMicrosecond);

void BM_RemeasureMorph(benchmark::State& state) {
  if (!ready(state)) return;
  const Model model = fit(FitOptions{});
  const MorphedBody body = model.morph({{"bust", 920}, {"waist", 700}});
  for (auto _ : state) benchmark::DoNotOptimize(measureMorph(model, body).values.size());
}
BENCHMARK(BM_RemeasureMorph)->Unit(benchmark::kMillisecond);

// 10,000 bodies made on the fly from the mean body plus random combinations of
// four displacement fields; only the accumulator's sums stay in memory.
void BM_StreamingFit10000(benchmark::State& state) {
  if (!ready(state)) return;
  const Population& p = population();
  const size_t points = p.points.front().size();
  std::vector<std::vector<Vec3>> modes(4, std::vector<Vec3>(points));
  for (size_t j = 0; j < 4; ++j)
    for (size_t v = 0; v < points; ++v) modes[j][v] = p.points[j + 1][v] - p.points[0][v];
  std::mt19937 random(3);
  std::normal_distribution<float> normal(0.f, 1.f);
  for (auto _ : state) {
    FitAccumulator sums(kSizes, p.bodies.front().mesh);
    std::vector<Vec3> body(points);
    for (int b = 0; b < int(state.range(0)); ++b) {
      float c[4];
      std::vector<double> g(4);
      for (int j = 0; j < 4; ++j) c[j] = normal(random);
      for (size_t v = 0; v < points; ++v)
        body[v] = p.points[0][v] + c[0] * modes[0][v] + c[1] * modes[1][v] + c[2] * modes[2][v] +
                  c[3] * modes[3][v];
      for (size_t k = 0; k < 4; ++k)
        g[k] = p.sizes[0][k] + 20.0 * c[k] + 5.0 * c[(k + 1) % 4] + normal(random);
      sums.add("body" + std::to_string(b), body, g);
    }
    FitOptions options;
    options.measureReference = options.calibrateSizes = false;
    benchmark::DoNotOptimize(sums.solve(options).vertexCount());
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = double(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_StreamingFit10000)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
