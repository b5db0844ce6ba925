sf_add_benchmark(bench_model SOURCES BenchModel.cpp DEPS sf::shapefactor)
