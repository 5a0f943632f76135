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
}

}  // namespace hrisim
