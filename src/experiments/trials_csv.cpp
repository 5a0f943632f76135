#include "experiments/trials_csv.h"

#include <cmath>
#include <limits>

#include <fmt/core.h>

namespace hrisim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MetricValue Num(std::string name, double v) { return {std::move(name), v, "", false}; }
MetricValue Text(std::string name, std::string t) { return {std::move(name), kNaN, std::move(t), true}; }

}  // namespace

std::vector<MetricValue> FlattenMetrics(const Scenario& s, const TrialResult& r) {
  std::vector<MetricValue> out;
  out.push_back(Num("sim_time_s", r.sim_time_s));
  const std::size_t n = s.agents.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = s.agents[i].name;
    const bool have = i < r.agents.size();
    const AgentResult a = have ? r.agents[i] : AgentResult{};
    out.push_back(Text(name + ".outcome", have ? a.outcome : ""));
    out.push_back(Num(name + ".time_to_goal_s", have ? a.time_to_goal_s : kNaN));
    out.push_back(Num(name + ".path_length_m", have ? a.path_length_m : kNaN));
    out.push_back(Num(name + ".stopped_time_s", have ? a.stopped_time_s : kNaN));
    out.push_back(Num(name + ".collisions", have ? a.collisions : kNaN));
    for (std::size_t j = 0; j < n; ++j)
      if (j != i)
        out.push_back(Num(fmt::format("{}.min_distance_{}_m", name, s.agents[j].name),
                          have ? a.min_distance_m[j] : kNaN));
  }
  return out;
}

std::string FormatCsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string FormatMetricValue(const MetricValue& v) {
  if (v.is_text) return FormatCsvField(v.text);
  if (std::isnan(v.value)) return "";
  if (std::isinf(v.value)) return v.value > 0 ? "inf" : "-inf";
  return fmt::format("{:.9g}", v.value);
}

std::string TrialsCsvHeader(const Scenario& s, const std::vector<std::string>& parameter_names) {
  std::string out = "trial_id,scenario,variant";
  for (const std::string& p : parameter_names) out += "," + FormatCsvField(p);
  out += ",seed,outcome";
  for (const MetricValue& m : FlattenMetrics(s, TrialResult{})) out += "," + m.name;
  return out + ",message\n";
}

std::string TrialsCsvLine(const Scenario& s, const TrialRow& row) {
  const TrialResult& r = row.result;
  std::string out = fmt::format("{},{},{}", FormatCsvField(row.trial_id), FormatCsvField(r.scenario),
                                FormatCsvField(row.variant));
  for (const auto& p : row.parameters) out += "," + FormatCsvField(p.second);
  out += fmt::format(",{},{}", r.seed, r.outcome);
  for (const MetricValue& m : FlattenMetrics(s, r)) out += "," + FormatMetricValue(m);
  return out + "," + FormatCsvField(r.message) + "\n";
}

std::string FormatTrialsCsv(const Scenario& s, const std::vector<TrialRow>& rows) {
  std::vector<std::string> names;
  if (!rows.empty())
    for (const auto& p : rows.front().parameters) names.push_back(p.first);
  std::string out = TrialsCsvHeader(s, names);
  for (const TrialRow& row : rows) out += TrialsCsvLine(s, row);
  return out;
}

}  // namespace hrisim
