#include "agents/human_behaviours/walking.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hrisim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinMovingMps = 0.05;  // slower agents are standing (no crossing to resolve)
constexpr double kVelocityWindowS = 0.3;
constexpr double kBrakingWindowS = 0.6;
constexpr double kAimLookaheadM = 1.0;  // the aim point runs this far ahead along the offset line
constexpr double kMinClosingMps = 0.1;  // slower gains along my line are keeping pace, not passing
constexpr double kMinLineS = 1.0;       // falling into line, a gap is made up over at least this long
}  // namespace

WalkingHuman::WalkingHuman(Pose2 start, double radius_m, int self, WalkingHumanConfig config,
                           std::shared_ptr<const ObstacleSegments> walls)
    : start_(start), radius_m_(radius_m), self_(self), config_(config), walls_(std::move(walls)) {
  const Vec2 d = config_.goal_m - start_.position();
  if (d.norm() > 1e-9) dir_ = d / d.norm();
}

void WalkingHuman::Reset(Rng& rng) {
  preferred_mps_ = Jittered(config_.preferred_speed_mps, config_.speed_jitter, rng);
  start_s_ = config_.start_delay_s + (config_.start_jitter_s > 0 ? rng.Uniform(0.0, config_.start_jitter_s) : 0.0);
  // A margin below 0 would accept touching the robot, which the rule excludes (docs/human-model.md).
  margin_m_ = std::max(
      0.0, config_.margin_sd_m > 0 ? rng.Normal(config_.margin_mean_m, config_.margin_sd_m) : config_.margin_mean_m);
  const double u = config_.max_offset_m > 0 ? rng.Uniform(0.0, 1.0) : 0.0;
  offset_m_ = config_.max_offset_m * u * u;
  pos_ = start_.position();
  yaw_ = std::atan2(dir_.y(), dir_.x());
  yaw_rate_ = 0.0;
  v_mps_ = config_.initial_speed_mps;
  target_mps_ = preferred_mps_;
  aim_ = config_.goal_m;
  done_ = (config_.goal_m - pos_).norm() <= config_.goal_tolerance_m;
  role_ = Role::kNone;
  other_ = -1;
  last_ = Conflict{};
  side_ = 1.0;
  pass_m_ = std::numeric_limits<double>::quiet_NaN();
  decisions_ = 0;
  first_role_ = Role::kNone;
  seen_.clear();
  started_ = false;
  pass_other_ = -1;
  pass_side_ = kNoPass;
  min_speed_mps_ = std::numeric_limits<double>::quiet_NaN();
  first_pass_m_ = std::numeric_limits<double>::quiet_NaN();
}

Vec2 WalkingHuman::SeenVelocity(const Perception& p, int j) const {
  // From what was seen over the last kVelocityWindowS: people read motion, not a single frame.
  const std::deque<Seen>& h = seen_[j];
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    const double dt = h.back().t_s - h[i].t_s;
    if (dt <= kVelocityWindowS + 1e-9) return dt > 1e-6 ? Vec2((h.back().p - h[i].p) / dt) : p.agents[j].velocity_mps;
  }
  return p.agents[j].velocity_mps;
}

