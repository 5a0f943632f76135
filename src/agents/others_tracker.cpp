#include "agents/others_tracker.h"

namespace hrisim {

const std::vector<HumanEstimate>& OthersTracker::Observe(const Perception& p, int self, Rng& rng) {
  if (trackers_.empty()) {
    HumanTrackerConfig c = config_;
    for (const AgentView& a : p.agents) {
      c.radius_m = a.radius_m;
      trackers_.emplace_back(c);
    }
  }
  others_.clear();
  for (std::size_t i = 0; i < p.agents.size(); ++i) {
    if (static_cast<int>(i) == self) continue;
    Vec2 seen = p.agents[i].pose.position();
    if (noise_m_ > 0) seen += Vec2(rng.Normal(0, noise_m_), rng.Normal(0, noise_m_));
    trackers_[i].Observe(p.t_s, seen, p.agents[i].pose.yaw_rad);
    others_.push_back(trackers_[i].Estimate());
  }
  return others_;
}

}  // namespace hrisim
