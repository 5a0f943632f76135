#include "agents/crowd.h"

#include <algorithm>
#include <cmath>

namespace hrisim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinTurnSpeedMps = 0.1;    // slower: the body keeps its heading
constexpr double kOrcaPointsPerCell = 3.0;  // ORCA's grid (Crowd::Step); measured 2–4 alike
}  // namespace

const char* ReactionName(Reaction r) {
  switch (r) {
    case Reaction::kRegular:
      return "regular";
    case Reaction::kImpassive:
      return "impassive";
    case Reaction::kSurprised:
      return "surprised";
    case Reaction::kCurious:
      return "curious";
    case Reaction::kScared:
      return "scared";
    case Reaction::kThreatening:
      return "threatening";
  }
  return "regular";
}

ReactionParams ReactionDefaults(Reaction kind) {
  ReactionParams r;  // surprised: BTSurprisedNav.xml, 4 m, 30 s once; stops and looks
  r.kind = kind;
  switch (kind) {
    case Reaction::kCurious:  // BTCuriousNav.xml: 10 m, 30 s once
      r.detection_range_m = 10.0;
      break;
    case Reaction::kScared:  // BTScaredNav.xml: 3 m, 40 s, the timer restarting
      r.detection_range_m = 3.0;
      r.duration_s = 40.0;
      r.once = false;
      r.speed_mps = 0.6;
      break;
    case Reaction::kThreatening:  // BTThreateningNav.xml: 4 m, 40 s once; blockRobot
      r.duration_s = 40.0;
      r.speed_mps = 2.0;
      r.stop_distance_m = 1.2;
      break;
    default:
      break;
  }
  return r;
}

double CrowdReach(const CrowdMemberConfig& c) {
  double range_m = c.interaction_range_m;  // the social force's neighbours and robots
  if (c.model == CrowdModel::kOrca) range_m = c.orca.neighbor_dist_m;
  if (c.model == CrowdModel::kPowerLaw) range_m = c.power_law.neighbor_dist_m;
  return std::max(range_m, 2.0 * c.radius_m + 0.5);  // CountCollisions' query
}

int Crowd::Join(const CrowdMemberConfig& config) {
  Member m;
  m.c = config;
  if (!config.group.empty()) {
    auto it = std::find(group_names_.begin(), group_names_.end(), config.group);
    if (it == group_names_.end()) {
      group_names_.push_back(config.group);
      groups_.emplace_back();
      it = group_names_.end() - 1;
    }
    m.group = static_cast<int>(it - group_names_.begin());
    group_ids_.resize(groups_.size(), -1);
    m.slot = static_cast<int>(groups_[m.group].size());
    groups_[m.group].push_back(static_cast<int>(members_.size()));
  }
  members_.push_back(m);
  band_ = config.periodic;
  reach_m_ = std::max(reach_m_, CrowdReach(config));
  h_ = members_.size() == 1 ? config.step_s : std::min(h_, config.step_s);
  range_m_ = members_.size() == 1 ? config.interaction_range_m : std::max(range_m_, config.interaction_range_m);
  (config.model == CrowdModel::kOrca ? has_orca_ : has_forces_) = true;
  if (config.agent_index >= 0) {
    if (member_of_agent_.size() <= static_cast<std::size_t>(config.agent_index))
      member_of_agent_.resize(config.agent_index + 1, -1);
    member_of_agent_[config.agent_index] = static_cast<int>(members_.size()) - 1;
  }
  return static_cast<int>(members_.size()) - 1;
}

