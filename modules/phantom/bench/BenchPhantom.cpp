// Speed of the built-in phantom: one calibrated body, one default scan.
#include "phantom/PhantomBody.h"
#include "phantom/PhantomScan.h"
#include <benchmark/benchmark.h>

static void BM_PhantomBody(benchmark::State& state) {
  for (auto _ : state) {
    sf::PhantomBody body(sf::PhantomSizes{});
    benchmark::DoNotOptimize(body.mesh().vertices.data());
  }
}
BENCHMARK(BM_PhantomBody)->Unit(benchmark::kMillisecond);

static void BM_PhantomScan150k(benchmark::State& state) {
  for (auto _ : state) {
    sf::PhantomScan scan = sf::makePhantomScan(sf::PhantomSizes{});
    benchmark::DoNotOptimize(scan.cloud.points.data());
  }
}
BENCHMARK(BM_PhantomScan150k)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
