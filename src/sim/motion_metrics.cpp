#include "sim/motion_metrics.h"

#include <algorithm>
#include <cmath>

namespace hrisim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / kPi;

// Parameters (u along a, w along b, both in [0, 1]) where segments a0a1 and b0b1 cross.
bool SegmentsCross(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, double* u) {
  const Vec2 r = a1 - a0, s = b1 - b0;
  const double denom = r.x() * s.y() - r.y() * s.x();
  if (std::abs(denom) < 1e-12) return false;
  const Vec2 q = b0 - a0;
  const double t = (q.x() * s.y() - q.y() * s.x()) / denom;
  const double w = (q.x() * r.y() - q.y() * r.x()) / denom;
  if (t < 0 || t > 1 || w < 0 || w > 1) return false;
  *u = t;
  return true;
}

void Accumulate(double v, double* sum, int* n, double* max) {
  *sum += v;
  ++*n;
  *max = std::isnan(*max) ? v : std::max(*max, v);
}

}  // namespace

double TimeToCollision(Vec2 dp, Vec2 dv, double radii_sum_m) {
  const double c = dp.squaredNorm() - radii_sum_m * radii_sum_m;
  if (c <= 0) return 0.0;
  const double a = dv.squaredNorm(), b = 2.0 * dp.dot(dv);
  if (a < 1e-12 || b >= 0) return kNaN;  // not closing
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return kNaN;  // passes by
  return (-b - std::sqrt(disc)) / (2 * a);
}

int ZoneEntry(const PairSample& s, double zone_m) {
  const double before = (s.subject_prev - s.human_prev).norm();
  const double now = (s.subject_now - s.human_now).norm();
  if (!(before >= zone_m && now < zone_m)) return 0;
  // How much of the gap each one's own motion closed, the other held where it was.
  const double by_subject = before - (s.subject_now - s.human_prev).norm();
  const double by_human = before - (s.subject_prev - s.human_now).norm();
  return by_subject >= by_human ? 1 : -1;
}

double ProximityAccumulator::ObserveHuman(const PairSample& s, ProximityStats* st) {
  const Vec2 dp = s.human_now - s.subject_now;
  const double dist = dp.norm();
  closest_m_ = std::min(closest_m_, dist);
  const Vec2 dv = (s.human_now - s.human_prev - (s.subject_now - s.subject_prev)) / s.dt_s;
  const double ttc = TimeToCollision(dp, dv, s.subject_radius_m + s.human_radius_m);
  if (!std::isnan(ttc)) st->min_ttc_s = std::isnan(st->min_ttc_s) ? ttc : std::min(st->min_ttc_s, ttc);
  if (const int e = ZoneEntry(s, config_.personal_m))
    ++(e > 0 ? st->robot_on_person_personal : st->person_on_robot_personal);
  if (const int e = ZoneEntry(s, config_.intimate_m))
    ++(e > 0 ? st->robot_on_person_intimate : st->person_on_robot_intimate);
  return dist;
}

void ProximityAccumulator::EndSample(double dt_s, ProximityStats* st) const {
  if (std::isinf(closest_m_)) return;  // no human around
  st->observed_s += dt_s;
  st->closest_sum_m += closest_m_;
  ++st->samples;
  if (closest_m_ < config_.intimate_m)
    st->time_intimate_s += dt_s;
  else if (closest_m_ < config_.personal_m)
    st->time_personal_s += dt_s;
  else if (closest_m_ < config_.social_m)
    st->time_social_s += dt_s;
  if (closest_m_ < config_.space_compliance_m) st->time_space_violation_s += dt_s;
}

MotionMetrics::MotionMetrics(MotionMetricsConfig config, std::vector<Vec2> starts, std::vector<Vec2> goals)
    : config_(config), starts_(std::move(starts)), goals_(std::move(goals)) {
  const std::size_t n = starts_.size();
  tracks_.resize(n);
  crossing_s_.assign(n, std::vector<double>(n, kNaN));
  for (std::size_t i = 0; i < n; ++i) {
    tracks_[i].crossed_at_s.assign(n, kNaN);
    tracks_[i].out.passed_first.assign(n, kNaN);
    tracks_[i].out.mean_distance_m.assign(n, kNaN);
    tracks_[i].distance_sum_m.assign(n, kNaN);  // NaN: not a human
    for (std::size_t j = 0; j < n; ++j) {
      double u = 0;
      if (i != j && !std::isnan(goals_[i].x()) && !std::isnan(goals_[j].x()) &&
          SegmentsCross(starts_[i], goals_[i], starts_[j], goals_[j], &u))
        crossing_s_[i][j] = u * (goals_[i] - starts_[i]).norm();
    }
  }
}