WalkingHuman::Conflict WalkingHuman::Assess(const Perception& p, int j, bool committed) const {
  Conflict k;
  const AgentView& o = p.agents[j];
  const std::deque<Seen>& h = seen_[j];
  // The speed kBrakingWindowS ago, for deceleration.
  const Vec2 v = SeenVelocity(p, j);
  double speed_before = -1.0;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    const double t_mid = h.back().t_s - kBrakingWindowS;
    if (h[i].t_s >= t_mid - 1e-9 && i + 1 < h.size() && h[i + 1].t_s - h[i].t_s > 1e-6) {
      speed_before = (h[i + 1].p - h[i].p).norm() / (h[i + 1].t_s - h[i].t_s);
      break;
    }
  }
  const double speed = v.norm();
  k.robot = !o.is_human;
  k.clear_m = radius_m_ + o.radius_m;
  const Vec2 n(-dir_.y(), dir_.x());
  const double e = n.dot(o.pose.position() - start_.position());  // its side of my line
  const double along_me = dir_.dot(pos_ - start_.position());
  const double un = n.dot(v);
  if (committed) {
    // Resolved once I have crossed its lane or its centre has crossed my line (§3.3.2: people
    // walk on, and pass behind close). A robot may brake or stop in my lane just after its
    // centre crossed it, so against a robot the crossing is over once its body has left my lane
    // by the behind gap; one standing there is walked around (PassBeside). Until its centre
    // crosses my line a standing or receding agent keeps the conflict open, giving way (lead ∞).
    const double beyond_m = -e * side_;  // how far its centre is past my line
    const double out_m = k.robot ? k.clear_m + config_.behind_gap_m : 0.0;
    if (along_me > last_.along_c_m + k.clear_m || (beyond_m > 0 && (beyond_m >= out_m || speed < kMinMovingMps))) {
      k.passed = true;
      return k;
    }
    if (beyond_m > 0) {
      // Still clearing my lane: whoever waits keeps waiting until it is out (t_out_s).
      k = last_;
      k.exists = true;
      k.t_in_s = 0.0;
      k.lead_s = k.pass_m = -kInf;
      k.t_out_s = (out_m - beyond_m) / std::max(std::abs(un), kMinMovingMps);
      return k;
    }
  }
  const bool approaching = speed >= kMinMovingMps && e * un < 0 && std::abs(un) > 1e-6;
  // A path nearly parallel to mine has no crossing to decide an order on: it is passed side by
  // side (PassBeside).
  if (!committed && approaching && std::abs(un) < speed * std::sin(config_.pass_angle_deg * kPi / 180.0)) return k;
  if (!approaching) {
    if (!committed) return k;
    k = last_;
    k.exists = true;
    k.t_in_s = k.t_out_s = k.lead_s = k.pass_m = kInf;
    return k;
  }
  k.u = v / speed;
  const double t_c = std::abs(e) / std::abs(un);
  const Vec2 c_world = o.pose.position() + v * t_c;
  k.along_c_m = dir_.dot(c_world - start_.position());
  if (!committed && k.along_c_m < along_me - k.clear_m) return k;  // it crosses behind me
  k.c = start_.position() + k.along_c_m * dir_;
  if (!committed) {
    // Minimum predicted distance (Olivier et al. 2012), both at constant velocity, me at my
    // preferred speed along my line.
    const Vec2 r0 = o.pose.position() - pos_;
    const Vec2 rv = v - preferred_mps_ * dir_;
    const double t_star = rv.squaredNorm() > 1e-12 ? std::max(0.0, -r0.dot(rv) / rv.squaredNorm()) : 0.0;
    const double mpd = (r0 + rv * t_star).norm();
    if (mpd >= k.clear_m + config_.conflict_margin_m) return k;
  }
  k.exists = true;
  k.t_me_s = std::max(0.0, k.along_c_m - along_me) / preferred_mps_;
  // The heading range a person allows it: a small perception spread, widened by how much it
  // turned lately (a robot that rotates is less predictable, §3.4.4).
  double turned = 0.0;
  for (std::size_t i = 1; i < h.size(); ++i)
    if (h.back().t_s - h[i].t_s <= config_.rotation_window_s + 1e-9)
      turned += std::abs(WrapAngle(h[i].yaw - h[i - 1].yaw));
  const double spread = std::min(kPi / 2, config_.heading_uncertainty_deg * kPi / 180.0 + turned);
  const double beta = std::acos(std::clamp(std::abs(un) / speed, 0.0, 1.0));
  const double towards = speed * std::cos(std::max(0.0, beta - spread));
  k.t_in_s = std::max(0.0, std::abs(e) - k.clear_m) / towards;
  // Signed predicted passing distance (Olivier et al. 2012's minimal predicted distance, > 0
  // when I pass in front of it), the smallest over its heading range, me at my preferred speed
  // along my line, it at its current speed.
  k.pass_m = kInf;
  constexpr int kHeadings = 9;
  const double yaw_v = std::atan2(v.y(), v.x());
  for (int i = 0; i < kHeadings; ++i) {
    const double a = yaw_v + spread * (2.0 * i / (kHeadings - 1) - 1.0);
    const Vec2 vo = speed * Heading(a);
    const Vec2 r0 = pos_ - o.pose.position();
    const Vec2 rv = preferred_mps_ * dir_ - vo;
    const double ts = rv.squaredNorm() > 1e-12 ? std::max(0.0, -r0.dot(rv) / rv.squaredNorm()) : 0.0;
    const Vec2 r = r0 + rv * ts;
    k.pass_m = std::min(k.pass_m, r.dot(vo) >= 0 ? r.norm() : -r.norm());
  }
  double t_at_c = std::abs(e) / towards;
  // Braking: at its observed deceleration it stops before my lane -> it gives way (§3.4.1:
  // participants read the robot's braking as its intent).
  if (speed_before > 0) {
    const double decel = (speed_before - speed) / kBrakingWindowS;
    if (decel > config_.min_braking_mps2 && speed * speed / (2 * decel) < std::abs(e) - k.clear_m) {
      k.t_in_s = kInf;
      t_at_c = kInf;
      k.pass_m = kInf;
    }
  }
  k.lead_s = t_at_c - k.t_me_s;
  k.t_out_s = (std::abs(e) + k.clear_m + config_.behind_gap_m) / std::abs(un);
  return k;
}

