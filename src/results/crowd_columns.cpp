#include "results/crowd_columns.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hrisim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool IsHuman(const Scenario& s, std::size_t i) { return s.agents[i].kind == AgentKind::kHuman; }

double ExtraOf(const AgentResult& a, const std::string& name) {
  for (const auto& [k, v] : a.extra)
    if (k == name) return v;
  return kNaN;
}

// Replayed people (behaviour replay) report whether and how long they were handed to a reactive
// model (docs/recordings.md#reacting); only scenarios with them get those columns, so every
// other trials.csv keeps its layout.
bool HasReplayedPeople(const Scenario& s) {
  for (const AgentConfig& a : s.agents)
    if (a.kind == AgentKind::kHuman && a.node.Has("behaviour") && a.node["behaviour"].IsMap() &&
        a.node["behaviour"].GetString("type", "") == "replay")
      return true;
  return false;
}

}  // namespace

bool UsesCrowdColumns(const Scenario& s) {
  std::size_t humans = 0;
  for (std::size_t i = 0; i < s.agents.size(); ++i) humans += IsHuman(s, i);
  return humans > kPairColumnsMaxHumans;
}

void AppendCrowdColumns(const Scenario& s, const TrialResult& r, bool have, std::vector<MetricValue>* out) {
  auto num = [&](const std::string& metric, double v) {
    out->push_back({"crowd." + metric, have ? v : kNaN, "", false});
  };
  int people = 0;
  double legs = 0, extra = 0, speed_sum = 0, collisions = 0;
  int speeds = 0;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    if (!IsHuman(s, i)) continue;
    ++people;
    if (!have) continue;
    const AgentResult& a = r.agents[i];
    const double l = ExtraOf(a, "legs"), e = ExtraOf(a, "mean_extra_time_s"), v = ExtraOf(a, "mean_walking_speed_mps");
    const double c = ExtraOf(a, "person_collisions");
    if (!std::isnan(l)) legs += l;
    if (!std::isnan(l) && !std::isnan(e)) extra += l * e;
    if (!std::isnan(v)) speed_sum += v, ++speeds;
    if (!std::isnan(c)) collisions += c;
  }
  out->push_back({"crowd.people", static_cast<double>(people), "", false});
  num("legs", legs);
  num("mean_speed_mps", speeds > 0 ? speed_sum / speeds : kNaN);
  num("mean_extra_time_s", legs > 0 ? extra / legs : kNaN);
  num("collisions", 0.5 * collisions);  // each contact counted by both people
  if (!HasReplayedPeople(s)) return;
  double reacted = 0, reacted_s = 0;
  for (std::size_t i = 0; have && i < s.agents.size(); ++i) {
    if (!IsHuman(s, i)) continue;
    const double k = ExtraOf(r.agents[i], "reacted"), d = ExtraOf(r.agents[i], "reacted_s");
    if (!std::isnan(k)) reacted += k;
    if (!std::isnan(d)) reacted_s += d;
  }
  num("reacted", reacted);      // people handed to their reactive model
  num("reacted_s", reacted_s);  // their time as reactive walkers, summed
}

}  // namespace hrisim