void Crowd::Reset(int i, Rng& rng) {
  Member& m = members_[i];
  const CrowdMemberConfig& c = m.c;
  m.v0_mps = c.speed_sd_mps > 0 ? std::clamp(rng.Normal(c.preferred_speed_mps, c.speed_sd_mps), 0.5, 2.0)
                                : c.preferred_speed_mps;
  m.wait_until_s = c.start_delay_s + (c.start_jitter_s > 0 ? rng.Uniform(0.0, c.start_jitter_s) : 0.0);
  m.rng = Rng(rng.Next());  // the member's later draws (waits, targets) come from its own stream
  m.p = c.start.position();
  m.v = c.initial_velocity_mps;
  m.yaw = c.start.yaw_rad;
  m.phase = c.goals_m.empty() ? Phase::kDone : Phase::kWaiting;
  m.goal = 0;
  m.target = m.p;
  m.reacting = false;
  m.reaction_over = false;
  m.reacted_s = 0;
  m.legs = 0;
  m.extra_sum_s = m.walked_m = m.walking_s = 0;
  m.collisions = 0;
  t_k_ = 0;
  computed_ = false;
  touching_.clear();
}

void Crowd::Perceive(const Perception& p) {
  if (p.t_s <= seen_t_s_) return;  // the same moment, seen by another member
  seen_t_s_ = p.t_s;
  seen_.clear();
  for (std::size_t j = 0; j < p.agents.size(); ++j) {
    if (j < member_of_agent_.size() && member_of_agent_[j] >= 0) continue;
    const AgentView& a = p.agents[j];
    seen_.push_back(
        {static_cast<int>(j), a.pose.position(), a.velocity_mps, a.pose.yaw_rad, a.radius_m, a.is_human, a.group});
  }
  // Each group's number in the trial, as its first member is seen: others with it are mates.
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const int agent = members_[groups_[g].front()].c.agent_index;
    group_ids_[g] = agent >= 0 && agent < static_cast<int>(p.agents.size()) ? p.agents[agent].group : -1;
  }
}

Pose2 Crowd::PoseAt(int i, double t_s) {
  // Finish the segments that end before t_s; each new segment's velocities are computed from
  // the state at its start, for all members at once.
  while (true) {
    if (!computed_) {
      if (t_s <= t_k_ + 1e-12) break;
      Step();
      computed_ = true;
    }
    if (t_s <= t_k_ + h_ + 1e-12) break;
    for (Member& m : members_) {
      m.p = band_.Wrap(m.p + m.v * h_);  // leaving the band re-enters at its other end
      if (m.phase == Phase::kWalking) {
        m.walked_m += m.v.norm() * h_;
        m.walking_s += h_;
      }
    }
    t_k_ += h_;
    computed_ = false;
  }
  const Member& m = members_[i];
  const Vec2 p = band_.Wrap(m.p + m.v * (computed_ ? t_s - t_k_ : 0.0));
  return {p.x(), p.y(), m.yaw};
}

void Crowd::Depart(int i) {
  Member& m = members_[i];
  const Vec2 goal = m.c.goals_m[m.goal];
  Vec2 jitter(m.c.goal_jitter_m.x() > 0 ? m.rng.Uniform(-m.c.goal_jitter_m.x(), m.c.goal_jitter_m.x()) : 0.0,
              m.c.goal_jitter_m.y() > 0 ? m.rng.Uniform(-m.c.goal_jitter_m.y(), m.c.goal_jitter_m.y()) : 0.0);
  auto go = [&](Member& w, Vec2 target) {
    w.target = target;
    w.phase = Phase::kWalking;
    w.leg_start_s = t_k_;
    w.leg_free_s = (target - w.p).norm() / w.v0_mps;
  };
  if (m.group < 0) {
    go(m, goal + jitter);
    return;
  }
  // The group leaves together, to the leader's target, each in its lateral slot.
  const std::vector<int>& g = groups_[m.group];
  const Vec2 d = goal - m.p;
  const Vec2 lateral = d.norm() > 1e-9 ? Vec2(-d.y() / d.norm(), d.x() / d.norm()) : Vec2::UnitY();
  for (int k : g) {
    Member& w = members_[k];
    w.goal = m.goal;
    go(w, goal + jitter + (w.slot - 0.5 * (g.size() - 1)) * m.c.group_spacing_m * lateral);
  }
}

