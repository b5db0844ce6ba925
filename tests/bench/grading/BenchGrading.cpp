// Speed of grading (docs/grading.md): one ANSUR row graded (morph with the
// size regression, re-measure, plausibility), the plausibility check alone,
// and reading the whole ANSUR II table. The model is fitted on the bodies of
// `shapefactor process /work/shared/data/population/*.scan.ply --out DIR`;
// DIR is $SF_BODIES_DIR (default /tmp/model-bodies), as for bench_model.
#include "grading/Grader.h"
#include "grading/SizeChart.h"
#include "shapefactor/FitAccumulator.h"
#include "shapefactor/LeaveOneOut.h"
#include "shapefactor/PopulationBody.h"
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace {

using namespace sf;
using namespace sf::grading;

const std::string kAnsur = SF_SHARED_DATA_DIR "/ansur/ANSUR_II_FEMALE.csv";

const shapefactor::Model* model() {
  static const std::unique_ptr<shapefactor::Model> fitted = []() -> std::unique_ptr<shapefactor::Model> {
    const char* env = std::getenv("SF_BODIES_DIR");
    const std::string dir = env ? env : "/tmp/model-bodies";
    const std::vector<std::string> sizes = {"bust", "waist", "hip", "stature"};
    std::unique_ptr<shapefactor::FitAccumulator> sums;
    for (int i = 1; i <= 30; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "/f%03d.scan.body.ply", i);
      if (!std::filesystem::exists(dir + name)) return nullptr;
      const shapefactor::PopulationBody body = shapefactor::loadPopulationBody(dir + name);
      if (!sums) sums = std::make_unique<shapefactor::FitAccumulator>(sizes, body.mesh);
      sums->add(body.name, shapefactor::fitPoints(body), shapefactor::sizesOf(body, sizes));
    }
    return std::make_unique<shapefactor::Model>(sums->solve({}));
  }();
  return fitted.get();
}

bool ready(benchmark::State& state) {
  if (model() && std::filesystem::exists(kAnsur)) return true;
  state.SkipWithError("need 30 processed bodies in $SF_BODIES_DIR and the ANSUR table in shared/data");
  return false;
}

SizeChart ansurChart() {
  return readSizeChart(kAnsur, ColumnMap::ansur(), model()->sizes(), plausibleRanges(*model()));
}

void BM_GradeAnsurRow(benchmark::State& state) {
  if (!ready(state)) return;
  const SizeChart chart = ansurChart();
  const Grader grader(*model(), GradeOptions{state.range(0) != 0});
  shapefactor::MorphedBody body;
  size_t row = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(grader.grade(chart.rows[row], body));
    row = (row + 1) % chart.rows.size();
  }
  state.SetLabel(state.range(0) ? "closed loop" : "open loop");
}
BENCHMARK(BM_GradeAnsurRow)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_SurfaceCheck(benchmark::State& state) {
  if (!ready(state)) return;
  const SurfaceCheck check(model()->referenceMesh());
  const shapefactor::MorphedBody body = model()->morph({{"bust", 950}});
  for (auto _ : state) benchmark::DoNotOptimize(check.check(body.vertices));
}
BENCHMARK(BM_SurfaceCheck)->Unit(benchmark::kMillisecond);

void BM_ReadAnsurTable(benchmark::State& state) {
  if (!ready(state)) return;
  for (auto _ : state) benchmark::DoNotOptimize(ansurChart());
}
BENCHMARK(BM_ReadAnsurTable)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
