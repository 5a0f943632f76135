#include "results/trials_csv.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include <fmt/core.h>

#include "common/config_error.h"
#include "common/json.h"
#include "results/crowd_columns.h"

// GCC 12 warns -Wrestrict inside std::string's operator+ (the inlined char_traits::copy of
// `"," + field`), a known false positive of that compiler (GCC bug 105651); CI builds with
// -Werror, so it is silenced here, the one file where it fires.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

namespace hrisim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MetricValue Num(std::string name, double v) { return {std::move(name), v, "", false}; }
MetricValue Text(std::string name, std::string t) { return {std::move(name), kNaN, std::move(t), true}; }

// Who stood at the end of a deadlock or a timeout (docs/metrics.md#freezing): names joined by
// '+' ("none" when nobody stood), empty for other outcomes. With a crowd, whose people have no
// columns of their own, the people are a count.
std::string StandingAtEnd(const Scenario& s, const TrialResult& r, bool crowd) {
  if (!r.finished || (r.outcome != TrialOutcome::kDeadlock && r.outcome != TrialOutcome::kTimeout)) return "";
  std::string out;
  int people = 0;
  for (const std::string& name : r.standing_at_end) {
    const bool person = std::any_of(s.agents.begin(), s.agents.end(), [&](const AgentConfig& a) {
      return a.name == name && a.kind == AgentKind::kHuman;
    });
    if (crowd && person) {
      ++people;
      continue;
    }
    out += (out.empty() ? "" : "+") + name;
  }
  if (people > 0) out += fmt::format("{}{}_people", out.empty() ? "" : "+", people);
  return out.empty() ? "none" : out;
}

}  // namespace

std::vector<MetricValue> FlattenMetrics(const Scenario& s, const TrialResult& r) {
  std::vector<MetricValue> out;
  out.push_back(Num("sim_time_s", r.sim_time_s));
  const std::size_t n = s.agents.size();
  const bool crowd = UsesCrowdColumns(s);
  // The names of the controllers' own metrics come from fresh agents, so that a trial that
  // errored before producing any result still gets every column.
  std::vector<AgentMetrics> fresh_metrics(n);
  if (r.agents.size() != n) {
    const auto fresh = BuildAgents(s);
    for (std::size_t i = 0; i < n; ++i) fresh[i]->AppendMetrics(&fresh_metrics[i]);
  }
  // With a crowd, people get no columns of their own and robots no per-person pair columns:
  // aggregates instead (results/crowd_columns.h).
  auto pair_column = [&](std::size_t j) { return !crowd || s.agents[j].kind != AgentKind::kHuman; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = s.agents[i].name;
    const bool have = i < r.agents.size();
    if (crowd && s.agents[i].kind == AgentKind::kHuman) continue;
    const AgentResult a = have ? r.agents[i] : AgentResult{};
    const MotionSummary& m = a.motion;
    auto num = [&](const std::string& metric, double v) { out.push_back(Num(name + "." + metric, have ? v : kNaN)); };
    out.push_back(Text(name + ".outcome", have ? std::string(AgentOutcomeName(a.outcome)) : ""));
    num("time_to_goal_s", a.time_to_goal_s);
    num("path_length_m", a.path_length_m);
    num("stopped_time_s", a.stopped_time_s);
    num("collisions", a.collisions);
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && pair_column(j))
        num(fmt::format("min_distance_{}_m", s.agents[j].name), have ? a.min_distance_m[j] : kNaN);
    num("total_rotation_rad", m.total_rotation_rad);
    num("heading_reversals", m.heading_reversals);
    num("alpha_mean_deg", m.alpha_mean_deg);
    num("alpha_min_deg", m.alpha_min_deg);
    num("alpha_max_deg", m.alpha_max_deg);
    num("max_lateral_deviation_m", m.max_lateral_deviation_m);
    num("time_intimate_s", m.proximity.time_intimate_s);
    num("time_personal_s", m.proximity.time_personal_s);
    num("time_social_s", m.proximity.time_social_s);
    num("brake_phases", m.brake_phases);
    num("wait_phases", m.wait_phases);
    num("restart_phases", m.restart_phases);
    num("reaccelerations", m.reaccelerations);
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && pair_column(j))
        num(fmt::format("passed_first_{}", s.agents[j].name), have ? m.passed_first[j] : kNaN);
    // The standard set (docs/metrics.md).
    num("success", a.success);
    num("collision", a.collision);
    num("radius_overlaps", a.radius_overlaps);
    num("shortest_path_m", a.shortest_path_m);
    num("path_efficiency", a.path_efficiency);
    num("spl", a.spl);
    num("path_irregularity_rad", a.path_irregularity_rad);
    num("speed_mean_mps", m.speed_mean_mps);
    num("speed_max_mps", m.speed_max_mps);
    num("accel_mean_mps2", m.accel_mean_mps2);
    num("accel_max_mps2", m.accel_max_mps2);
    num("jerk_mean_mps3", m.jerk_mean_mps3);
    num("jerk_max_mps3", m.jerk_max_mps3);
    num("failure_to_progress", m.failure_to_progress);
    if (s.agents[i].kind == AgentKind::kRobot) {
      num("freezing_s", a.freezing_s);  // the freezing robot (docs/metrics.md#freezing)
      num("frozen_at_end", a.frozen_at_end);
      const ProximityStats& p = m.proximity;
      const double observed = p.observed_s > 0 ? p.observed_s : kNaN;
      num("min_distance_to_humans_m", a.min_distance_to_humans_m);
      num("mean_distance_to_closest_human_m", p.mean_closest_m());
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && s.agents[j].kind == AgentKind::kHuman && pair_column(j))
          num(fmt::format("mean_distance_{}_m", s.agents[j].name), have ? m.mean_distance_m[j] : kNaN);
      num("share_intimate", p.time_intimate_s / observed);
      num("share_personal", p.time_personal_s / observed);
      num("share_social", p.time_social_s / observed);
      num("space_compliance", p.time_space_violation_s / observed);
      num("robot_on_person_personal_violations", p.robot_on_person_personal);
      num("person_on_robot_personal_violations", p.person_on_robot_personal);
      num("robot_on_person_intimate_violations", p.robot_on_person_intimate);
      num("person_on_robot_intimate_violations", p.person_on_robot_intimate);
      num("min_time_to_collision_s", p.min_ttc_s);
    }
    if (s.counterfactual && !s.Removed(name)) {
      num("cf_extra_time_to_goal_s", a.cf_extra_time_to_goal_s);
      num("cf_extra_path_length_m", a.cf_extra_path_length_m);
      num("cf_extra_rotation_rad", a.cf_extra_rotation_rad);
      num("cf_min_speed_drop_mps", a.cf_min_speed_drop_mps);
    }
    for (const auto& [metric, value] : have ? a.extra : fresh_metrics[i].values) num(metric, value);
    for (const auto& [metric, text] : have ? a.extra_text : fresh_metrics[i].text)
      out.push_back(Text(name + "." + metric, have ? text : ""));
  }
  if (crowd) AppendCrowdColumns(s, r, r.agents.size() == n, &out);
  // Last, so the columns before it keep their places (docs/metrics.md#freezing).
  out.push_back(Text("standing_at_end", StandingAtEnd(s, r, crowd)));
  return out;
}