void Crowd::Transitions() {
  for (std::size_t i = 0; i < members_.size(); ++i) {
    Member& m = members_[i];
    if (m.phase == Phase::kWalking) {
      // The lateral slots' slack, in a crowd group of several (its targets differ).
      const double slack = m.group >= 0 && groups_[m.group].size() > 1 ? 0.5 * m.c.group_spacing_m : 0.0;
      if ((m.target - m.p).norm() > m.c.goal_tolerance_m + slack) continue;
      ++m.legs;
      m.extra_sum_s += (t_k_ - m.leg_start_s) - m.leg_free_s;
      const bool last = m.goal + 1 >= m.c.goals_m.size();
      if (last && !m.c.cycle) {
        m.phase = Phase::kDone;
        continue;
      }
      m.goal = last ? 0 : m.goal + 1;
      m.phase = Phase::kWaiting;
      m.wait_until_s =
          t_k_ + (m.c.wait_max_s > m.c.wait_min_s ? m.rng.Uniform(m.c.wait_min_s, m.c.wait_max_s) : m.c.wait_min_s);
    }
  }
  for (std::size_t i = 0; i < members_.size(); ++i) {
    Member& m = members_[i];
    if (m.phase != Phase::kWaiting || t_k_ < m.wait_until_s) continue;
    if (m.group >= 0) {
      // The leader (first member) starts the group once everyone waits and is ready.
      const std::vector<int>& g = groups_[m.group];
      if (g.front() != static_cast<int>(i)) continue;
      bool ready = true;
      for (int k : g) ready = ready && members_[k].phase == Phase::kWaiting && t_k_ >= members_[k].wait_until_s;
      if (!ready) continue;
    }
    Depart(static_cast<int>(i));
  }
}

Vec2 Crowd::Desired(int i, const Other* robot, bool* face_robot) {
  Member& m = members_[i];
  *face_robot = false;
  Vec2 target = m.target;
  double speed = m.v0_mps;
  const bool walking = m.phase == Phase::kWalking;
  const ReactionParams& r = m.c.reaction;
  m.reacting = false;
  // Slowing into the target: the speed that stops within the relaxation time.
  auto towards = [&](Vec2 to, double v) {
    const Vec2 d = to - m.p;
    const double n = d.norm();
    return n > 1e-9 ? Vec2(d / n * std::min(v, n / m.c.sf.relaxation_s)) : Vec2::Zero();
  };
  // HuNavSim's IsRobotVisible: within range and within the field of view around the heading.
  bool visible = false;
  if (robot && r.kind != Reaction::kRegular && r.kind != Reaction::kImpassive && m.phase != Phase::kDone &&
      !m.reaction_over) {
    const Vec2 to_robot = robot->p - m.p;
    const double d = to_robot.norm();
    visible = d <= r.detection_range_m &&
              (d < 1e-9 || Heading(m.yaw).dot(to_robot) >= d * std::cos(0.5 * r.fov_deg * kPi / 180.0));
  }
  if (visible) {
    m.reacted_s += h_;
    if (m.reacted_s >= r.duration_s) {  // TimeExpiredCondition: over, or restarted
      if (r.once)
        m.reaction_over = true;
      else
        m.reacted_s = 0;
      visible = false;
    }
  }
  if (visible) {
    m.reacting = true;
    const double d = (robot->p - m.p).norm();
    switch (r.kind) {
      case Reaction::kSurprised:
        *face_robot = true;
        return Vec2::Zero();  // stops and looks at the robot
      case Reaction::kCurious:
        if (d <= r.stop_distance_m) {
          *face_robot = true;
          return Vec2::Zero();
        }
        return towards(robot->p, r.curious_speed_gain_ps * d);
      case Reaction::kScared:
        return towards(m.target, walking ? r.speed_mps : 0.0);
      case Reaction::kThreatening:
        *face_robot = d <= r.stop_distance_m;
        return towards(robot->p + r.threat_distance_m * Heading(robot->yaw), r.speed_mps);
      default:
        break;
    }
  }
  return walking ? towards(target, speed) : Vec2::Zero();
}