WalkingHuman::Beside WalkingHuman::AssessBeside(const Perception& p, int j, bool committed) const {
  Beside b;
  const AgentView& o = p.agents[j];
  const Vec2 v = SeenVelocity(p, j);
  const double speed = v.norm();
  const Vec2 n(-dir_.y(), dir_.x());
  const double clear_m = radius_m_ + o.radius_m;
  b.need_m = clear_m + config_.pass_gap_m;
  b.along_m = dir_.dot(o.pose.position() - start_.position());
  b.lateral_m = n.dot(o.pose.position() - start_.position());
  const double ahead_m = b.along_m - dir_.dot(pos_ - start_.position());
  const bool standing = speed < kMinMovingMps;
  const double u_along = standing ? 0.0 : dir_.dot(v);
  b.head_on = u_along < 0;
  // I gain on it along my line at this rate (it keeps pace or walks away: nothing to pass,
  // e.g. a group walking together).
  const double closing_mps = preferred_mps_ - u_along;
  b.ahead_m = ahead_m;
  b.closing_mps = closing_mps;
  if (committed) {
    // Over once it is behind me by the sideways distance (I may then return to my line), or it
    // walks away from me.
    b.exists = ahead_m > -b.need_m && (closing_mps >= kMinClosingMps || ahead_m < clear_m);
    return b;
  }
  if (ahead_m <= 0 || closing_mps < kMinClosingMps) return b;
  // One whose body is beyond my goal is not in my way: I stop before it.
  if (b.along_m - clear_m > dir_.dot(config_.goal_m - start_.position())) return b;
  if (!standing && std::abs(n.dot(v)) >= speed * std::sin(config_.pass_angle_deg * kPi / 180.0)) return b;
  b.t_level_s = std::max(0.0, ahead_m - clear_m) / closing_mps;
  if (b.t_level_s > config_.decision_horizon_s) return b;
  // Its sideways distance from me when level, at constant velocity, me walking straight along
  // my line: a conflict below contact + conflict_margin_m (Olivier et al. 2012), as for crossings.
  const double lateral_level_m = b.lateral_m + (standing ? 0.0 : n.dot(v)) * b.t_level_s;
  const double mine_m = n.dot(pos_ - start_.position());
  b.exists = std::abs(lateral_level_m - mine_m) < clear_m + config_.conflict_margin_m;
  return b;
}

double WalkingHuman::BesideTarget(const Beside& b, int side, double gap_m) const {
  // My lateral position (from my line) passing it on `side` with gap_m between our bodies: my
  // line if that is far enough, else just far enough.
  const double need_m = b.need_m - config_.pass_gap_m + gap_m;
  return side == kOnMyLeft ? std::min(0.0, b.lateral_m - need_m) : std::max(0.0, b.lateral_m + need_m);
}

WalkingHuman::SideSpace WalkingHuman::Space(const Perception& p, int passed, const Beside& b, int side,
                                            double gap_m) const {
  // Where I walk beside it: at the sideways target, along my line at my preferred speed from
  // when I come level with it until it is behind me by the passing distance (then I may return
  // to my line), at most two decision horizons, and never past my goal (I stop there). Everyone
  // else at constant velocity, as in the conflict tests. How I get to the target is left to the
  // steering and the last-resort check.
  SideSpace s;
  const Vec2 n(-dir_.y(), dir_.x());
  const double target_m = BesideTarget(b, side, gap_m);
  const double closing_mps = std::max(b.closing_mps, kMinClosingMps);
  const double need_m = b.need_m - config_.pass_gap_m + gap_m;
  const double t_end_s = std::min(2 * config_.decision_horizon_s, std::max(0.0, b.ahead_m + need_m) / closing_mps);
  const double t_level_s = std::isfinite(b.t_level_s) ? std::min(b.t_level_s, t_end_s) : 0.0;
  const double along_me_m = dir_.dot(pos_ - start_.position());
  const double along_goal_m = std::max(along_me_m, dir_.dot(config_.goal_m - start_.position()));
  std::vector<Vec2> wall_points;
  for (double t = t_level_s; t <= t_end_s + 1e-9; t += config_.step_s) {
    const Vec2 me = start_.position() + std::min(along_goal_m, along_me_m + preferred_mps_ * t) * dir_ + target_m * n;
    if (walls_) {
      walls_->Near(me, radius_m_, &wall_points);
      if (!wall_points.empty()) {
        s.wall = true;
        return s;
      }
    }
    for (std::size_t j = 0; j < p.agents.size(); ++j) {
      if (static_cast<int>(j) == self_ || static_cast<int>(j) == passed) continue;
      const AgentView& o = p.agents[j];
      const Vec2 v = SeenVelocity(p, static_cast<int>(j));
      // One crossing my line is decided in order at its crossing (Decide), not passed beside.
      if (v.norm() >= kMinMovingMps && std::abs(n.dot(v)) >= v.norm() * std::sin(config_.pass_angle_deg * kPi / 180.0))
        continue;
      const double need_o_m = radius_m_ + o.radius_m + gap_m;
      const double now_m = (pos_ - o.pose.position()).norm();
      const Vec2 rel = o.pose.position() + t * v - me;
      const double d_m = rel.norm();
      // One walking my way ahead of me in that lane needs room to stop behind it should it stop
      // (a safe following distance, as in Gipps' 1981 car following).
      const bool lead = dir_.dot(v) >= kMinMovingMps && dir_.dot(rel) > 0 && std::abs(n.dot(rel)) < need_o_m;
      // One already this close that I do not come closer to (walking beside me) leaves it free.
      if ((d_m < need_o_m && d_m < now_m - 1e-3) || (lead && dir_.dot(rel) < need_o_m + StoppingM())) {
        s.agent = static_cast<int>(j);
        s.t_s = t;
        return s;
      }
    }
  }
  return s;
}

