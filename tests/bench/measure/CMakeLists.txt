sf_add_benchmark(bench_measure SOURCES BenchMeasure.cpp DEPS sf::measure sf::phantom)