namespace {

// HuNavSim's avoidRobot: a push of 20 σ_obstacle / (d − r) away from the robot, d the centre
// distance, r the person's own radius (robotics-upo/hunav_sim, AgentManager::avoidRobot).
Vec2 ScaredPush(Vec2 person_m, double person_radius_m, Vec2 robot_m, double force_m3ps2) {
  const Vec2 r = person_m - robot_m;
  const double d = r.norm();
  return d > 1e-9 ? Vec2(force_m3ps2 / std::max(0.01, d - person_radius_m) * r / d) : Vec2::Zero();
}

}  // namespace

// Helbing, Farkas & Vicsek (2000): every person, robot and wall point in range acts on i through
// Eqs. 2–3 (isotropic; the paper has no field of view). A robot acts as a person (its radius and
// perceived velocity); an impassive person takes it as a wall at its surface.
Vec2 Crowd::BodyForces(int i, const std::vector<Other>& others) {
  const Member& m = members_[i];
  const BodyForceParams& b = m.c.sf.body;
  Vec2 f = Vec2::Zero();
  grid_.Query(m.p, m.c.interaction_range_m, &near_);
  for (int j : near_)
    if (j != i) f += BodyForce(m.p - bodies_[j].p, m.v, bodies_[j].v, m.c.radius_m + bodies_[j].radius_m, b);
  for (const Other& o : others) {
    const Vec2 r = m.p - o.p;
    if (r.norm() > m.c.interaction_range_m || (!o.is_human && m.c.robot_strength_m2ps2 <= 0)) continue;
    if (!o.is_human && m.c.reaction.kind == Reaction::kImpassive) {
      const double d = r.norm();
      if (d > 1e-9) f += BodyWallForce(r / d * (d - o.radius_m), m.v, m.c.radius_m, b);
      continue;
    }
    f += BodyForce(r, m.v, o.v, m.c.radius_m + o.radius_m, b);
  }
  if (m.c.walls) {
    m.c.walls->Near(m.p, m.c.interaction_range_m, &wall_points_);
    for (const Vec2& q : wall_points_) f += BodyWallForce(m.p - q, m.v, m.c.radius_m, b);
  }
  return f;
}

// Helbing & Molnár (1995): the elliptical potential of every person and robot in range, weighed
// by the field of view around the desired direction e as Eq. 7 weighs it, w(e, −f) (the force's
// direction reversed: for a standing source, the direction to it), and the walls' potential.
Vec2 Crowd::MolnarForces(int i, Vec2 e, const std::vector<Other>& others) {
  const Member& m = members_[i];
  const SocialForceParams& s = m.c.sf;
  const double cos_fov = std::cos(0.5 * s.fov_deg * kPi / 180.0);
  Vec2 f = Vec2::Zero();
  auto gap = [&](Vec2 r, double other_radius_m) {
    return s.from_body_surface ? SurfaceGap(r, m.c.radius_m + other_radius_m) : r;
  };
  grid_.Query(m.p, m.c.interaction_range_m, &near_);
  for (int j : near_) {
    if (j == i) continue;
    const Vec2 r = m.p - bodies_[j].p;
    const Vec2 f_ab =
        PedestrianRepulsion(gap(r, bodies_[j].radius_m), bodies_[j].v, s.step_s, s.ped_strength_m2ps2, s.ped_range_m);
    f += ViewWeight(e, -f_ab, cos_fov, s.out_of_view_weight) * f_ab;
  }
  for (const Other& o : others) {
    const Vec2 r = m.p - o.p;
    if (r.norm() > m.c.interaction_range_m) continue;
    const bool robot = !o.is_human;
    if (robot && m.c.robot_strength_m2ps2 <= 0) continue;  // invisible robot
    if (robot && m.c.reaction.kind == Reaction::kImpassive) {
      // A static obstacle: the wall term from its surface.
      const double d = r.norm();
      if (d > 1e-9) f += WallRepulsion(r / d * std::max(0.01, d - o.radius_m), s.wall_strength_m2ps2, s.wall_range_m);
      continue;
    }
    const Vec2 f_ab = PedestrianRepulsion(gap(r, o.radius_m), o.v, s.step_s,
                                          robot ? m.c.robot_strength_m2ps2 : s.ped_strength_m2ps2, s.ped_range_m);
    f += ViewWeight(e, -f_ab, cos_fov, s.out_of_view_weight) * f_ab;
  }
  if (m.c.walls) {
    m.c.walls->Near(m.p, m.c.interaction_range_m, &wall_points_);
    for (const Vec2& q : wall_points_) f += WallRepulsion(m.p - q, s.wall_strength_m2ps2, s.wall_range_m);
  }
  return f;
}

