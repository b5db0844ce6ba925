#pragma once
// BENCHMARK_MAIN with the heap settings of the CLI and the Studio
// (core/HeapReuse.h), so a step is timed as they run it. A benchmark's main():
//   int main(int argc, char** argv) { return sf::bench::runWithHeapReuse(argc, argv); }
#include "core/HeapReuse.h"
#include <benchmark/benchmark.h>

namespace sf::bench {

inline int runWithHeapReuse(int argc, char** argv) {
  keepFreedHeapForReuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace sf::bench
