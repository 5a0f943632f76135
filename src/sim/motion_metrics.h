// Per-agent motion metrics (docs/metrics.md) sampled at a fixed period during a trial: rotation and
// heading reversals, α(t) while near a human, lateral deviation, Hall zones, the velocity
// profile's brake/wait/restart phases (Fig 3.26), passing order in crossings, and the field's
// standard set (Francis et al. 2023, Table 1): speed, acceleration and jerk by finite
// differences, proximity to humans, personal-space intrusions both ways, time to collision,
// failure to progress.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "common/types.h"

namespace hrisim {

struct MotionMetricsConfig {
  double sample_period_s = 0.1;
  double near_human_m = 3.0;              // α statistics while within this of a human (issue 4)
  double reversal_min_rate_radps = 0.15;  // yaw rates below this are "not turning"
  double stop_speed_mps = 0.02;           // v_stop (Fig 3.26)
  // Per sample: smaller speed changes are not braking or re-accelerating (0.2 m/s² at 0.1 s);
  // the projection mode's speed steps of max/20 stay below it.
  double speed_change_mps = 0.02;
  double intimate_m = 0.45;  // Hall's zones (§2.3.1.1, Table 2.1)
  double personal_m = 1.2;
  double social_m = 3.6;
  double space_compliance_m = 0.5;  // Francis et al. 2023: share of time closer than 0.5 m to a human
  // Failure to progress: an agent with an open goal that stays within progress_m of where it
  // last made progress for progress_window_s (docs/metrics.md#progress).
  double progress_m = 0.05;
  double progress_window_s = 5.0;
  // The minimum walking speed leaves out the start until the agent first cruises and the last
  // metres to its goal, where a walker slows down whatever the robot does.
  double walking_speed_goal_margin_m = 1.0;
};

// Proximity of one agent (the subject, a robot) to the humans around it, sample by sample
// (docs/metrics.md#proximity). One accumulator, so per-robot columns and aggregates over a
// crowd are computed by the same code: ObserveHuman for every human at a sample, then EndSample.
struct ProximityStats {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double observed_s = 0.0;     // sampled time with at least one human present
  double closest_sum_m = 0.0;  // Σ distance to the closest human over samples
  int samples = 0;
  double time_intimate_s = 0.0, time_personal_s = 0.0, time_social_s = 0.0;  // exclusive bands
  double time_space_violation_s = 0.0;                             // closest human nearer than space_compliance_m
  int robot_on_person_personal = 0, person_on_robot_personal = 0;  // entries into the personal zone
  int robot_on_person_intimate = 0, person_on_robot_intimate = 0;  // entries into the intimate zone
  double min_ttc_s = kNaN;  // constant-velocity time to collision of the two discs
  double mean_closest_m() const { return samples > 0 ? closest_sum_m / samples : kNaN; }
};

// One subject–human pair at one sample: positions now and one sample period ago, velocities by
// finite difference, radii. Pure, so tests and aggregates can use it directly.
struct PairSample {
  Vec2 subject_prev, subject_now, human_prev, human_now;
  double subject_radius_m = 0.0, human_radius_m = 0.0;
  double dt_s = 0.1;
};
// Constant-velocity time until the two discs touch (0 when they overlap); NaN when they never do.
double TimeToCollision(Vec2 relative_position_m, Vec2 relative_velocity_mps, double radii_sum_m);
// Entry of the pair into a zone of radius zone_m between the two samples: +1 the subject's own
// motion closed more of the gap (it entered the human's zone; ties count against the subject),
// -1 the human's did, 0 no entry.
int ZoneEntry(const PairSample& s, double zone_m);

class ProximityAccumulator {
 public:
  explicit ProximityAccumulator(const MotionMetricsConfig& c) : config_(c) {}
  void BeginSample() { closest_m_ = std::numeric_limits<double>::infinity(); }
  // Returns the pair's distance now.
  double ObserveHuman(const PairSample& s, ProximityStats* stats);
  void EndSample(double dt_s, ProximityStats* stats) const;

