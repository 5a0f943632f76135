#include "experiments/trials_csv.h"

#include <cmath>

#include <fmt/core.h>

namespace hrisim {
namespace {

std::string Num(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.6g}", v);
}

// RFC 4180 quoting for free-text fields.
std::string Quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string FormatTrialsCsv(const std::vector<std::string>& agents, const std::vector<TrialRow>& rows) {
  std::string out = "trial_id,scenario,variant,seed,outcome,sim_time_s";
  for (const std::string& a : agents) {
    out += fmt::format(",{0}.outcome,{0}.time_to_goal_s,{0}.path_length_m,{0}.stopped_time_s,{0}.collisions", a);
    for (const std::string& b : agents)
      if (b != a) out += fmt::format(",{}.min_distance_{}_m", a, b);
  }
  out += ",message\n";
  for (const TrialRow& row : rows) {
    const TrialResult& r = row.result;
    out += fmt::format("{},{},{},{},{},{}", Quote(row.trial_id), Quote(r.scenario), Quote(row.variant), r.seed,
                       r.outcome, Num(r.sim_time_s));
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (i >= r.agents.size()) {  // an errored trial has no per-agent results
        out += ",,,,,";
        for (std::size_t j = 1; j < agents.size(); ++j) out += ",";
        continue;
      }
      const AgentResult& a = r.agents[i];
      out += fmt::format(",{},{},{},{},{}", a.outcome, Num(a.time_to_goal_s), Num(a.path_length_m),
                         Num(a.stopped_time_s), a.collisions);
      for (std::size_t j = 0; j < agents.size(); ++j)
        if (j != i) out += "," + Num(a.min_distance_m[j]);
    }
    out += "," + Quote(r.message) + "\n";
  }
  return out;
}

}  // namespace hrisim