int WalkingHuman::ChooseSide(const Perception& p, int passed, const Beside& b, SideSpace* space, double* gap_m) const {
  // The side needing the shorter sideways step, the preferred side and the side already taken
  // each counting hysteresis_m in favour: a person does not cross the other's path to keep a
  // convention, and does not change sides on a small change (people commit). Only a side that
  // is free over the pass is taken: at the start of a pass the sides free with pass_gap_m, else
  // those free with squeeze_gap_m (where space is short people pass closer), else those without
  // a wall; later the side taken is left only for a side free with pass_gap_m (by the rule
  // above, hysteresis included), and never once level with the one passed (that would cross its
  // path). When the side taken is not free I
  // fall into line there (LineSpeed); with no side free at the start, a side where I would go
  // in front of the one walking there counts hysteresis_m in favour too (I keep my pace rather
  // than wait: the one ahead goes first, as at a crossing).
  const bool right = config_.passing_side == "right";
  // Head-on the other passes on my left when I keep right; overtaking (or walking around a
  // standing agent) I go by on its left, it on my right.
  const int preferred = (b.head_on == right) ? kOnMyLeft : kOnMyRight;
  const double mine_m = Vec2(-dir_.y(), dir_.x()).dot(pos_ - start_.position());
  const bool taken = pass_side_ != kNoPass;
  const bool level = b.ahead_m <= radius_m_ + p.agents[passed].radius_m;
  const int sides[2] = {preferred, -preferred};
  SideSpace wide[2], narrow[2];
  bool candidate[2];
  for (int i = 0; i < 2; ++i) {
    wide[i] = Space(p, passed, b, sides[i], config_.pass_gap_m);
    narrow[i] = wide[i].Free() ? wide[i] : Space(p, passed, b, sides[i], config_.squeeze_gap_m);
  }
  if (taken) {
    for (int i = 0; i < 2; ++i) candidate[i] = sides[i] == pass_side_ || (!level && wide[i].Free());
  } else {
    const bool any_wide = wide[0].Free() || wide[1].Free();
    const bool any_narrow = narrow[0].Free() || narrow[1].Free();
    const bool any_open = !wide[0].wall || !wide[1].wall;
    for (int i = 0; i < 2; ++i)
      candidate[i] = any_wide ? wide[i].Free() : any_narrow ? narrow[i].Free() : (!any_open || !wide[i].wall);
  }
  double best_cost = kInf;
  int best = 0;
  for (int i = 0; i < 2; ++i) {
    if (!candidate[i]) continue;
    const int side = sides[i];
    const double gap = wide[i].Free() || !narrow[i].Free() ? config_.pass_gap_m : config_.squeeze_gap_m;
    double cost = std::abs(BesideTarget(b, side, gap) - mine_m);
    if (side == preferred) cost -= config_.hysteresis_m;
    if (side == pass_side_) cost -= config_.hysteresis_m;
    if (!taken && !narrow[i].Free() && wide[i].agent >= 0 &&
        dir_.dot(p.agents[wide[i].agent].pose.position() - pos_) < 0)
      cost -= config_.hysteresis_m;
    if (cost < best_cost) {
      best_cost = cost;
      best = i;
    }
  }
  const bool squeeze = !wide[best].Free() && narrow[best].Free();
  *gap_m = squeeze ? config_.squeeze_gap_m : config_.pass_gap_m;
  *space = squeeze ? narrow[best] : wide[best];
  return sides[best];
}

double WalkingHuman::StoppingM() const { return preferred_mps_ * preferred_mps_ / (2 * config_.max_accel_mps2); }

double WalkingHuman::LineSpeed(const Perception& p, int k, const Beside& b) const {
  // In line the order is who is ahead along my line (as at a crossing, the one ahead goes
  // first): behind it, the speed that closes up to need behind it, in front the one that gets
  // me need ahead of it, each over the time until I come level with the one passed (at least
  // kMinLineS).
  const AgentView& o = p.agents[k];
  const double u_mps = dir_.dot(SeenVelocity(p, k));
  const double gap_m = dir_.dot(o.pose.position() - pos_);
  const double need_m = radius_m_ + o.radius_m + config_.pass_gap_m;
  const double t_s = std::max(kMinLineS, std::min(b.t_level_s, config_.decision_horizon_s));
  const bool in_front = gap_m < 0 && u_mps >= kMinMovingMps;
  const double v =
      in_front ? u_mps + (gap_m + need_m) / t_s : std::max(0.0, u_mps) + (gap_m - need_m - StoppingM()) / t_s;
  return std::clamp(v, 0.0, config_.max_speed_factor * preferred_mps_);
}