Vec2 Crowd::SocialForceVelocity(int i, Vec2 desired, const std::vector<Other>& others) {
  const Member& m = members_[i];
  const SocialForceParams& s = m.c.sf;
  const Vec2 e = desired.norm() > 1e-9 ? Vec2(desired.normalized()) : Heading(m.yaw);
  Vec2 f = DrivingForce(m.v, desired, s.relaxation_s);
  f += s.model == SocialForceModel::kHelbingFarkasVicsek2000 ? BodyForces(i, others) : MolnarForces(i, e, others);
  f += ScaredPushes(i, others, m.c.interaction_range_m);
  if (m.group >= 0 && m.phase == Phase::kWalking) f += GroupForces(i, e, others);
  Vec2 v = m.v + f * h_;
  const double v_max = std::max(s.max_speed_factor * m.v0_mps, desired.norm());  // a reaction may hurry
  if (v.norm() > v_max) v *= v_max / v.norm();
  return v;
}

// A scared person's push from every robot within range_m (social force and power law).
Vec2 Crowd::ScaredPushes(int i, const std::vector<Other>& others, double range_m) const {
  const Member& m = members_[i];
  Vec2 f = Vec2::Zero();
  if (!m.reacting || m.c.reaction.kind != Reaction::kScared || m.c.robot_strength_m2ps2 <= 0) return f;
  for (const Other& o : others)
    if (!o.is_human && (o.p - m.p).norm() <= range_m)
      f += ScaredPush(m.p, m.c.radius_m, o.p, m.c.reaction.scared_force_m3ps2);
  return f;
}

Vec2 Crowd::OrcaVelocity(int i, Vec2 desired, const std::vector<Other>& others) {
  Member& m = members_[i];
  const OrcaParams& o = m.c.orca;
  Vec2 perturbation = Vec2::Zero();
  if (o.perturbation_mps > 0) perturbation = m.rng.Uniform(0.0, o.perturbation_mps) * Heading(m.rng.Uniform(-kPi, kPi));
  lines_.clear();
  // Obstacles first: hard lines (never relaxed), RVO2's obstacle lines within the distance
  // reachable in τ_obst at the top speed.
  int hard = 0;
  if (m.c.obstacles) {
    const double reach = o.time_horizon_obst_s * m.c.sf.max_speed_factor * m.v0_mps + m.c.radius_m;
    m.c.obstacles->Near(m.p, reach, &obstacle_edges_);
    AppendOrcaObstacleLines(*m.c.obstacles, obstacle_edges_, m.p, m.v, m.c.radius_m + o.safety_space_m,
                            o.time_horizon_obst_s, &lines_);
    hard = static_cast<int>(lines_.size());
  }
  // The max_neighbors nearest within neighbor_dist, nearest first.
  orca_grid_.Nearest(m.p, o.neighbor_dist_m, o.max_neighbors, i, &nearest_);
  for (const auto& [d2, j] : nearest_) {
    const Body& n = bodies_[j];
    const double share = n.orca ? 0.5 : 1.0;  // only ORCA agents reciprocate
    lines_.push_back(OrcaAgentLine(m.v, n.p - m.p, m.v - n.v, m.c.radius_m + n.radius_m + o.safety_space_m,
                                   o.time_horizon_s, h_, share));
  }
  for (const Other& a : others) {
    if ((a.p - m.p).norm() > o.neighbor_dist_m) continue;
    if (!a.is_human && m.c.robot_strength_m2ps2 <= 0) continue;  // invisible robot
    const bool static_robot = !a.is_human && m.c.reaction.kind == Reaction::kImpassive;
    const Vec2 va = static_robot ? Vec2::Zero() : a.v;
    double gap = o.safety_space_m + (a.is_human ? 0.0 : o.robot_clearance_m);
    if (!a.is_human && m.reacting && m.c.reaction.kind == Reaction::kScared)
      gap += m.c.reaction.orca_scared_gap_m;  // keeps a wider berth
    lines_.push_back(
        OrcaAgentLine(m.v, a.p - m.p, m.v - va, m.c.radius_m + a.radius_m + gap, o.time_horizon_s, h_, 1.0));
  }
  return SolveOrca(lines_, hard, std::max(m.c.sf.max_speed_factor * m.v0_mps, desired.norm()), desired + perturbation);
}