 private:
  MotionMetricsConfig config_;
  double closest_m_ = std::numeric_limits<double>::infinity();
};

struct AgentMotion {  // what the sampler needs about one agent at one sample
  Pose2 pose;
  bool is_human = false;
  bool goal_open = false;  // has a goal it has not reached yet
  bool has_goal = false;   // has a goal at all (an agent without one is active the whole trial)
  double radius_m = 0.25;
};

struct MotionSummary {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double total_rotation_rad = 0.0;
  int heading_reversals = 0;
  double alpha_mean_deg = kNaN, alpha_min_deg = kNaN, alpha_max_deg = kNaN;
  double max_lateral_deviation_m = 0.0;  // from the straight line start → last goal
  int brake_phases = 0, wait_phases = 0, restart_phases = 0;
  int reaccelerations = 0;  // speed rising while braking or waiting
  // Robots: how often a person entered the personal zone (< personal_m), counted per person
  // and onset (the crowd columns, docs/crowds.md#columns).
  std::vector<double> passed_first;  // per agent: 1 crossed the paths' crossing point first, 0 second, NaN n/a
  // Motion quality while active (goal open; the whole trial without a goal), by finite
  // differences of the sampled positions: v_k = (p_k − p_{k−1})/Δt, a_k = (v_k − v_{k−1})/Δt,
  // j_k = (a_k − a_{k−1})/Δt, magnitudes of the vectors.
  double active_s = 0.0;
  double speed_mean_mps = kNaN, speed_max_mps = kNaN;
  double accel_mean_mps2 = kNaN, accel_max_mps2 = kNaN;
  double jerk_mean_mps3 = kNaN, jerk_max_mps3 = kNaN;
  // Lowest sampled speed while the goal is open, from the first sample it moved on (NaN: never
  // moved): the counterfactual's "drop in minimum walking speed".
  double min_walking_speed_mps = kNaN;
  int failure_to_progress = 0;  // episodes (docs/metrics.md#progress)
  // Robots: proximity to the humans (NaN/0 for humans), over the whole trial.
  ProximityStats proximity;
  std::vector<double> mean_distance_m;  // per agent: mean over samples (NaN for self and non-humans)
};

class MotionMetrics {
 public:
  // starts and final goals per agent (no goal: NaN goal), used for lateral deviation and crossings.
  MotionMetrics(MotionMetricsConfig config, std::vector<Vec2> starts, std::vector<Vec2> goals);
  void Sample(double t_s, const std::vector<AgentMotion>& agents);
  std::vector<MotionSummary> Summaries() const;
  // Agent i is in a failure-to-progress episode now: its goal open, it has stayed within
  // progress_m for progress_window_s (docs/metrics.md#progress).
  bool Stalled(std::size_t i) const { return tracks_[i].progress_open && tracks_[i].progress_failed; }
  double period_s() const { return config_.sample_period_s; }

 private:
  enum class Phase { kStart, kCruise, kBrake, kWait };
  struct Track {
    bool have_prev = false;
    Pose2 prev;
    double prev_speed = 0.0;
    int last_turn_sign = 0;
    Vec2 prev_velocity = Vec2::Zero(), prev_accel = Vec2::Zero();
    int velocity_samples = 0;  // consecutive samples with a velocity (2 give an acceleration, 3 a jerk)
    double speed_sum = 0.0, accel_sum = 0.0, jerk_sum = 0.0;
    int speed_n = 0, accel_n = 0, jerk_n = 0;
    bool cruised = false;
    Vec2 progress_anchor = Vec2::Zero();
    double progress_anchor_t = 0.0;
    bool progress_open = false, progress_failed = false;
    std::vector<double> distance_sum_m;  // per other agent
    int distance_n = 0;
    double alpha_sum = 0.0;
    int alpha_n = 0;
    Phase phase = Phase::kStart;
    std::vector<double> crossed_at_s;  // per other agent: time this agent passed their crossing point
    MotionSummary out;
  };
  MotionMetricsConfig config_;
  std::vector<Vec2> starts_, goals_;
  std::vector<std::vector<double>> crossing_s_;  // [i][j]: arc parameter of the crossing on i's line, NaN none
  std::vector<Track> tracks_;
  std::vector<double> speeds_;  // this sample's, kept to avoid allocating per sample
  std::vector<Vec2> velocities_;
};

}  // namespace hrisim
