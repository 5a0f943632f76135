#include "batch/runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <vector>

#include <fmt/core.h>

#include "common/config_error.h"
#include "common/io.h"
#include "batch/result_store.h"
#include "batch/worker_pool.h"
#include "results/timeseries.h"
#include "results/trials_csv.h"

namespace hrisim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::string FormatDuration(double s) {
  if (!std::isfinite(s)) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60);
  return fmt::format("{}:{:02}", t / 60, t % 60);
}

// Progress on stderr: a bar redrawn in place on a terminal, plain lines otherwise (logs, Slurm).
class Progress {
 public:
  Progress(bool enabled, std::size_t total)
      : enabled_(enabled && total > 0),
        tty_(isatty(2) == 1),
        total_(total),
        every_(std::max<std::size_t>(1, total / 20)),
        start_(Clock::now()) {}

  void Update(std::size_t done, std::size_t failures, bool final_update) {
    if (!enabled_ || (done == last_done_ && !final_update)) return;
    const auto now = Clock::now();
    if (tty_) {
      if (!final_update && now - last_draw_ < std::chrono::milliseconds(100)) return;
      last_draw_ = now;
      constexpr int kWidth = 24;
      const int filled = static_cast<int>(kWidth * done / total_);
      std::fprintf(stderr, "\r[%s%s] %s   ", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '-').c_str(), Status(done, failures, now).c_str());
      if (final_update) std::fputc('\n', stderr);
    } else {
      const bool step = done / every_ != last_done_ / every_;
      if (!step && !(final_update && done != last_done_)) return;
      std::fprintf(stderr, "hrisim: %s\n", Status(done, failures, now).c_str());
    }
    std::fflush(stderr);
    last_done_ = done;
  }

 private:
  std::string Status(std::size_t done, std::size_t failures, Clock::time_point now) const {
    const double elapsed = Seconds(now - start_);
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double eta = rate > 0 ? (total_ - done) / rate : std::nan("");
    return fmt::format("{}/{} trials  {:.2f} trials/s  ETA {}  {} failed", done, total_, rate,
                       done == total_ ? "0:00" : FormatDuration(eta), failures);
  }

  bool enabled_, tty_;
  std::size_t total_, every_;
  Clock::time_point start_, last_draw_{};
  std::size_t last_done_ = 0;
};

TrialResult ErrorResult(const Scenario& s, uint64_t seed, const std::string& message) {
  TrialResult r;  // as RunTrial reports an exception
  r.scenario = s.name;
  r.seed = seed;
  r.outcome = TrialOutcome::kError;
  r.finished = true;
  r.message = message;
  return r;
}

// Trial k of the sweep's order is in shard I of N when k % N == I.
std::vector<TrialSpec> ShardTrials(const std::vector<TrialSpec>& all, const ShardSpec& shard) {
  std::vector<TrialSpec> out;
  for (const TrialSpec& t : all)
    if (t.index % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index)) out.push_back(t);
  return out;
}

// --jobs, at least 1 and no more than there are trials to run.
int WorkerCount(int jobs, std::size_t trials) {
  return static_cast<int>(
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)), 1, std::max<std::size_t>(1, trials)));
}

// Time series of the first repetitions only (reproduce's quick mode): recorded in this run.
bool RecordsTimeseries(const RunnerOptions& o, const TrialSpec& spec) {
  return o.timeseries && (o.timeseries_repetitions < 0 || spec.repetition < o.timeseries_repetitions);
}

// One trial run to its end: its row for the store and, when recorded, its time series.
struct TrialOutput {
  bool abandoned = false;  // a stop came first: nothing to record
  TrialRecord record;
  bool record_series = false;
  std::string timeseries_csv;
};

// The trial of `spec`, its observer and, with a counterfactual, its pairing. A trial that
// throws becomes an error row; any other exception is the caller's (it stops the run).
TrialOutput RunOneTrial(const Sweep& sweep, const TrialSpec& spec, const RunnerOptions& o,
                        const TrialObserver& observer, const WorkerPool& pool) {
  const SweepConfiguration& conf = sweep.configurations[spec.configuration];
  TrialOutput out;
  const auto t0 = Clock::now();
  TrialResult r;
  try {
    TrialOptions trial_options;
    trial_options.record_trajectory = RecordsTimeseries(o, spec) || o.record_trajectory;
    Trial trial(conf.scenario, spec.seed, trial_options);
    while (trial.Step())
      if (pool.Stopping()) {
        out.abandoned = true;
        return out;
      }
    r = trial.Result();
    if (observer) try {
        observer(conf, spec, trial, r);
      } catch (const std::exception& e) {
        out.record.observer_error = e.what();
      }
  } catch (const std::exception& e) {
    r = ErrorResult(conf.scenario, spec.seed, e.what());
  }
  out.record.trial_wall_s = Seconds(Clock::now() - t0);
  if (conf.scenario.counterfactual && r.outcome != TrialOutcome::kError) {
    // The same seed without the agents under study: what the others do when alone.
    const auto t1 = Clock::now();
    ApplyCounterfactual(RunTrial(*conf.scenario.counterfactual, spec.seed), &r);
    out.record.counterfactual_wall_s = Seconds(Clock::now() - t1);
  }
  out.record_series = RecordsTimeseries(o, spec);
  if (out.record_series) out.timeseries_csv = FormatTimeseriesCsv(conf.scenario, r);
  r.trajectory.clear();
  out.record.outcome = TrialOutcomeName(r.outcome);
  out.record.sim_s = r.sim_time_s;
  out.record.line = TrialsCsvLine(conf.scenario, TrialRow{spec.id, conf.variant, conf.parameters, std::move(r)},
                                  sweep.metric_columns);
  return out;
}

