// The one main() of xstiff_bench: every bench/*.cc registers Google Benchmarks only.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