void MotionMetrics::Sample(double t_s, const std::vector<AgentMotion>& agents) {
  const double dt = config_.sample_period_s;
  // Every agent's metrics read the others' previous samples, so all of them are updated only
  // after the whole sample: no metric depends on the order the agents are listed in.
  speeds_.assign(agents.size(), 0.0);
  velocities_.assign(agents.size(), Vec2::Zero());
  ProximityAccumulator proximity(config_);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    Track& tr = tracks_[i];
    MotionSummary& o = tr.out;
    const AgentMotion& a = agents[i];
    const Vec2 p = a.pose.position();
    if (!tr.have_prev) continue;
    const Vec2 step = p - tr.prev.position();
    const double speed = step.norm() / dt;
    speeds_[i] = speed;
    const Vec2 velocity = step / dt;
    velocities_[i] = velocity;
    const bool active = a.goal_open || !a.has_goal;
    if (active) {
      ++tr.speed_n;
      tr.speed_sum += speed;
      o.active_s += dt;
      o.speed_max_mps = std::isnan(o.speed_max_mps) ? speed : std::max(o.speed_max_mps, speed);
    }
    if (tr.velocity_samples >= 1) {
      const Vec2 accel = (velocity - tr.prev_velocity) / dt;
      if (active) Accumulate(accel.norm(), &tr.accel_sum, &tr.accel_n, &o.accel_max_mps2);
      if (tr.velocity_samples >= 2 && active)
        Accumulate(((accel - tr.prev_accel) / dt).norm(), &tr.jerk_sum, &tr.jerk_n, &o.jerk_max_mps3);
      tr.prev_accel = accel;
    }
    if (a.goal_open) {  // failure to progress
      if (!tr.progress_open || (p - tr.progress_anchor).norm() > config_.progress_m) {
        tr.progress_open = true;
        tr.progress_failed = false;
        tr.progress_anchor = p;
        tr.progress_anchor_t = t_s;
      } else if (!tr.progress_failed && t_s - tr.progress_anchor_t >= config_.progress_window_s - 1e-9) {
        tr.progress_failed = true;
        ++o.failure_to_progress;
      }
    } else {
      tr.progress_open = false;
    }
    const double dyaw = WrapAngle(a.pose.yaw_rad - tr.prev.yaw_rad);
    o.total_rotation_rad += std::abs(dyaw);
    const double rate = dyaw / dt;
    if (std::abs(rate) > config_.reversal_min_rate_radps) {
      const int sign = rate > 0 ? 1 : -1;
      if (tr.last_turn_sign != 0 && sign != tr.last_turn_sign) ++o.heading_reversals;
      tr.last_turn_sign = sign;
    }
    if (!std::isnan(goals_[i].x())) {
      const Vec2 line = goals_[i] - starts_[i];
      const double len = line.norm();
      if (len > 1e-9) {
        const Vec2 d = p - starts_[i];
        o.max_lateral_deviation_m =
            std::max(o.max_lateral_deviation_m, std::abs(line.x() * d.y() - line.y() * d.x()) / len);
        const double along = d.dot(line) / len;
        for (std::size_t j = 0; j < agents.size(); ++j)
          if (!std::isnan(crossing_s_[i][j]) && std::isnan(tr.crossed_at_s[j]) && along >= crossing_s_[i][j])
            tr.crossed_at_s[j] = t_s;
      }
    }
    if (!a.is_human) {
      // Proximity to every human (Hall zones, intrusions, TTC); α against every moving human nearby.
      proximity.BeginSample();
      const Vec2 motion = speed > config_.stop_speed_mps ? Vec2(step / step.norm()) : Heading(a.pose.yaw_rad);
      ++tr.distance_n;
      for (std::size_t j = 0; j < agents.size(); ++j) {
        if (j == i || !agents[j].is_human || !tracks_[j].have_prev) continue;
        const PairSample pair{tr.prev.position(), p, tracks_[j].prev.position(), agents[j].pose.position(), a.radius_m,
                              agents[j].radius_m, dt};
        const double dist = proximity.ObserveHuman(pair, &o.proximity);
        double& sum = tr.distance_sum_m[j];
        sum = (std::isnan(sum) ? 0.0 : sum) + dist;
        const Vec2 hstep = agents[j].pose.position() - tracks_[j].prev.position();
        if (dist < config_.near_human_m && hstep.norm() / dt > config_.stop_speed_mps) {
          const double alpha = std::acos(std::clamp(motion.dot(hstep / hstep.norm()), -1.0, 1.0)) * kRadToDeg;
          tr.alpha_sum += alpha;
          ++tr.alpha_n;
          o.alpha_min_deg = std::isnan(o.alpha_min_deg) ? alpha : std::min(o.alpha_min_deg, alpha);
          o.alpha_max_deg = std::isnan(o.alpha_max_deg) ? alpha : std::max(o.alpha_max_deg, alpha);
        }
      }
      proximity.EndSample(dt, &o.proximity);
    }
    // Velocity profile (Fig 3.26), while the agent still has somewhere to go.
    if (a.goal_open) {
      const double dv = speed - tr.prev_speed;
      const double eps = config_.speed_change_mps;
      switch (tr.phase) {
        case Phase::kStart:
          if (speed > config_.stop_speed_mps && dv < eps) {
            tr.phase = Phase::kCruise;
            tr.cruised = true;
          }
          break;
        case Phase::kCruise:
          if (dv < -eps) {
            tr.phase = Phase::kBrake;
            ++o.brake_phases;
          }
          break;
        case Phase::kBrake:
          if (speed < config_.stop_speed_mps) {
            tr.phase = Phase::kWait;
            ++o.wait_phases;
          } else if (dv > eps) {
            ++o.reaccelerations;
            tr.phase = Phase::kCruise;
          }
          break;
        case Phase::kWait:
          if (speed > config_.stop_speed_mps) {
            ++o.restart_phases;
            tr.phase = Phase::kStart;  // accelerating until it cruises again
          }
          break;
      }
    }
  }
  for (std::size_t i = 0; i < agents.size(); ++i) {
    Track& tr = tracks_[i];
    if (tr.have_prev) {
      if (tr.velocity_samples < 2) ++tr.velocity_samples;
      tr.prev_velocity = velocities_[i];
    }
    // Minimum walking speed: once cruising, goal open, short of the last metres to the goal.
    const bool far_from_goal = std::isnan(goals_[i].x()) ||
                               (agents[i].pose.position() - goals_[i]).norm() > config_.walking_speed_goal_margin_m;
    if (tr.have_prev && tr.cruised && agents[i].goal_open && far_from_goal) {
      double& m = tr.out.min_walking_speed_mps;
      m = std::isnan(m) ? speeds_[i] : std::min(m, speeds_[i]);
    }
    tracks_[i].prev_speed = speeds_[i];
    tracks_[i].prev = agents[i].pose;
    tracks_[i].have_prev = true;
  }
}

