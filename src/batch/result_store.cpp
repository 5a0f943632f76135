#include "batch/result_store.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <unordered_map>

#include <fmt/core.h>

#include "common/config_error.h"
#include "common/io.h"
#include "results/csv_table.h"
#include "results/summary.h"
#include "results/trials_csv.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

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

// The earlier run's manifest, refused when it is not this run (another configuration or shard).
Manifest ReadResumedManifest(const Sweep& sweep, const RunnerOptions& o, const std::string& manifest_path) {
  std::error_code ec;
  if (!fs::exists(manifest_path, ec))
    throw ConfigError(fmt::format("--resume: {} not found; there is no run to resume in {}", manifest_path, o.out_dir));
  const Manifest old = ReadManifest(manifest_path);
  if (old.configuration_hash != sweep.configuration_hash)
    throw ConfigError(fmt::format(
        "--resume: configuration hash {} of this run differs from {} in {}: the scenario, its overrides or the "
        "number of trials changed; run into a new --out instead",
        sweep.configuration_hash, old.configuration_hash, manifest_path));
  if (old.shard != o.shard.Text())
    throw ConfigError(
        fmt::format("--resume: {} was shard {}, this run is shard {}", manifest_path, old.shard, o.shard.Text()));
  return old;
}

}  // namespace

ResultStore::ResultStore(const Sweep& sweep, const RunnerOptions& o, const std::vector<TrialSpec>& shard)
    : sweep_(sweep),
      out_dir_(o.out_dir),
      trials_path_(o.out_dir + "/trials.csv"),
      manifest_path_(o.out_dir + "/manifest.yaml"),
      header_(TrialsCsvHeader(sweep.metric_columns, sweep.parameter_names)),
      size_(shard.size()),
      manifest_(MakeManifest(sweep)),
      lines_(shard.size()),
      have_(shard.size(), 0),
      outcome_(shard.size()) {
  CheckOutputDirectory(o, trials_path_);
  if (o.resume) {
    const Manifest old = ReadResumedManifest(sweep, o, manifest_path_);
    std::error_code ec;
    if (fs::exists(trials_path_, ec)) {
      const CsvTable table = ParseCsv(ReadFile(trials_path_, "trials.csv"), trials_path_);
      if (table.header != ParseCsv(header_, "header").header)
        throw ConfigError(fmt::format("--resume: {} has other columns than this run writes", trials_path_));
      const std::size_t outcome_col = TrialsCsvLayout{sweep.parameter_names.size()}.outcome();
      std::unordered_map<std::string, std::size_t> position;
      for (std::size_t k = 0; k < shard.size(); ++k) position.emplace(shard[k].id, k);
      for (const CsvRecord& r : table.rows) {
        auto it = position.find(r.fields[TrialsCsvLayout::kTrialId]);
        if (it == position.end() || have_[it->second]) continue;
        have_[it->second] = 1;
        lines_[it->second] = r.text;
        outcome_[it->second] = r.fields[outcome_col];
        ++resumed_;
      }
    }
    manifest_.start_utc = old.start_utc;
  } else {
    manifest_.start_utc = UtcNow();
  }
  manifest_.shard = o.shard.Text();
  manifest_.trials_total = size_;
  manifest_.trials_resumed = resumed_;
  saved_ = resumed_;
}

std::vector<std::size_t> ResultStore::Missing() const {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < size_; ++k)
    if (!have_[k]) out.push_back(k);
  return out;
}

void ResultStore::Begin(int jobs) {
  manifest_.jobs = jobs;
  WriteManifest(false);
  WriteFileAtomic(trials_path_, FileContent());
}

void ResultStore::Record(std::size_t k, TrialRecord r, const std::string& trial_id) {
  std::lock_guard<std::mutex> lock(mu_);
  lines_[k] = std::move(r.line);
  have_[k] = 1;
  outcome_[k] = r.outcome;
  ++counts_.done;
  counts_.failures += r.outcome == TrialOutcomeName(TrialOutcome::kError);
  trial_wall_s_ += r.trial_wall_s;
  counterfactual_wall_s_ += r.counterfactual_wall_s;
  sim_s_ += r.sim_s;
  if (!r.observer_error.empty() && observer_failures_++ == 0)
    std::fprintf(stderr, "warning: trial %s: %s\n", trial_id.c_str(), r.observer_error.c_str());
}

TrialCounts ResultStore::Counts() const {
  std::lock_guard<std::mutex> lock(mu_);
  return counts_;
}

bool ResultStore::FlushIfDue(const FlushPolicy& policy, FlushState* state) {
  std::unique_lock<std::mutex> lock(mu_);
  const std::size_t done = counts_.done;
  const auto since = std::chrono::steady_clock::now() - state->last_write;
  const bool due =
      write_error_.empty() && done != state->done &&
      (done - state->done >= policy.every_rows || std::chrono::duration<double>(since).count() >= policy.period_s);
  if (!due) return true;
  const std::string content = FileContent();
  const std::size_t rows = resumed_ + done;
  state->done = done;
  lock.unlock();
  const bool ok = Save(content, rows);
  state->last_write = std::chrono::steady_clock::now();
  return ok;
}

std::string ResultStore::SaveAll() {
  std::string content;
  std::size_t rows = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    content = FileContent();
    rows = resumed_ + counts_.done;
  }
  Save(content, rows);
  return content;
}

void ResultStore::Tally(RunnerReport* report) const {
  std::lock_guard<std::mutex> lock(mu_);
  report->ran = counts_.done;
  report->complete = std::all_of(have_.begin(), have_.end(), [](char h) { return h != 0; });
  for (std::size_t k = 0; k < size_; ++k)
    if (have_[k]) ++report->outcomes[outcome_[k]];
  const std::string error(TrialOutcomeName(TrialOutcome::kError));
  report->errors = report->outcomes.count(error) ? report->outcomes[error] : 0;
  report->trial_wall_s = trial_wall_s_;
  report->counterfactual_wall_s = counterfactual_wall_s_;
  report->sim_s = sim_s_;
  report->observer_failures = observer_failures_;
}

void ResultStore::WriteSummaryAndManifest(const std::string& content, std::size_t trials_run, bool complete) {
  WriteFileAtomic(out_dir_ + "/summary.csv",
                  FormatSummaryCsv(ParseCsv(content, trials_path_), sweep_.parameter_names.size()));
  manifest_.trials_run = trials_run;
  WriteManifest(complete);
}

std::string ResultStore::FileContent() const {
  std::string out = header_;
  for (std::size_t k = 0; k < size_; ++k)
    if (have_[k]) out += lines_[k];
  return out;
}

void ResultStore::WriteManifest(bool complete) {
  manifest_.complete = complete;
  manifest_.end_utc = complete ? UtcNow() : "";
  std::size_t errors = 0;
  for (std::size_t k = 0; k < size_; ++k) errors += have_[k] && outcome_[k] == TrialOutcomeName(TrialOutcome::kError);
  manifest_.errors = errors;
  WriteFileAtomic(manifest_path_, FormatManifest(manifest_));
}

bool ResultStore::Save(const std::string& content, std::size_t rows) {
  try {
    WriteFileAtomic(trials_path_, content);
    saved_ = rows;
    return true;
  } catch (const std::exception& e) {
    if (write_error_.empty()) write_error_ = e.what();
    return false;
  }
}

}  // namespace hrisim