void WalkingHuman::PassBeside(const Perception& p) {
  if (pass_other_ >= 0 && !AssessBeside(p, pass_other_, true).exists) {
    pass_other_ = -1;
    pass_side_ = kNoPass;
  }
  if (pass_other_ < 0) {
    // The encounter nearest in time is the one passed now; a later one is decided when this
    // one is over.
    double t_best_s = kInf;
    for (std::size_t j = 0; j < p.agents.size(); ++j) {
      if (static_cast<int>(j) == self_) continue;
      const Beside b = AssessBeside(p, static_cast<int>(j), false);
      if (b.exists && b.t_level_s < t_best_s) {
        t_best_s = b.t_level_s;
        pass_other_ = static_cast<int>(j);
      }
    }
    if (pass_other_ < 0) return;
  }
  const Beside b = AssessBeside(p, pass_other_, false);
  SideSpace space;
  double gap_m = config_.pass_gap_m;
  pass_side_ = ChooseSide(p, pass_other_, b, &space, &gap_m);
  // No side free: fall into line with the one walking on the side taken (Moussaïd et al. 2010).
  if (space.agent >= 0) {
    const double v = LineSpeed(p, space.agent, b);
    target_mps_ = dir_.dot(p.agents[space.agent].pose.position() - pos_) < 0 ? std::max(target_mps_, v)
                                                                             : std::min(target_mps_, v);
  }
  // Aim at my sideways target where I come level with it (at least kAimLookaheadM ahead), then
  // walk beside it until it is behind me.
  const double along_me_m = dir_.dot(pos_ - start_.position());
  const double ahead_m = std::max(kAimLookaheadM, std::min(b.along_m - along_me_m, preferred_mps_ * b.t_level_s));
  aim_ = start_.position() + (along_me_m + ahead_m) * dir_ +
         BesideTarget(b, pass_side_, gap_m) * Vec2(-dir_.y(), dir_.x());
}

int WalkingHuman::NearestConflict(const Perception& p, int skip, Conflict* best) const {
  int best_j = -1;
  for (std::size_t j = 0; j < p.agents.size(); ++j) {
    if (static_cast<int>(j) == self_ || (role_ != Role::kNone && static_cast<int>(j) == skip)) continue;
    const Conflict k = Assess(p, static_cast<int>(j), false);
    if (k.exists && k.t_me_s <= config_.decision_horizon_s && (best_j < 0 || k.t_me_s < best->t_me_s)) {
      *best = k;
      best_j = static_cast<int>(j);
    }
  }
  return best_j;
}

void WalkingHuman::Decide(const Perception& p, int j, const Conflict& k) {
  role_ = k.pass_m >= Required(k) ? Role::kFirst : Role::kBehind;
  other_ = j;
  last_ = k;
  side_ = (p.agents[j].pose.position() - start_.position()).dot(Vec2(-dir_.y(), dir_.x())) >= 0 ? 1.0 : -1.0;
  pass_m_ = k.pass_m;
  ++decisions_;
  if (first_role_ == Role::kNone) {
    first_role_ = role_;
    first_pass_m_ = k.pass_m;
  }
}

double WalkingHuman::Required(const Conflict& k) const {
  // Between people the one who would arrive first passes first (Olivier et al. 2012): any
  // positive passing distance. A robot: only without touching it, plus my accepted margin.
  return k.robot ? k.clear_m + margin_m_ : 0.0;
}

double WalkingHuman::SafeSpeed(const Perception& p, double v_wanted) const {
  // Last-resort contact avoidance along the current heading, 1 s ahead: the highest speed
  // <= v_wanted whose predicted distance to everyone stays above contact. When none is, e.g.
  // an agent that does not give way comes at me, the speed up to my fastest that keeps the
  // largest predicted clearance: standing still in its way is not safe either.
  const Vec2 head = Heading(yaw_);
  constexpr int kCandidates = 20;
  // The smallest predicted clearance beyond contact at speed v (+∞ when nobody comes closer
  // than contact while approaching me).
  auto clearance = [&](double v) {
    double worst = kInf;
    for (std::size_t j = 0; j < p.agents.size(); ++j) {
      if (static_cast<int>(j) == self_) continue;
      const AgentView& o = p.agents[j];
      const double need = radius_m_ + o.radius_m + 0.02;
      const double now = (pos_ - o.pose.position()).norm();
      for (double t = config_.step_s; t <= 1.0 + 1e-9; t += config_.step_s) {
        const double ramp = std::min(t, std::abs(v - v_mps_) / config_.max_accel_mps2);
        const double vr = v_mps_ + (v > v_mps_ ? 1 : -1) * config_.max_accel_mps2 * ramp;
        const double s = 0.5 * (v_mps_ + vr) * ramp + v * (t - ramp);
        const double d = (pos_ + s * head - (o.pose.position() + t * o.velocity_mps)).norm();
        // Moving apart from an already close agent is always allowed.
        if (d < need && d < now) worst = std::min(worst, d - need);
      }
    }
    return worst;
  };
  for (int c = kCandidates; c >= 0; --c) {
    const double v = v_wanted * c / kCandidates;
    if (clearance(v) == kInf) return v;
  }
  const double v_max = config_.max_speed_factor * preferred_mps_;
  double best_v = 0.0, best = -kInf;
  for (int c = 0; c <= kCandidates; ++c) {
    const double v = v_max * c / kCandidates;
    const double cl = clearance(v);
    if (cl > best + 1e-9) {
      best = cl;
      best_v = v;
    }
  }
  return best_v;
}

