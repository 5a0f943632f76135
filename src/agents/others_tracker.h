// What a planning robot knows of the other agents: their perceived positions (with optional
// Gaussian perception noise, docs/models.md#dithering) fed to one HumanTracker each (linear fit, §4.2;
// docs/models.md#human-tracking). Every other agent is a "human" to the planner, as in the thesis (E2's and E3's robots
// stand in for people). Shared by the hanp and task controllers.
#pragma once

#include <vector>

#include "agents/agent.h"
#include "planning/human_tracker.h"

namespace hrisim {

// The world index of `others`' element `k` (every agent but `self`, in the world's order); −1 for −1.
inline int OtherAgentIndex(int k, int self) { return k < 0 ? -1 : (k < self ? k : k + 1); }

class OthersTracker {
 public:
  OthersTracker(HumanTrackerConfig config, double perception_noise_m) : config_(config), noise_m_(perception_noise_m) {}
  void Reset() {
    trackers_.clear();
    others_.clear();
  }
  // The estimates of every agent but `self`, in the world's order.
  const std::vector<HumanEstimate>& Observe(const Perception& p, int self, Rng& rng);
  const std::vector<HumanEstimate>& others() const { return others_; }

 private:
  HumanTrackerConfig config_;
  double noise_m_;
  std::vector<HumanTracker> trackers_;
  std::vector<HumanEstimate> others_;
};

}  // namespace hrisim
