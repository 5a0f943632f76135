// The results of one run of a shard: the rows of trials.csv by position in the shard (those
// resumed from an earlier run and those finished now), and the files written from them:
// trials.csv (rewritten atomically as rows come in), manifest.yaml and summary.csv.
// Record and Counts are for any thread; everything else is for the thread that runs the sweep.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "batch/manifest.h"
#include "batch/runner.h"
#include "batch/sweep.h"

namespace hrisim {

// A finished trial as the store keeps it.
struct TrialRecord {
  std::string line;     // its trials.csv row, newline included
  std::string outcome;  // TrialOutcomeName
  double trial_wall_s = 0.0;
  double counterfactual_wall_s = 0.0;
  double sim_s = 0.0;
  std::string observer_error;  // what the TrialObserver threw ("" when it did not)
};

struct TrialCounts {
  std::size_t done = 0;      // trials recorded in this run
  std::size_t failures = 0;  // of those, outcome "error"
};

// When trials.csv is rewritten while trials finish: after every_rows new rows, or period_s
// after the last write when a row came in since.
struct FlushPolicy {
  std::size_t every_rows = 1;
  double period_s = 1.0;
};

// Where flushing stands; the caller starts it when the workers start.
struct FlushState {
  std::chrono::steady_clock::time_point last_write;
  std::size_t done = 0;  // TrialCounts::done in the last write
};

class ResultStore {
 public:
  // Checks the output directory and, with options.resume, the earlier run's manifest and reads
  // its finished rows. Throws ConfigError before anything is written.
  ResultStore(const Sweep& sweep, const RunnerOptions& options, const std::vector<TrialSpec>& shard);

  std::size_t resumed() const { return resumed_; }
  const std::string& trials_path() const { return trials_path_; }
  // Positions in the shard without a row, in order: the trials to run.
  std::vector<std::size_t> Missing() const;

  // manifest.yaml (complete: false) and trials.csv with the resumed rows; the directory exists.
  void Begin(int jobs);

  // From a worker: the row of the trial at position k of the shard.
  void Record(std::size_t k, TrialRecord record, const std::string& trial_id);
  TrialCounts Counts() const;

  // Rewrites trials.csv when `policy` says it is due; a failed write is kept (write_error) and
  // ends the flushing. Returns false when this call's write failed.
  bool FlushIfDue(const FlushPolicy& policy, FlushState* state);
  // After the workers ended: trials.csv once more, even after a failed write (space may have
  // come back, and every finished row counts). Returns its content.
  std::string SaveAll();
  // The first write of trials.csv that failed ("" when none did).
  const std::string& write_error() const { return write_error_; }
  // Rows in the last trials.csv written completely.
  std::size_t saved() const { return saved_; }

  // What the rows say (ran, complete, errors, outcomes) and the workers' sums.
  void Tally(RunnerReport* report) const;
  // summary.csv from trials.csv's `content`, then manifest.yaml with complete and end_utc.
  void WriteSummaryAndManifest(const std::string& content, std::size_t trials_run, bool complete);

 private:
  std::string FileContent() const;  // caller holds mu_
  void WriteManifest(bool complete);
  bool Save(const std::string& content, std::size_t rows);

  const Sweep& sweep_;
  const std::string out_dir_, trials_path_, manifest_path_, header_;
  const std::size_t size_;
  Manifest manifest_;
  std::size_t resumed_ = 0;

  mutable std::mutex mu_;  // guards the rows and the sums below while workers run
  // Rows by position in the shard; resumed ones are kept verbatim (trials are deterministic, so
  // the file ends up byte-identical to an uninterrupted run's).
  std::vector<std::string> lines_;
  std::vector<char> have_;
  std::vector<std::string> outcome_;
  TrialCounts counts_;
  double trial_wall_s_ = 0.0, counterfactual_wall_s_ = 0.0, sim_s_ = 0.0;
  std::size_t observer_failures_ = 0;

  // The calling thread's only.
  std::size_t saved_ = 0;
  std::string write_error_;
};

}  // namespace hrisim
