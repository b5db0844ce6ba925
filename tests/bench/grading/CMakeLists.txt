sf_add_benchmark(bench_grading SOURCES BenchGrading.cpp DEPS sf::grading sf::shapefactor)