void WalkingHuman::Observe(const Perception& p) {
  if (seen_.size() != p.agents.size()) seen_.assign(p.agents.size(), {});
  const double keep_s = std::max(config_.rotation_window_s, kBrakingWindowS) + 0.2;
  for (std::size_t j = 0; j < p.agents.size(); ++j) {
    seen_[j].push_back({p.t_s, p.agents[j].pose.position(), p.agents[j].pose.yaw_rad});
    while (seen_[j].size() > 2 && p.t_s - seen_[j].front().t_s > keep_s) seen_[j].pop_front();
  }
  if (p.t_s < start_s_ || done_) return;

  const double along_me = dir_.dot(pos_ - start_.position());
  // The nearest conflict within the decision horizon is decided now, once; with several agents,
  // one nearer in time than the one decided is decided in its place (the other is decided
  // anew once this one is over).
  Conflict nearest;
  const int nearest_j = NearestConflict(p, other_, &nearest);
  if (nearest_j >= 0 && (role_ == Role::kNone || nearest.t_me_s < last_.t_me_s)) Decide(p, nearest_j, nearest);

  target_mps_ = preferred_mps_;
  aim_ = config_.goal_m;
  if (role_ != Role::kNone) {
    const Conflict k = Assess(p, other_, true);
    if (k.passed) {
      role_ = Role::kNone;  // resolved: it passed, stopped or turned away; head for the goal
    } else {
      last_ = k;
      pass_m_ = k.pass_m;
      const double g = Required(k);
      // Commitment: change one's mind only when the evidence is clearly the other way, and
      // only while still short of its lane.
      const bool before_lane = along_me < k.along_c_m - k.clear_m;
      if (role_ == Role::kFirst && k.pass_m < g - config_.hysteresis_m && before_lane) {
        role_ = Role::kBehind;
        ++decisions_;
      } else if (role_ == Role::kBehind && k.pass_m > g + config_.hysteresis_m) {
        role_ = Role::kFirst;
        ++decisions_;
      }
      const double off = k.robot ? offset_m_ : 0.0;  // §3.3.2: straight paths between people
      const Vec2 n(-dir_.y(), dir_.x());
      // Lateral side of the robot's motion: going first I shift away from it (towards where it
      // heads), passing behind I shift towards where it came from.
      const double side = n.dot(k.u) >= 0 ? 1.0 : -1.0;
      if (role_ == Role::kFirst) {
        // In front: curve away just enough to pass front_gap_m beyond the bar (no curve for a
        // robot that is giving way), at most this person's offset.
        const double want = k.pass_m < kInf ? std::max(0.0, g + config_.front_gap_m - k.pass_m) : 0.0;
        aim_ = k.c + side * std::min(off, want) * n + kAimLookaheadM * dir_;
        // Speed: fast enough to be clear of its lane before its earliest arrival there.
        const double dist = k.along_c_m + k.clear_m + config_.front_gap_m - along_me;
        if (k.t_in_s < kInf && k.t_in_s > 1e-3)
          target_mps_ = std::clamp(dist / k.t_in_s, preferred_mps_, config_.max_speed_factor * preferred_mps_);
      } else {
        aim_ = k.c - side * off * n + kAimLookaheadM * dir_;
        // Speed: reach its lane just as its centre has left mine by the behind clearance.
        const double dist = k.along_c_m - k.clear_m - config_.behind_gap_m - along_me;
        target_mps_ = dist <= 0 ? 0.0 : std::min(preferred_mps_, dist / std::max(k.t_out_s, 1e-3));
      }
      if (along_me > k.along_c_m) aim_ = config_.goal_m;
    }
  }
  PassBeside(p);
  // Never aim beyond the goal along my line: a crossing point computed from an agent that now
  // moves nearly along my line can lie far off.
  if (dir_.dot(aim_ - config_.goal_m) > 0) aim_ = config_.goal_m;
  target_mps_ = SafeSpeed(p, target_mps_);
}

