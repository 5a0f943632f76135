// Human velocity from recent observed positions (§4.2: the thesis used linear interpolation
// over several positions; we fit a least-squares line, which degrades gracefully with noise).
#pragma once

#include <vector>

#include "common/types.h"
#include "planning/human_estimate.h"

namespace hrisim {

struct HumanTrackerConfig {
  double window_s = 1.0;  // fit over the observations of the last window_s seconds
  // Below this fitted speed the human counts as standing (velocity exactly zero), so sensor
  // noise does not invent a heading for ContextCost or the predictive costs. Walkers in the
  // experiments move at ≥ 0.2 m/s.
  double min_speed_mps = 0.05;
  int max_samples = 128;   // ring capacity: at 100 Hz perception this still covers 1.28 s
  double radius_m = 0.25;  // reported in the estimate (docs/models.md#human-body: 0.25–0.3 m)
};

// Keeps a fixed-size ring of observations (no allocation after construction).
class HumanTracker {
 public:
  explicit HumanTracker(HumanTrackerConfig config = {});

  // Observations must come in non-decreasing time; an earlier time restarts the track (a new
  // trial or a jump back in a replay).
  void Observe(double t_s, Vec2 position_m, double yaw_rad);
  void Reset();
  bool empty() const { return count_ == 0; }

  // Latest observed position and yaw; velocity = slope of the least-squares line through the
  // window's positions (zero with fewer than two samples, or below min_speed_mps).
  HumanEstimate Estimate() const;

 private:
  struct Sample {
    double t_s;
    Vec2 p_m;
    double yaw_rad;
  };
  const Sample& At(int k) const { return ring_[(head_ + k) % ring_.size()]; }  // k = 0: oldest

  HumanTrackerConfig config_;
  std::vector<Sample> ring_;
  int head_ = 0;
  int count_ = 0;
};

}  // namespace hrisim