std::vector<MotionSummary> MotionMetrics::Summaries() const {
  std::vector<MotionSummary> out;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    MotionSummary s = tracks_[i].out;
    if (tracks_[i].alpha_n > 0) s.alpha_mean_deg = tracks_[i].alpha_sum / tracks_[i].alpha_n;
    const Track& tr = tracks_[i];
    if (tr.speed_n > 0) s.speed_mean_mps = tr.speed_sum / tr.speed_n;
    if (tr.accel_n > 0) s.accel_mean_mps2 = tr.accel_sum / tr.accel_n;
    if (tr.jerk_n > 0) s.jerk_mean_mps3 = tr.jerk_sum / tr.jerk_n;
    if (tr.distance_n > 0)
      for (std::size_t j = 0; j < tracks_.size(); ++j)
        if (!std::isnan(tr.distance_sum_m[j])) s.mean_distance_m[j] = tr.distance_sum_m[j] / tr.distance_n;
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
      if (std::isnan(crossing_s_[i][j]) || std::isnan(crossing_s_[j][i])) continue;
      const double mine = tracks_[i].crossed_at_s[j], theirs = tracks_[j].crossed_at_s[i];
      if (std::isnan(mine) && std::isnan(theirs)) continue;
      s.passed_first[j] = std::isnan(theirs) || (!std::isnan(mine) && mine < theirs) ? 1.0 : 0.0;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace hrisim