// Karamouzas et al. (2014): the driving force (v_pref − v)/ξ plus −∇E(τ) from every member,
// other person and robot within the neighbour distance and every wall segment in range, the sum
// capped at max_accel (the authors' implementation clamps the acceleration), integrated like the
// social force. Robots are anticipated like people (their radius, their velocity as perceived),
// with HuNavSim's scared push when scared, as standing obstacles when impassive (docs/crowds.md).
Vec2 Crowd::PowerLawVelocity(int i, Vec2 desired, const std::vector<Other>& others) {
  const Member& m = members_[i];
  const PowerLawParams& p = m.c.power_law;
  Vec2 f = DrivingForce(m.v, desired, p.relaxation_s);
  grid_.Query(m.p, p.neighbor_dist_m, &near_);
  for (int j : near_) {
    if (j == i) continue;
    f += PowerLawAgentForce(bodies_[j].p - m.p, m.v - bodies_[j].v, m.c.radius_m + bodies_[j].radius_m, p);
  }
  for (const Other& o : others) {
    if ((o.p - m.p).norm() > p.neighbor_dist_m) continue;
    if (o.is_human) {
      f += PowerLawAgentForce(o.p - m.p, m.v - o.v, m.c.radius_m + o.radius_m, p);
      continue;
    }
    if (m.c.robot_strength_m2ps2 <= 0) continue;  // invisible robot
    const bool impassive = m.c.reaction.kind == Reaction::kImpassive;
    f += PowerLawAgentForce(o.p - m.p, m.v - (impassive ? Vec2::Zero() : o.v), m.c.radius_m + o.radius_m, p);
  }
  f += ScaredPushes(i, others, p.neighbor_dist_m);
  if (m.c.walls) {
    m.c.walls->NearSegments(m.p, p.neighbor_dist_m, &wall_segments_);
    for (int s : wall_segments_)
      f += PowerLawWallForce(m.p, m.v, m.c.walls->segments()[s], m.c.radius_m, p.neighbor_dist_m, p);
  }
  if (m.group >= 0 && m.phase == Phase::kWalking) {
    const Vec2 e = desired.norm() > 1e-9 ? Vec2(desired.normalized()) : Heading(m.yaw);
    f += GroupForces(i, e, others);
  }
  if (f.norm() > p.max_accel_mps2) f *= p.max_accel_mps2 / f.norm();
  Vec2 v = m.v + f * h_;
  const double v_max = m.c.sf.max_speed_factor * m.v0_mps;
  if (v.norm() > v_max) v *= v_max / v.norm();
  return v;
}