// trials.csv as the workers finish; a failed write stops them (the last complete file stays).
void FlushWhileWorking(const FlushPolicy& policy, WorkerPool* pool, ResultStore* store, Progress* progress) {
  FlushState flush{Clock::now(), store->Counts().done};
  while (pool->Wait(std::chrono::milliseconds(100))) {
    const TrialCounts counts = store->Counts();
    progress->Update(counts.done, counts.failures, false);
    if (!store->FlushIfDue(policy, &flush)) pool->Abort();
  }
}

// The text of a worker's exception ("" when there was none).
std::string FailureText(const std::exception_ptr& failure) {
  if (!failure) return "";
  try {
    std::rethrow_exception(failure);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "a worker failed with an unknown exception";
  }
}

}  // namespace

std::string ShardSpec::Text() const { return fmt::format("{}/{}", index, count); }

ShardSpec ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto number = [&](const std::string& s, long* out) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    *out = std::stol(s);
    return true;
  };
  long i = -1, n = -1;
  if (slash == std::string::npos || !number(text.substr(0, slash), &i) || !number(text.substr(slash + 1), &n))
    throw ConfigError(fmt::format("--shard: expected I/N (0-based, e.g. 0/4 … 3/4), got '{}'", text));
  if (n < 1 || i >= n)
    throw ConfigError(fmt::format("--shard: '{}' is out of range; I/N needs N >= 1 and 0 <= I < N (0-based)", text));
  return {static_cast<int>(i), static_cast<int>(n)};
}

RunnerReport RunSweep(const Sweep& sweep, const RunnerOptions& o) {
  const auto t_start = Clock::now();
  RunnerReport report;
  const std::vector<TrialSpec> shard = ShardTrials(ListTrials(sweep), o.shard);
  report.total = shard.size();
  ResultStore store(sweep, o, shard);
  report.resumed = store.resumed();
  const std::vector<std::size_t> todo = store.Missing();
  const int jobs = WorkerCount(o.jobs, todo.size());

  // Everything was validated: from here on, files are written.
  MakeDirectories(o.out_dir);
  if (o.timeseries) MakeDirectories(o.out_dir + "/timeseries");
  store.Begin(jobs);

  WorkerPool pool(o.stop);
  auto make_work = [&]() -> WorkerPool::Work {
    TrialObserver observer = o.make_observer ? o.make_observer() : TrialObserver{};
    return [&, observer = std::move(observer)](std::size_t j) {
      const TrialSpec& spec = shard[todo[j]];
      TrialOutput out = RunOneTrial(sweep, spec, o, observer, pool);
      if (out.abandoned) return false;
      // The row first: a time series that cannot be written stops the run but keeps the trial.
      store.Record(todo[j], std::move(out.record), spec.id);
      pool.Notify();
      if (out.record_series)
        WriteFileAtomic(fmt::format("{}/timeseries/{}.csv", o.out_dir, TrialFileStem(spec.id)), out.timeseries_csv);
      return true;
    };
  };

  Progress progress(o.progress, todo.size());
  pool.Start(jobs, todo.size(), make_work);
  FlushWhileWorking(FlushPolicy{std::max<std::size_t>(1, todo.size() / 20), o.flush_period_s}, &pool, &store,
                    &progress);
  pool.Join();
  const TrialCounts counts = store.Counts();
  progress.Update(counts.done, counts.failures, true);

  store.Tally(&report);
  const std::string content = store.SaveAll();
  std::string failure = store.write_error();  // the first write that failed, in a worker or here
  if (failure.empty()) failure = FailureText(pool.failure());
  if (failure.empty()) {
    try {
      store.WriteSummaryAndManifest(content, report.ran, report.complete);
    } catch (const std::exception& e) {
      failure = e.what();  // the manifest then still says complete: false, so --resume works
    }
  }
  if (!failure.empty())
    throw std::runtime_error(
        fmt::format("{}; {} of {} finished trial(s) are in {} (its last complete write); "
                    "free space if needed and continue with --resume",
                    failure, store.saved(), report.resumed + report.ran, store.trials_path()));
  report.wall_s = Seconds(Clock::now() - t_start);
  return report;
}

}  // namespace hrisim
