// The batch runner on E1 (scenarios/go-to-goal/crossing.yaml, 16 trials): trials per second at
// --jobs 1 and 2, parallel efficiency, and the runner's overhead — its wall time times the jobs
// minus the trials' own wall times — per trial and as a fraction of the trial time (issue 6's
// targets: efficiency >= 0.9 at 2 jobs, overhead < 5 %).
#include <string>

#include <benchmark/benchmark.h>

#include "batch/runner.h"
#include "batch/sweep.h"
#include "test_paths.h"

namespace hrisim {
namespace {

constexpr int kTrials = 16;

const Sweep& CrossingSweep() {
  static const Sweep sweep =
      LoadSweep(std::string(HRISIM_SOURCE_DIR) + "/scenarios/go-to-goal/crossing.yaml", {{}, kTrials, std::nullopt});
  return sweep;
}

RunnerReport RunOnce(int jobs) {
  RunnerOptions o;
  o.out_dir = "/tmp/hrisim-bench-runner-j" + std::to_string(jobs);
  o.jobs = jobs;
  o.progress = false;
  return RunSweep(CrossingSweep(), o);
}

void BM_Runner(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  double wall_s = 0, trial_s = 0, trials = 0;
  for (auto _ : state) {
    const RunnerReport r = RunOnce(jobs);
    wall_s += r.wall_s;
    trial_s += r.trial_wall_s;
    trials += static_cast<double>(r.ran);
  }
  const double overhead_s = wall_s * jobs - trial_s;  // includes idle workers at the end
  state.counters["trials_per_s"] = trials / wall_s;
  state.counters["trial_ms"] = 1e3 * trial_s / trials;
  state.counters["overhead_ms_per_trial"] = 1e3 * overhead_s / trials;
  state.counters["overhead_fraction"] = overhead_s / trial_s;
}
BENCHMARK(BM_Runner)->Arg(1)->Arg(2)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

// Both job counts back to back in each iteration, so the ratio sees the same machine load.
void BM_RunnerParallelEfficiency(benchmark::State& state) {
  double one_s = 0, two_s = 0;
  for (auto _ : state) {
    one_s += RunOnce(1).wall_s;
    two_s += RunOnce(2).wall_s;
  }
  state.counters["efficiency_2_jobs"] = one_s / (2.0 * two_s);
}
BENCHMARK(BM_RunnerParallelEfficiency)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hrisim