Pose2 WalkingHuman::PoseAt(double t_s, double dt_s) {
  if (t_s >= start_s_ && !done_) {
    // Fajen & Warren (2003) steering dynamics towards the aim point.
    const Vec2 to = aim_ - pos_;
    const double d_goal = to.norm();
    if (d_goal > 1e-6) {
      const double err = WrapAngle(yaw_ - std::atan2(to.y(), to.x()));
      const double acc = -config_.steer_b * yaw_rate_ -
                         config_.steer_kg * err * (std::exp(-config_.steer_c1 * d_goal) + config_.steer_c2);
      yaw_rate_ += acc * dt_s;
      yaw_ = WrapAngle(yaw_ + yaw_rate_ * dt_s);
    }
    const double to_goal = (config_.goal_m - pos_).norm();
    // Slow down to stop at the goal.
    const double target = std::min(target_mps_, std::sqrt(2 * config_.max_accel_mps2 * to_goal));
    const double dv = std::clamp(target - v_mps_, -config_.max_accel_mps2 * dt_s, config_.max_accel_mps2 * dt_s);
    v_mps_ = std::max(0.0, v_mps_ + dv);
    pos_ += v_mps_ * dt_s * Heading(yaw_);
    // Arrived: at the goal, or past it (along my line) within my body radius — a person coming
    // back to its line after passing someone may reach the goal a little to the side, and the
    // steering dynamics would circle it.
    const Vec2 left = config_.goal_m - pos_;
    if (left.norm() <= std::max(config_.goal_tolerance_m, v_mps_ * dt_s) ||
        (dir_.dot(left) <= 0 && left.norm() <= radius_m_)) {
      pos_ = config_.goal_m;
      v_mps_ = 0.0;
      done_ = true;
    }
    if (v_mps_ >= preferred_mps_ - 1e-9) started_ = true;  // metrics count slowing after the start-up
    if (started_ && (config_.goal_m - pos_).norm() > 1.0)  // not the stop at the goal
      min_speed_mps_ = std::isnan(min_speed_mps_) ? v_mps_ : std::min(min_speed_mps_, v_mps_);
  }
  return {pos_.x(), pos_.y(), yaw_};
}

AgentStatus WalkingHuman::Status() const {
  const char* state = pass_side_ != kNoPass    ? "passing"
                      : role_ == Role::kFirst  ? "going_first"
                      : role_ == Role::kBehind ? "yielding"
                                               : "walking";
  return {.has_goal = true, .done = done_, .state = state, .destination = config_.goal_m};
}

void WalkingHuman::AppendMetrics(AgentMetrics* metrics) const {
  std::vector<std::pair<std::string, double>>* out = &metrics->values;
  out->emplace_back("preferred_speed_mps", preferred_mps_);
  out->emplace_back("min_walking_speed_mps", min_speed_mps_);
  out->emplace_back("accepted_margin_m", margin_m_);
  // The first decision: 1 go first, 0 let the other pass first, NaN no conflict to decide.
  out->emplace_back("decided_first", first_role_ == Role::kNone ? std::numeric_limits<double>::quiet_NaN()
                                                                : (first_role_ == Role::kFirst ? 1.0 : 0.0));
  // Predicted passing distance in front of it at the first decision (99: it was giving way).
  out->emplace_back("decision_pass_m", std::min(first_pass_m_, 99.0));
  out->emplace_back("decisions", decisions_);
}

