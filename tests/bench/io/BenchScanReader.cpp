// Loading speed of the dense benchmark scan (target: median <= 30 ms).
// Run: bench_io --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
#include "io/FileBuffer.h"
#include "io/PlyReader.h"
#include "io/PlyWriter.h"
#include "io/ScanReader.h"
#include <benchmark/benchmark.h>
#include <filesystem>
#include <unistd.h>

namespace {

const std::string kDense = std::string(SF_SHARED_DATA_DIR) + "/bench/dense.scan.ply";

void BM_ReadDenseScanPly(benchmark::State& state) {
  size_t points = 0;
  for (auto _ : state) {
    sf::PointCloud cloud = sf::io::readScan(kDense);
    points = cloud.size();
    benchmark::DoNotOptimize(cloud.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_ReadDenseScanPly)->Unit(benchmark::kMillisecond);

// The same cloud as ascii PLY: the slowest supported PLY path.
void BM_ReadDenseScanAsciiPly(benchmark::State& state) {
  const std::string ascii = (std::filesystem::temp_directory_path() /
                             ("sf_bench_dense_" + std::to_string(::getpid()) + ".ply")).string();
  sf::io::writePly(ascii, sf::io::readScan(kDense), sf::io::PlyEncoding::Ascii);
  for (auto _ : state) benchmark::DoNotOptimize(sf::io::readScan(ascii).points.data());
  std::filesystem::remove(ascii);
}
BENCHMARK(BM_ReadDenseScanAsciiPly)->Unit(benchmark::kMillisecond);

void BM_WriteDenseScanPly(benchmark::State& state) {
  const sf::PointCloud cloud = sf::io::readScan(kDense);
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("sf_bench_out_" + std::to_string(::getpid()) + ".ply")).string();
  for (auto _ : state) sf::io::writePly(out, cloud);
  std::filesystem::remove(out);
}
BENCHMARK(BM_WriteDenseScanPly)->Unit(benchmark::kMillisecond);

// The parts of a load, to see where the time goes.
void BM_LoadDenseFileBytes(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(sf::io::FileBuffer::load(kDense).data());
}
BENCHMARK(BM_LoadDenseFileBytes)->Unit(benchmark::kMillisecond);

void BM_ParseDensePlyInMemory(benchmark::State& state) {
  const sf::io::FileBuffer file = sf::io::FileBuffer::load(kDense);
  for (auto _ : state) benchmark::DoNotOptimize(sf::io::parsePly(file, {}).points.data());
}
BENCHMARK(BM_ParseDensePlyInMemory)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
