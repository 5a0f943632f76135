// The batch runner: the trials of a sweep (or one shard of them) on worker threads, each trial
// with its own mjData, agents and seed, so results do not depend on --jobs, order or shard.
// Output under the run directory (all written atomically):
//   trials.csv        rewritten as trials finish (at least every flush_period_s) and at the end,
//                     always in the deterministic order, so an interrupted run keeps every
//                     finished trial readable
//   summary.csv       at the end (summary.h)
//   manifest.yaml     at the start (complete: false) and at the end (manifest.h)
//   timeseries/<id>.csv on request (timeseries.h)
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <string>

#include "batch/sweep.h"
#include "sim/trial.h"

namespace hrisim {

// Trial k of the sweep's deterministic order belongs to shard I of N when k % N == I.
struct ShardSpec {
  int index = 0;  // 0-based: 0 <= index < count (matches sbatch --array=0-(N-1))
  int count = 1;
  std::string Text() const;  // "I/N"
};

// "I/N"; throws ConfigError naming --shard when malformed or out of range.
ShardSpec ParseShard(const std::string& text);

// Called on the worker thread right after a trial ends, while its final state (trial.data())
// is alive: renders and similar per-thread work. It must not change what trials.csv records.
using TrialObserver =
    std::function<void(const SweepConfiguration&, const TrialSpec&, const Trial&, const TrialResult&)>;

struct RunnerOptions {
  std::string out_dir;
  int jobs = 1;  // worker threads (capped at the number of trials to run)
  ShardSpec shard;
  bool resume = false;      // keep the rows of out_dir/trials.csv; needs the same configuration hash
  bool overwrite = false;   // replace the results in out_dir (without it or resume, finished trials there are refused)
  bool timeseries = false;  // timeseries/<trial>.csv (records trajectories)
  int timeseries_repetitions = -1;  // with timeseries: only repetitions below this (-1: all)
  bool record_trajectory = false;   // for an observer that draws trajectories
  bool progress = true;             // progress on stderr: a bar on a terminal, else a line every total/20 trials
  double flush_period_s = 1.0;      // trials.csv is rewritten at least this often while trials finish
  std::function<TrialObserver()> make_observer;  // one observer per worker, made on its thread
  const std::atomic<bool>* stop = nullptr;       // when set (SIGINT): abandon running trials, write, return
};

struct RunnerReport {
  std::size_t total = 0;               // trials in this shard
  std::size_t resumed = 0;             // rows kept from an earlier run
  std::size_t ran = 0;                 // trials run now
  std::size_t errors = 0;              // rows with outcome "error" in the final trials.csv
  std::size_t observer_failures = 0;   // e.g. renders that could not be written (warned on stderr)
  bool complete = false;               // every trial of the shard is in trials.csv
  double wall_s = 0.0;                 // RunSweep from start to end
  double trial_wall_s = 0.0;           // sum of the trials' own wall times (overhead = the rest)
  double counterfactual_wall_s = 0.0;  // sum of the paired counterfactual trials' wall times
  double sim_s = 0.0;                  // simulated seconds of the trials run now (real-time factor = sim_s / wall_s)
  std::map<std::string, std::size_t> outcomes;  // over the final trials.csv
};

// Throws ConfigError for bad input (--resume mismatch, an --out holding finished trials without
// --resume or --overwrite, ...) before writing anything. A failed write (a full disk) stops the
// workers and throws std::runtime_error saying how many finished trials the last complete
// trials.csv holds; that file is never left half-written.
RunnerReport RunSweep(const Sweep& sweep, const RunnerOptions& options);

}  // namespace hrisim