const ParamTable<WalkingHumanConfig>& WalkingHumanParamTable() {
  using C = WalkingHumanConfig;
  static const ParamTable<C> table{
      ParamComponent<C>("goal", "(required)", "where the person walks to: a site or [x_m, y_m]"),
      ParamField("preferred_speed_mps", &C::preferred_speed_mps, "m/s", "walking speed (§3.4.3: 1.5–1.7 m/s)"),
      ParamField("speed_jitter", &C::speed_jitter, "", "per-trial preferred speed factor in [1 − j, 1 + j]"),
      ParamField("max_speed_factor", &C::max_speed_factor, "",
                 "may speed up to this · preferred to pass in front (Olivier et al. 2013)"),
      ParamField("max_accel_mps2", &C::max_accel_mps2, "m/s²", "speed changes within about 1 s (§3.3.2)"),
      ParamField("start_delay_s", &C::start_delay_s, "s", "wait before walking"),
      ParamField("start_jitter_s", &C::start_jitter_s, "s", "uniform [0, jitter) extra delay per trial"),
      ParamField("initial_speed_mps", &C::initial_speed_mps, "m/s", "speed at trial start, towards the goal (0: rest)"),
      ParamField("conflict_margin_m", &C::conflict_margin_m, "m",
                 "reacts when the predicted distance is below contact + this (Olivier et al. 2012)"),
      ParamField("decision_horizon_s", &C::decision_horizon_s, "s",
                 "reacts to conflicts within this time (Karamouzas et al. 2014)"),
      ParamField("margin_mean_m", &C::margin_mean_m, "m",
                 "against a robot: goes first when passing in front by contact + margin (docs/human-model.md)"),
      ParamField("margin_sd_m", &C::margin_sd_m, "m", "per-trial sd of that margin"),
      ParamField("hysteresis_m", &C::hysteresis_m, "m",
                 "a decision is kept until the passing distance crosses the bar by this"),
      ParamField("heading_uncertainty_deg", &C::heading_uncertainty_deg, "deg",
                 "heading range allowed a straight-driving robot"),
      ParamField("rotation_window_s", &C::rotation_window_s, "s",
                 "a robot's observed rotation over this widens that range (§3.4.4)"),
      ParamField("min_braking_mps2", &C::min_braking_mps2, "m/s²",
                 "decelerations below this are not read as giving way"),
      ParamField("behind_gap_m", &C::behind_gap_m, "m", "body gap passing behind (§3.4.4: \"almost touching\")"),
      ParamField("front_gap_m", &C::front_gap_m, "m", "extra body gap crossing in front"),
      ParamField("max_offset_m", &C::max_offset_m, "m",
                 "per-trial lateral aim offset max · u² (§3.4.4: few curved away)"),
      ParamField("steer_b", &C::steer_b, "1/s", "Fajen & Warren (2003) damping b"),
      ParamField("steer_kg", &C::steer_kg, "1/s²", "Fajen & Warren (2003) goal stiffness k_g"),
      ParamField("steer_c1", &C::steer_c1, "1/m", "Fajen & Warren (2003) c1"),
      ParamField("steer_c2", &C::steer_c2, "", "Fajen & Warren (2003) c2"),
      ParamField("passing_side", &C::passing_side, "",
                 "right or left: head-on steps to this side, overtakes on the other (Moussaïd et al. 2009)"),
      ParamField("pass_angle_deg", &C::pass_angle_deg, "deg",
                 "paths within this of parallel are passed side by side, not crossed in order"),
      ParamField("pass_gap_m", &C::pass_gap_m, "m", "sideways body gap passing beside an agent (§3.4.4)"),
      ParamField("squeeze_gap_m", &C::squeeze_gap_m, "m",
                 "the smaller gap accepted when no side has pass_gap_m free (docs/human-model.md)")};
  return table;
}

std::function<std::unique_ptr<HumanBehaviour>()> PrepareWalkingHuman(const ConfigNode& params,
                                                                     const AgentContext& context) {
  WalkingHumanConfig c;
  WalkingHumanParamTable().Parse(params, &c);
  c.goal_m = context.resolve_point(params["goal"]);
  if (c.preferred_speed_mps <= 0 || c.max_accel_mps2 <= 0 || c.decision_horizon_s <= 0 || c.max_speed_factor < 1)
    params.Fail("preferred_speed_mps, max_accel_mps2 and decision_horizon_s must be positive, max_speed_factor >= 1");
  if (c.speed_jitter < 0 || c.speed_jitter >= 1) params.Fail("speed_jitter must be in [0, 1)");
  if (!(c.initial_speed_mps >= 0)) params.Fail("initial_speed_mps must be >= 0");
  if (c.margin_sd_m < 0 || c.hysteresis_m < 0 || c.max_offset_m < 0 || c.rotation_window_s < 0 || c.steer_b <= 0 ||
      c.steer_kg <= 0)
    params.Fail("margin_sd_m, hysteresis_m, max_offset_m and rotation_window_s must be >= 0, steer_b and steer_kg > 0");
  if (c.passing_side != "right" && c.passing_side != "left")
    params["passing_side"].Fail("passing_side must be right or left");
  if (!(c.pass_angle_deg >= 0 && c.pass_angle_deg < 90) || c.pass_gap_m < 0 || c.squeeze_gap_m < 0 ||
      c.squeeze_gap_m > c.pass_gap_m)
    params.Fail("pass_angle_deg must be in [0, 90), 0 <= squeeze_gap_m <= pass_gap_m");
  const Pose2 start = context.start;
  const double radius = context.radius_m;
  const int self = context.index;
  // The walls, for the sideways space passing beside an agent: built once per configuration and
  // shared read-only by every walking person's trials.
  std::shared_ptr<const ObstacleSegments> walls;
  if (context.world) {
    const mjModel* m = context.world->model();
    auto build = [m] { return new ObstacleSegments(ObstacleSegments::FromWorld(m, 0.05, 1.0)); };
    walls = SharedOrMade<ObstacleSegments>(context.prepared, "walking/walls", build);
  }
  return [start, radius, self, c, walls] { return std::make_unique<WalkingHuman>(start, radius, self, c, walls); };
}

// The entry registered in builtin.cpp.
Registry<HumanBehaviourFactory>::Entry WalkingHumanEntry() {
  return {"walking", "walks to its goal at its preferred speed and resolves crossings (§3.3.2, §3.4)",
          WalkingHumanParamTable().Describe(), PrepareWalkingHuman};
}

}  // namespace hrisim
