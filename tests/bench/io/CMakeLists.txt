sf_add_benchmark(bench_io SOURCES BenchScanReader.cpp DEPS sf::io)
