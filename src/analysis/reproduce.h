// hrisim reproduce: the thesis' experiments E1–E5 (§3.2.5, §3.2.6, §3.3, §3.4, §4.2) with the batch runner, each into
// DIR/<experiment>/ like `hrisim run --out DIR/<experiment>`, at trial counts for one of three
// modes, and DIR/reproduction.json saying what ran (the report script reads it). The plots and
// REPORT.md come from scripts/plots/report.py, started by the command afterwards.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "analysis/plan_sequence.h"

namespace hrisim {

enum class ReproductionMode { kCi, kQuick, kFull };
const char* ModeName(ReproductionMode mode);

// Repetitions per configuration (variant × sweep point) of one experiment, and how many of the
// first repetitions also get time series (-1: all). Trials are seeded by their identity, so the
// first k repetitions of a run with N ≥ k are the trials of a run with k: time series for a few
// trials come from a second, small run of the same sweep.
struct ModeCounts {
  int trials = 1;
  int timeseries_trials = 0;
};

struct ExperimentPlan {
  std::string id;      // the scenario file's stem (scenarios/<id>.yaml) and the results folder
  std::string title;   // e.g. "E1 crossing"
  std::string thesis;  // where the thesis reports it
  ModeCounts full, quick, ci;
  const ModeCounts& For(ReproductionMode mode) const;
  // Fig 3.18's sequence of plans (analysis/plan_sequence.h), drawn after the trials in every
  // mode (one trial re-run, a few dozen plans: well under a second of E1's run).
  std::optional<PlanSequenceConfig> plan_sequence;
};

// The table of the thesis' experiments, `experiments.yaml` in the scenarios folder (E1, E2a, E2b,
// E3, E4, E5 in that order, with the thesis' trial counts for full); the report script reads the
// same file. Throws ConfigError naming file:line:col for a malformed table.
std::vector<ExperimentPlan> LoadExperiments(const std::string& file);
std::string ExperimentsFile(const std::string& scenarios_dir);

struct ReproduceOptions {
  ReproductionMode mode = ReproductionMode::kQuick;
  std::string out_dir = "results";
  std::string scenarios_dir = "scenarios";
  int jobs = 1;
  std::vector<std::string> only;  // experiment ids to run (empty: all)
  std::optional<int> trials;      // replaces every experiment's count (tests, smoke runs)
  // An experiment directory that already holds a run is resumed when its configuration hash is
  // this run's (so running reproduce twice is cheap and keeps the results), and refused before
  // anything runs when it differs, unless overwrite.
  bool overwrite = false;
  bool progress = true;
  bool counterfactual = false;  // --counterfactual: every trial paired with its run without the robots
  const std::atomic<bool>* stop = nullptr;
};

struct ExperimentRun {
  std::string id;
  std::string file;
  std::string status;  // ran, skipped (no scenario file), failed (bad file or trial errors), interrupted
  std::string note;
  int trials_per_configuration = 0;
  int configurations = 0;
  std::size_t trials = 0;
  int timeseries_trials = 0;           // per configuration; -1 all
  double wall_s = 0.0;                 // everything: the sweep, Fig 3.18
  double counterfactual_wall_s = 0.0;  // of the trials' time, spent in their counterfactual runs
  // The benchmark (docs/performance.md#the-benchmark): the sweep's trials run now, their simulated
  // seconds and the sweep's wall time; trials per second and the real-time factor (simulated
  // seconds per wall second, all workers together) follow from them.
  std::size_t ran = 0;
  double sim_s = 0.0;
  double sweep_wall_s = 0.0;
  double trials_per_s() const { return sweep_wall_s > 0 ? ran / sweep_wall_s : 0.0; }
  double realtime_factor() const { return sweep_wall_s > 0 ? sim_s / sweep_wall_s : 0.0; }
  std::vector<std::pair<std::string, std::size_t>> outcomes;
};

struct ReproductionReport {
  std::vector<ExperimentRun> experiments;
  bool interrupted = false;
  double wall_s = 0.0;
};

// Throws ConfigError for bad options (an unknown --only id) before running anything. A scenario
// file that does not parse is reported as that experiment's failure; the others still run.
ReproductionReport RunReproduction(const ReproduceOptions& options);

// DIR/reproduction.json: mode, jobs, versions and one entry per experiment.
std::string FormatReproductionJson(const ReproduceOptions& options, const ReproductionReport& report);

}  // namespace hrisim
