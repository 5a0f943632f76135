#include "cli/overlays.h"

#include <algorithm>

namespace hrisim {

std::vector<Polyline2> TrialOverlays(const Scenario& s, const TrialResult& r) {
  std::vector<Polyline2> lines;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const bool human = s.agents[i].kind == AgentKind::kHuman;
    Polyline2 trajectory;
    const float rgba[4] = {human ? 0.1f : 0.9f, human ? 0.3f : 0.2f, human ? 0.9f : 0.1f, 1.0f};
    std::copy(rgba, rgba + 4, trajectory.rgba);
    for (const TrajectorySample& t : r.trajectory) trajectory.points_m.push_back(t.poses[i].position());
    lines.push_back(std::move(trajectory));
    if (i < r.final_plans.size() && r.final_plans[i].size() >= 2) {
      Polyline2 plan;
      const float yellow[4] = {0.95f, 0.8f, 0.1f, 1.0f};
      std::copy(yellow, yellow + 4, plan.rgba);
      plan.points_m = r.final_plans[i];
      lines.push_back(std::move(plan));
    }
  }
  return lines;
}

}  // namespace hrisim