// Moussaïd et al. (2010)'s group terms for member i, as the social force model adds them: its
// group is the crowd's members of it and the others perceived in it (replayed mates).
Vec2 Crowd::GroupForces(int i, Vec2 e, const std::vector<Other>& others) const {
  const Member& m = members_[i];
  const std::vector<int>& g = groups_[m.group];
  const int id = group_ids_[m.group];
  auto mate = [id](const Other& o) { return id >= 0 && o.group == id; };
  // A mate across a periodic band's seam at its nearest image (the same point without a band).
  auto at = [&](Vec2 q) { return band_.on() ? Vec2(m.p + band_.MinImage(q - m.p)) : q; };
  const std::size_t n = g.size() + static_cast<std::size_t>(std::count_if(others.begin(), others.end(), mate));
  if (n < 2) return Vec2::Zero();
  Vec2 centre = Vec2::Zero(), others_centre = Vec2::Zero();
  for (int k : g) {
    centre += at(members_[k].p);
    if (k != i) others_centre += at(members_[k].p);
  }
  for (const Other& o : others)
    if (mate(o)) centre += at(o.p), others_centre += at(o.p);
  centre /= static_cast<double>(n);
  others_centre /= static_cast<double>(n - 1);
  Vec2 f = GroupGaze(m.v, e, others_centre - m.p, m.c.group_forces) +
           GroupCoherence(centre - m.p, static_cast<int>(n), m.c.group_forces);
  for (int k : g)
    if (k != i) f += GroupRepulsion(m.p - at(members_[k].p), m.c.radius_m + members_[k].c.radius_m, m.c.group_forces);
  for (const Other& o : others)
    if (mate(o)) f += GroupRepulsion(m.p - at(o.p), m.c.radius_m + o.radius_m, m.c.group_forces);
  return f;
}

void Crowd::CountCollisions() {
  touching_next_.clear();
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    (has_forces_ ? grid_ : orca_grid_).Query(m.p, 2.0 * m.c.radius_m + 0.5, &near_);
    for (int j : near_) {
      const int k = MemberOf(j);  // bodies_[j].p: the member's position or its image's
      if (k > static_cast<int>(i) && (bodies_[j].p - m.p).norm() < m.c.radius_m + members_[k].c.radius_m)
        touching_next_.emplace_back(static_cast<int>(i), k);
    }
  }
  std::sort(touching_next_.begin(), touching_next_.end());
  for (const auto& pr : touching_next_)
    if (!std::binary_search(touching_.begin(), touching_.end(), pr)) {
      ++members_[pr.first].collisions;
      ++members_[pr.second].collisions;
    }
  touching_.swap(touching_next_);
}

void Crowd::AddImages() {
  const int axis = band_.axis;
  const double length_m = band_.length_m();
  // The shift that brings a point within reach of one end next to the other (0: none).
  auto shift = [&](Vec2 p) {
    const double c = p[axis];
    if (c < band_.from_m || c >= band_.to_m) return 0.0;  // outside the band: no image (robots do not wrap)
    if (c - band_.from_m < reach_m_) return length_m;
    if (band_.to_m - c <= reach_m_) return -length_m;
    return 0.0;
  };
  image_of_.clear();
  const std::size_t n = members_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = shift(positions_[i]);
    if (d == 0.0) continue;
    Body b = bodies_[i];
    b.p[axis] += d;
    bodies_.push_back(b);
    positions_.push_back(b.p);
    image_of_.push_back(static_cast<int>(i));
  }
  const std::size_t seen = others_.size();
  for (std::size_t k = 0; k < seen; ++k) {
    const double d = shift(others_[k].p);
    if (d == 0.0) continue;
    Other o = others_[k];
    o.p[axis] += d;
    others_.push_back(o);
  }
}