std::string FormatCsvField(const std::string& text) {
  const std::string s = ValidUtf8(text);  // a planner's message may hold any bytes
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

std::vector<std::string> MetricColumns(const Scenario& s) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const MetricValue& m : FlattenMetrics(s, TrialResult{})) {
    // An agent's name inside another's column (min_distance_<name>_m) must not repeat a column.
    if (!seen.insert(m.name).second)
      throw ConfigError(fmt::format(
          "{}: two trials.csv columns would be named '{}'; rename the agent whose name makes it", s.file, m.name));
    out.push_back(m.name);
  }
  return out;
}

std::vector<std::string> MetricColumns(const std::vector<const Scenario*>& scenarios) {
  std::vector<std::string> out;
  std::unordered_set<std::string> have;
  for (const Scenario* s : scenarios) {
    auto at = out.begin();  // after the previous name of this scenario
    for (const std::string& name : MetricColumns(*s)) {
      if (have.insert(name).second) {
        at = out.insert(at, name) + 1;
      } else {
        at = std::find(out.begin(), out.end(), name) + 1;
      }
    }
  }
  return out;
}

std::string TrialsCsvHeader(const std::vector<std::string>& metric_columns,
                            const std::vector<std::string>& parameter_names) {
  std::string out = "trial_id,scenario,variant";
  for (const std::string& p : parameter_names) out += "," + FormatCsvField(p);
  out += ",seed,outcome";
  for (const std::string& m : metric_columns) {
    out += ',';  // (`"," + m` trips GCC 12's -Wrestrict false positive)
    out += m;
  }
  return out + ",message\n";
}

std::string TrialsCsvHeader(const Scenario& s, const std::vector<std::string>& parameter_names) {
  return TrialsCsvHeader(MetricColumns(s), parameter_names);
}

namespace {

std::string RowStart(const TrialRow& row) {
  const TrialResult& r = row.result;
  std::string out =
      fmt::format("{},{},{}", FormatCsvField(row.trial_id), FormatCsvField(r.scenario), FormatCsvField(row.variant));
  for (const auto& p : row.parameters) {
    out += ',';
    out += FormatCsvField(p.second);
  }
  return out + fmt::format(",{},{}", r.seed, r.finished ? TrialOutcomeName(r.outcome) : "running");
}

}  // namespace

std::string TrialsCsvLine(const Scenario& s, const TrialRow& row) {
  std::string out = RowStart(row);
  for (const MetricValue& m : FlattenMetrics(s, row.result)) {
    out += ',';
    out += FormatMetricValue(m);
  }
  return out + "," + FormatCsvField(row.result.message) + "\n";
}

std::string TrialsCsvLine(const Scenario& s, const TrialRow& row, const std::vector<std::string>& metric_columns) {
  std::unordered_map<std::string, std::string> values;
  for (const MetricValue& m : FlattenMetrics(s, row.result)) values.emplace(m.name, FormatMetricValue(m));
  std::string out = RowStart(row);
  for (const std::string& name : metric_columns) {
    const auto it = values.find(name);
    out += ',';
    if (it != values.end()) out += it->second;
  }
  return out + "," + FormatCsvField(row.result.message) + "\n";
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
