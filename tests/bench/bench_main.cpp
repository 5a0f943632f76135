// The benchmarks' main: the built-in components registered once (agents/components.h), then
// every benchmark.
#include <benchmark/benchmark.h>

#include "agents/components.h"

int main(int argc, char** argv) {
  hrisim::RegisterBuiltIns();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
