#include "batch/merge.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <fmt/core.h>

#include "common/config_error.h"
#include "common/io.h"
#include "results/csv_table.h"
#include "batch/manifest.h"
#include "results/summary.h"
#include "results/trials_csv.h"

namespace hrisim {
namespace {}  // namespace

MergeReport MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::error_code ec;
  if (std::filesystem::exists(out_dir, ec) && !std::filesystem::is_directory(out_dir, ec))
    throw ConfigError(fmt::format("--out: {} exists and is not a directory", out_dir));
  if (dirs.empty()) throw ConfigError("merge: no run directories given");
  MergeReport report;
  std::vector<Manifest> manifests;
  for (const std::string& d : dirs) {
    manifests.push_back(ReadManifest(d + "/manifest.yaml"));
    const Manifest& m = manifests.back();
    if (m.configuration_hash != manifests.front().configuration_hash)
      throw ConfigError(
          fmt::format("merge: {} has configuration hash {}, {} has {}: they are not shards of the same sweep",
                      dirs.front(), manifests.front().configuration_hash, d, m.configuration_hash));
    if (!m.complete)
      throw ConfigError(
          fmt::format("merge: {} (shard {}) is incomplete; finish it with `hrisim run ... --shard {} --resume`", d,
                      m.shard, m.shard));
    if (m.git_revision != manifests.front().git_revision || m.hrisim_version != manifests.front().hrisim_version)
      report.warnings.push_back(fmt::format("{} was run by hrisim {} ({}), {} by hrisim {} ({})", dirs.front(),
                                            manifests.front().hrisim_version, manifests.front().git_revision, d,
                                            m.hrisim_version, m.git_revision));
  }
  const Manifest& first = manifests.front();

  // The deterministic order: configuration by configuration, repetition by repetition.
  std::unordered_map<std::string, std::size_t> order;
  std::vector<std::string> ids;
  for (const ManifestConfiguration& c : first.configurations)
    for (int r = 0; r < first.trials; ++r) {
      ids.push_back(fmt::format("{}/{}/{}", c.variant, c.point, r));
      order.emplace(ids.back(), ids.size() - 1);
    }
  std::vector<std::string> rows(order.size());
  std::vector<std::string> source(order.size());
  std::vector<char> outcome_error(order.size(), 0);
  std::vector<std::string> header;
  std::string header_text;
  const std::size_t outcome_col = TrialsCsvLayout{first.parameter_names.size()}.outcome();
  const std::size_t id_col = TrialsCsvLayout::kTrialId;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const std::string path = dirs[i] + "/trials.csv";
    const std::string text = ReadFile(path, "trials.csv");
    const CsvTable table = ParseCsv(text, path);
    if (i == 0) {
      header = table.header;
      header_text = text.substr(0, text.find('\n') + 1);
    } else if (table.header != header) {
      throw ConfigError(fmt::format("merge: {} and {} have different columns", dirs.front() + "/trials.csv", path));
    }
    for (const CsvRecord& r : table.rows) {
      auto it = order.find(r.fields[id_col]);
      if (it == order.end())
        throw ConfigError(fmt::format("merge: {}: trial '{}' is not part of the sweep", path, r.fields[id_col]));
      if (!source[it->second].empty())
        throw ConfigError(
            fmt::format("merge: trial '{}' is in both {} and {}", r.fields[id_col], source[it->second], dirs[i]));
      source[it->second] = dirs[i];
      rows[it->second] = r.text;
      outcome_error[it->second] =
          outcome_col < r.fields.size() && r.fields[outcome_col] == TrialOutcomeName(TrialOutcome::kError);
    }
  }
  std::size_t missing = 0;
  std::string first_missing;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (source[k].empty() && missing++ == 0) first_missing = ids[k];
  if (missing > 0)
    throw ConfigError(fmt::format("merge: {} of {} trials are missing (first: {}); is a shard left out?", missing,
                                  order.size(), first_missing));

  std::string content = header_text;
  for (const std::string& r : rows) content += r;
  Manifest merged = first;
  merged.shard = "merged";
  merged.trials_total = rows.size();
  merged.trials_resumed = 0;
  merged.trials_run = 0;
  merged.start_utc = first.start_utc;
  merged.end_utc = first.end_utc;
  std::vector<std::string> hosts;
  for (const Manifest& m : manifests) {
    merged.trials_run += m.trials_resumed + m.trials_run;
    merged.start_utc = std::min(merged.start_utc, m.start_utc);
    merged.end_utc = std::max(merged.end_utc, m.end_utc);
    if (std::find(hosts.begin(), hosts.end(), m.host) == hosts.end()) hosts.push_back(m.host);
  }
  merged.host.clear();
  for (const std::string& h : hosts) merged.host += (merged.host.empty() ? "" : ",") + h;
  merged.merged_from = dirs;
  report.trials = rows.size();
  for (char e : outcome_error) report.errors += e;
  merged.errors = report.errors;
  merged.complete = true;

  MakeDirectories(out_dir);
  WriteFileAtomic(out_dir + "/trials.csv", content);
  WriteFileAtomic(out_dir + "/summary.csv",
                  FormatSummaryCsv(ParseCsv(content, out_dir + "/trials.csv"), first.parameter_names.size()));
  WriteFileAtomic(out_dir + "/manifest.yaml", FormatManifest(merged));
  return report;
}

}  // namespace hrisim