void Crowd::Step() {
  Transitions();
  positions_.resize(members_.size());
  bodies_.resize(members_.size());
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    positions_[i] = m.p;
    bodies_[i] = {m.p, m.v, m.c.radius_m, m.c.model == CrowdModel::kOrca};
  }
  // The others where they are now (constant velocity since they were seen).
  others_ = seen_;
  for (Other& o : others_) o.p += o.v * std::max(0.0, t_k_ - seen_t_s_);
  if (band_.on()) AddImages();
  if (has_forces_) grid_.Rebuild(positions_, range_m_);
  if (has_orca_) {
    // ORCA's k nearest: cells holding about kOrcaPointsPerCell members at the crowd's mean
    // density over its bounding box, so the search reads a few cells whatever the crowd's size
    // or spread (a 3 m cell of a dense crowd holds dozens). Any cell size finds the same
    // neighbours (SpatialGrid::Nearest is exact), so this only sets the speed.
    Vec2 lo = positions_[0], hi = positions_[0];
    for (const Vec2& p : positions_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double area_m2 = std::max(1.0, (hi.x() - lo.x()) * (hi.y() - lo.y()));
    orca_grid_.Rebuild(positions_, std::clamp(std::sqrt(kOrcaPointsPerCell * area_m2 / positions_.size()), 0.5, 10.0));
  }
  CountCollisions();
  const std::vector<Other>& others = others_;
  const Other* robot = nullptr;  // the nearest robot, per member
  std::vector<Vec2>& next = next_v_;
  std::vector<char>& face = face_;
  next.resize(members_.size());
  face.assign(members_.size(), 0);
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    robot = nullptr;
    double best = std::numeric_limits<double>::infinity();
    if (m.c.robot_strength_m2ps2 > 0)
      for (const Other& o : others)
        if (!o.is_human && (o.p - m.p).norm() < best) best = (o.p - m.p).norm(), robot = &o;
    bool face_robot = false;
    const Vec2 desired = Desired(static_cast<int>(i), robot, &face_robot);
    face[i] = face_robot;
    switch (m.c.model) {
      case CrowdModel::kOrca:
        next[i] = OrcaVelocity(static_cast<int>(i), desired, others);
        break;
      case CrowdModel::kPowerLaw:
        next[i] = PowerLawVelocity(static_cast<int>(i), desired, others);
        break;
      case CrowdModel::kSocialForce:
        next[i] = SocialForceVelocity(static_cast<int>(i), desired, others);
        break;
    }
    if (face_robot && robot) {  // turning at most turn_rate_radps (HuNavSim's lookAtTheRobot)
      const Vec2 d = robot->p - m.p;
      const double turn = WrapAngle(std::atan2(d.y(), d.x()) - m.yaw);
      const double max_turn = m.c.reaction.turn_rate_radps * h_;
      members_[i].yaw = WrapAngle(m.yaw + std::clamp(turn, -max_turn, max_turn));
    }
  }
  for (std::size_t i = 0; i < members_.size(); ++i) {
    Member& m = members_[i];
    m.v = next[i];
    if (!face[i] && m.v.norm() >= kMinTurnSpeedMps) m.yaw = std::atan2(m.v.y(), m.v.x());
  }
}

const char* Crowd::state(int i) const {
  const Member& m = members_[i];
  if (m.reacting) return ReactionName(m.c.reaction.kind);
  switch (m.phase) {
    case Phase::kWaiting:
      return "waiting";
    case Phase::kWalking:
      return "walking";
    case Phase::kDone:
      return "done";
  }
  return "";
}

void Crowd::AppendMetrics(int i, std::vector<std::pair<std::string, double>>* out) const {
  const Member& m = members_[i];
  out->emplace_back("preferred_speed_mps", m.v0_mps);
  out->emplace_back("legs", m.legs);
  out->emplace_back("mean_walking_speed_mps", m.walking_s > 0 ? m.walked_m / m.walking_s : kNaN);
  // Per leg: the time taken minus the straight line at the preferred speed.
  out->emplace_back("mean_extra_time_s", m.legs > 0 ? m.extra_sum_s / m.legs : kNaN);
  out->emplace_back("person_collisions", m.collisions);
  out->emplace_back("reaction_s", m.reacted_s);
}

}  // namespace hrisim
