sf_add_benchmark(bench_model SOURCES BenchModel.cpp DEPS sf::shapefactor)
# Not a Google Benchmark: one process per shard, timed by scripts/bench-fit-shards.sh.
sf_add_benchmark(bench_fit_shards SOURCES BenchFitShards.cpp DEPS sf::shapefactor)
