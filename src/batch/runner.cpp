#include "batch/runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <unordered_map>
#include <vector>

#include <fmt/core.h>

#include "common/config.h"
#include "common/io.h"
#include "results/csv_table.h"
#include "batch/manifest.h"
#include "results/summary.h"
#include "results/timeseries.h"
#include "results/trials_csv.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;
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

// An output directory that holds finished trials is only written with --resume (keep them) or
// --overwrite (replace them): rerunning a sweep by mistake must not truncate expensive results.
void CheckOutputDirectory(const RunnerOptions& o, const std::string& trials_path) {
  if (o.resume && o.overwrite) throw ConfigError("--resume and --overwrite: choose one");
  std::error_code ec;
  const fs::file_status st = fs::status(o.out_dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw ConfigError(fmt::format("--out: {} exists and is not a directory", o.out_dir));
  if (o.resume || !fs::exists(st)) return;
  std::size_t finished = 0;
  if (fs::exists(trials_path, ec)) {
    try {
      finished = ParseCsv(ReadFile(trials_path, "trials.csv"), trials_path).rows.size();
    } catch (const ConfigError&) {
      finished = 1;  // unreadable: still not ours to destroy silently
    }
  }
  if (finished == 0) return;
  if (!o.overwrite)
    throw ConfigError(
        fmt::format("--out: {} already holds {} finished trial(s); continue them with --resume or "
                    "replace them with --overwrite",
                    trials_path, finished));
  // Outputs of the earlier run that this one may not rewrite: never mixed with the new ones.
  for (const char* stale : {"timeseries", "renders", "summary.csv", "index.html", "view"})
    fs::remove_all(fs::path(o.out_dir) / stale, ec);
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
  const std::vector<TrialSpec> all = ListTrials(sweep);
  std::vector<TrialSpec> shard;
  for (const TrialSpec& t : all)
    if (t.index % static_cast<std::size_t>(o.shard.count) == static_cast<std::size_t>(o.shard.index))
      shard.push_back(t);
  report.total = shard.size();

  const std::vector<std::string>& metric_columns = sweep.metric_columns;
  const std::string header = TrialsCsvHeader(metric_columns, sweep.parameter_names);
  const std::size_t outcome_col = TrialsCsvLayout{sweep.parameter_names.size()}.outcome();
  const std::string trials_path = o.out_dir + "/trials.csv";
  const std::string manifest_path = o.out_dir + "/manifest.yaml";

  // Rows by position in the shard; resumed ones are kept verbatim (trials are deterministic, so
  // the file ends up byte-identical to an uninterrupted run's).
  std::vector<std::string> lines(shard.size());
  std::vector<char> have(shard.size(), 0);
  std::vector<std::string> outcome(shard.size());
  Manifest manifest = MakeManifest(sweep);
  CheckOutputDirectory(o, trials_path);
  if (o.resume) {
    std::error_code ec;
    if (!fs::exists(manifest_path, ec))
      throw ConfigError(
          fmt::format("--resume: {} not found; there is no run to resume in {}", manifest_path, o.out_dir));
    const Manifest old = ReadManifest(manifest_path);
    if (old.configuration_hash != sweep.configuration_hash)
      throw ConfigError(fmt::format(
          "--resume: configuration hash {} of this run differs from {} in {}: the scenario, its overrides or the "
          "number of trials changed; run into a new --out instead",
          sweep.configuration_hash, old.configuration_hash, manifest_path));
    if (old.shard != o.shard.Text())
      throw ConfigError(
          fmt::format("--resume: {} was shard {}, this run is shard {}", manifest_path, old.shard, o.shard.Text()));
    if (fs::exists(trials_path, ec)) {
      const CsvTable table = ParseCsv(ReadFile(trials_path, "trials.csv"), trials_path);
      if (table.header != ParseCsv(header, "header").header)
        throw ConfigError(fmt::format("--resume: {} has other columns than this run writes", trials_path));
      std::unordered_map<std::string, std::size_t> position;
      for (std::size_t k = 0; k < shard.size(); ++k) position.emplace(shard[k].id, k);
      for (const CsvRecord& r : table.rows) {
        auto it = position.find(r.fields[TrialsCsvLayout::kTrialId]);
        if (it == position.end() || have[it->second]) continue;
        have[it->second] = 1;
        lines[it->second] = r.text;
        outcome[it->second] = r.fields[outcome_col];
        ++report.resumed;
      }
    }
    manifest.start_utc = old.start_utc;
  } else {
    manifest.start_utc = UtcNow();
  }

  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < shard.size(); ++k)
    if (!have[k]) todo.push_back(k);
  const int jobs = static_cast<int>(
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, o.jobs)), 1, std::max<std::size_t>(1, todo.size())));
  manifest.shard = o.shard.Text();
  manifest.jobs = jobs;
  manifest.trials_total = shard.size();
  manifest.trials_resumed = report.resumed;

  // Everything was validated: from here on, files are written.
  MakeDirectories(o.out_dir);
  if (o.timeseries) MakeDirectories(o.out_dir + "/timeseries");

  std::mutex mu;
  std::condition_variable cv;
  std::size_t done = 0, failures = 0;
  int active = jobs;
  std::exception_ptr fatal;
  std::atomic<bool> abort{false};
  std::atomic<std::size_t> next{0};

  auto file_content = [&] {  // caller holds mu
    std::string out = header;
    for (std::size_t k = 0; k < shard.size(); ++k)
      if (have[k]) out += lines[k];
    return out;
  };
  auto write_manifest = [&](bool complete) {
    manifest.complete = complete;
    manifest.end_utc = complete ? UtcNow() : "";
    std::size_t errors = 0;
    for (std::size_t k = 0; k < shard.size(); ++k)
      errors += have[k] && outcome[k] == TrialOutcomeName(TrialOutcome::kError);
    manifest.errors = errors;
    WriteFileAtomic(manifest_path, FormatManifest(manifest));
  };
  write_manifest(false);
  WriteFileAtomic(trials_path, file_content());

  // Time series of the first repetitions only (reproduce's quick mode): recorded in this run.
  auto recorded = [&](const TrialSpec& spec) {
    return o.timeseries && (o.timeseries_repetitions < 0 || spec.repetition < o.timeseries_repetitions);
  };
  auto stopping = [&] {
    return abort.load(std::memory_order_relaxed) || (o.stop && o.stop->load(std::memory_order_relaxed));
  };

  // A finished trial's row, under the lock.
  auto record = [&](std::size_t k, std::string line, const std::string& result_outcome, bool r_error, double trial_s,
                    double counterfactual_s, double sim_s, const std::string& observer_error, const std::string& id) {
    std::lock_guard<std::mutex> lock(mu);
    lines[k] = std::move(line);
    have[k] = 1;
    outcome[k] = result_outcome;
    ++done;
    failures += r_error;
    report.trial_wall_s += trial_s;
    report.counterfactual_wall_s += counterfactual_s;
    report.sim_s += sim_s;
    if (!observer_error.empty() && report.observer_failures++ == 0)
      std::fprintf(stderr, "warning: trial %s: %s\n", id.c_str(), observer_error.c_str());
    cv.notify_one();
  };

  // Nothing may escape a worker: the first exception stops the others and is rethrown after
  // every finished trial was written.
  auto worker = [&] {
    try {
      TrialObserver observer = o.make_observer ? o.make_observer() : TrialObserver{};
      while (!stopping()) {
        const std::size_t j = next.fetch_add(1);
        if (j >= todo.size()) break;
        const std::size_t k = todo[j];
        const TrialSpec& spec = shard[k];
        const SweepConfiguration& conf = sweep.configurations[spec.configuration];
        const auto t0 = Clock::now();
        TrialResult r;
        bool abandoned = false;
        std::string observer_error;
        try {
          TrialOptions trial_options;
          trial_options.record_trajectory = recorded(spec) || o.record_trajectory;
          Trial trial(conf.scenario, spec.seed, trial_options);
          while (trial.Step())
            if (stopping()) {
              abandoned = true;
              break;
            }
          if (abandoned) break;
          r = trial.Result();
          if (observer) try {
              observer(conf, spec, trial, r);
            } catch (const std::exception& e) {
              observer_error = e.what();
            }
        } catch (const std::exception& e) {
          r = ErrorResult(conf.scenario, spec.seed, e.what());
        }
        double trial_s = Seconds(Clock::now() - t0), counterfactual_s = 0.0;
        if (conf.scenario.counterfactual && r.outcome != TrialOutcome::kError) {
          // The same seed without the agents under study: what the others do when alone.
          const auto t1 = Clock::now();
          ApplyCounterfactual(RunTrial(*conf.scenario.counterfactual, spec.seed), &r);
          counterfactual_s = Seconds(Clock::now() - t1);
        }
        const bool record_series = recorded(spec);
        const std::string timeseries = record_series ? FormatTimeseriesCsv(conf.scenario, r) : "";
        r.trajectory.clear();
        const std::string result_outcome(TrialOutcomeName(r.outcome));
        const bool r_error = r.outcome == TrialOutcome::kError;
        const double sim_s = r.sim_time_s;
        std::string line = TrialsCsvLine(conf.scenario, TrialRow{spec.id, conf.variant, conf.parameters, std::move(r)},
                                         metric_columns);
        // The row first: a time series that cannot be written stops the run but keeps the trial.
        record(k, std::move(line), result_outcome, r_error, trial_s, counterfactual_s, sim_s, observer_error, spec.id);
        if (record_series)
          WriteFileAtomic(fmt::format("{}/timeseries/{}.csv", o.out_dir, TrialFileStem(spec.id)), timeseries);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!fatal) fatal = std::current_exception();
      abort = true;
    }
    std::lock_guard<std::mutex> lock(mu);
    --active;
    cv.notify_one();
  };

  // trials.csv as the workers finish; a failed write stops them (the last complete file stays).
  std::size_t saved = report.resumed;  // rows in the last trials.csv written completely
  std::string write_error;
  auto save = [&](const std::string& content, std::size_t rows) {
    try {
      WriteFileAtomic(trials_path, content);
      saved = rows;
      return true;
    } catch (const std::exception& e) {
      if (write_error.empty()) write_error = e.what();
      abort = true;
      return false;
    }
  };

  Progress progress(o.progress, todo.size());
  std::vector<std::thread> threads;
  if (!todo.empty())
    for (int w = 0; w < jobs; ++w) threads.emplace_back(worker);
  else
    active = 0;
  {
    std::unique_lock<std::mutex> lock(mu);
    auto last_flush = Clock::now();
    std::size_t flushed = done;
    const std::size_t flush_every = std::max<std::size_t>(1, todo.size() / 20);
    while (active > 0) {
      cv.wait_for(lock, std::chrono::milliseconds(100));
      progress.Update(done, failures, false);
      const bool due = write_error.empty() && done != flushed &&
                       (done - flushed >= flush_every || Seconds(Clock::now() - last_flush) >= o.flush_period_s);
      if (!due) continue;
      const std::string content = file_content();
      const std::size_t rows = report.resumed + done;
      flushed = done;
      lock.unlock();
      save(content, rows);
      last_flush = Clock::now();
      lock.lock();
    }
  }
  for (std::thread& t : threads) t.join();
  progress.Update(done, failures, true);

  report.ran = done;
  report.complete = std::all_of(have.begin(), have.end(), [](char h) { return h != 0; });
  for (std::size_t k = 0; k < shard.size(); ++k)
    if (have[k]) ++report.outcomes[outcome[k]];
  const std::string error(TrialOutcomeName(TrialOutcome::kError));
  report.errors = report.outcomes.count(error) ? report.outcomes[error] : 0;
  const std::string content = file_content();
  // Once more after a failure too: space may have come back, and every finished row counts.
  save(content, report.resumed + report.ran);
  std::string failure = write_error;  // the first write that failed, in a worker or here
  if (failure.empty() && fatal) {
    try {
      std::rethrow_exception(fatal);
    } catch (const std::exception& e) {
      failure = e.what();
    } catch (...) {
      failure = "a worker failed with an unknown exception";
    }
  }
  if (failure.empty()) {
    try {
      WriteFileAtomic(o.out_dir + "/summary.csv",
                      FormatSummaryCsv(ParseCsv(content, trials_path), sweep.parameter_names.size()));
      manifest.trials_run = report.ran;
      write_manifest(report.complete);
    } catch (const std::exception& e) {
      failure = e.what();  // the manifest then still says complete: false, so --resume works
    }
  }
  if (!failure.empty())
    throw std::runtime_error(
        fmt::format("{}; {} of {} finished trial(s) are in {} (its last complete write); "
                    "free space if needed and continue with --resume",
                    failure, saved, report.resumed + report.ran, trials_path));
  report.wall_s = Seconds(Clock::now() - t_start);
  return report;
}

}  // namespace hrisim
