// Scoring the human models on a recorded scene (docs/human-validation.md#timing): every scored
// person of Zara01 under every model and baseline, one real trial per person and model, on the
// two workers the target names (≤ 60 s per scene on 2 cores).
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "analysis/human_validation.h"
#include "test_paths.h"

namespace hrisim {
namespace {

void BM_ScoreWholeScene(benchmark::State& state, const std::string& scene) {
  const std::string dir = std::string(HRISIM_SOURCE_DIR) + "/models/recordings/" + scene;
  const Recording rec = LoadRecording(dir);
  HumanValidationOptions o;
  o.jobs = static_cast<int>(state.range(0));
  o.work_dir = (std::filesystem::temp_directory_path() / "hrisim-bench-score-humans").string();
  o.models_dir = std::string(HRISIM_SOURCE_DIR) + "/models";
  int people = 0;
  for (auto _ : state) people = ScoreScene(rec, dir, o).people;
  state.counters["people"] = people;
}

BENCHMARK_CAPTURE(BM_ScoreWholeScene, zara01, std::string("zara01"))
    ->Arg(2)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hrisim
