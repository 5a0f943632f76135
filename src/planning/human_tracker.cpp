#include "planning/human_tracker.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hrisim {

HumanTracker::HumanTracker(HumanTrackerConfig config) : config_(config) {
  if (config_.max_samples < 2) {
    throw std::invalid_argument("HumanTrackerConfig::max_samples must be >= 2, got " +
                                std::to_string(config_.max_samples));
  }
  ring_.resize(config_.max_samples);
}

void HumanTracker::Reset() {
  head_ = 0;
  count_ = 0;
}

void HumanTracker::Observe(double t_s, Vec2 position_m, double yaw_rad) {
  if (count_ > 0 && t_s < At(count_ - 1).t_s) Reset();
  const int cap = static_cast<int>(ring_.size());
  if (count_ == cap) {  // full: overwrite the oldest
    ring_[head_] = {t_s, position_m, yaw_rad};
    head_ = (head_ + 1) % cap;
  } else {
    ring_[(head_ + count_) % cap] = {t_s, position_m, yaw_rad};
    ++count_;
  }
  // Drop what fell out of the window, keeping the newest sample whatever its age.
  while (count_ > 1 && At(0).t_s < t_s - config_.window_s) {
    head_ = (head_ + 1) % cap;
    --count_;
  }
}

HumanEstimate HumanTracker::Estimate() const {
  HumanEstimate e;
  e.radius_m = config_.radius_m;
  if (count_ == 0) return e;
  const Sample& last = At(count_ - 1);
  e.position_m = last.p_m;
  e.yaw_rad = last.yaw_rad;
  if (count_ < 2) return e;
  // Least squares p(t) = a + v (t − t̄): v = Σ (t − t̄)(p − p̄) / Σ (t − t̄)². Centring on t̄ keeps
  // the sums well conditioned with simulation times of hours.
  double t_mean = 0.0;
  Vec2 p_mean = Vec2::Zero();
  for (int k = 0; k < count_; ++k) {
    t_mean += At(k).t_s;
    p_mean += At(k).p_m;
  }
  t_mean /= count_;
  p_mean /= count_;
  double stt = 0.0;
  Vec2 stp = Vec2::Zero();
  for (int k = 0; k < count_; ++k) {
    const double dt = At(k).t_s - t_mean;
    stt += dt * dt;
    stp += dt * (At(k).p_m - p_mean);
  }
  if (stt <= 1e-12) return e;  // all samples at one instant
  const Vec2 v = stp / stt;
  if (v.norm() >= config_.min_speed_mps) e.velocity_mps = v;
  return e;
}

}  // namespace hrisim
