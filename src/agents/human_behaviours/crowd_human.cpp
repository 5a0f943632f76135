#include "agents/human_behaviours/crowd_human.h"

#include <cmath>

#include <fmt/core.h>

namespace hrisim {

using C = CrowdMemberConfig;

namespace {

// One row of `hrisim list` per reaction: HuNavSim's values (robotics-upo/hunav_sim,
// hunav_agent_manager), the defaults of `reaction: {type: NAME}`.
Param<CrowdMemberConfig> ReactionListing(Reaction kind, const char* what) {
  const ReactionParams r = ReactionDefaults(kind);
  std::string values = fmt::format("seen within {:g} m in {:.1f}° for {:g} s{}", r.detection_range_m, r.fov_deg,
                                   r.duration_s, r.once ? " once" : " (repeating)");
  switch (kind) {
    case Reaction::kCurious:
      values += fmt::format(", gain {:g} 1/s, stops at {:g} m", r.curious_speed_gain_ps, r.stop_distance_m);
      break;
    case Reaction::kScared:
      values += fmt::format(", {:g} m/s, push {:g}/(d − r), ORCA gap {:g} m", r.speed_mps, r.scared_force_m3ps2,
                            r.orca_scared_gap_m);
      break;
    case Reaction::kThreatening:
      values += fmt::format(", {:g} m/s to {:g} m ahead, faces within {:g} m", r.speed_mps, r.threat_distance_m,
                            r.stop_distance_m);
      break;
    default:
      values += fmt::format(", turns at most {:.2f} rad/s", r.turn_rate_radps);
      break;
  }
  return ParamComponent<CrowdMemberConfig>(fmt::format("(reaction {})", ReactionName(kind)), values,
                                           fmt::format("HuNavSim: {}", what));
}

}  // namespace

std::vector<Param<CrowdMemberConfig>> CrowdMemberCommonParams() {
  return {
      ParamComponent<C>("goal", "(goal or goals)", "where to walk: a site or [x_m, y_m]"),
      ParamComponent<C>("goals", "[]", "goals walked in order (sites or points)"),
      ParamField("cycle", &C::cycle, "",
                 "walk the goals forever (a pool entering and leaving; no goal for the trial's end)"),
      ParamComponent<C>("goal_jitter_m", "[0, 0]", "each leg's target: goal + U[−j, j] per axis"),
      ParamComponent<C>("wait_s", "[0, 0]", "wait U[min, max] at each goal before the next leg"),
      ParamField("start_delay_s", &C::start_delay_s, "s", "stand before the first leg"),
      ParamField("start_jitter_s", &C::start_jitter_s, "s", "plus U[0, jitter) per trial"),
      ParamComponent<C>("initial_velocity_mps", "[0, 0]", "velocity at trial start [vx, vy] (0: from rest)"),
      ParamField("goal_tolerance_m", &C::goal_tolerance_m, "m", "a goal is reached within this (HuNavSim goal_radius)"),
      ParamField("preferred_speed_mps", &C::preferred_speed_mps, "m/s",
                 "mean preferred speed (1.34: Helbing & Molnár 1995)"),
      ParamField("speed_sd_mps", &C::speed_sd_mps, "m/s", "per-trial sd, truncated to [0.5, 2] (0.26)"),
      ParamAt<C>(
          "max_speed_factor", [](C& c) -> double& { return c.sf.max_speed_factor; }, "", "v_max = this · v⁰ (1.3)"),
      ParamField("robot_strength_m2ps2", &C::robot_strength_m2ps2, "m²/s²",
                 "robots' V⁰ on me; 0 = robots invisible (CrowdNav)"),
      ParamComponent<C>(
          "reaction", "regular",
          "HuNavSim reaction to robots: regular, impassive, surprised, curious, scared, threatening, or {type: …, …}"),
      ReactionListing(Reaction::kSurprised, "stops and turns to face the robot (lookAtTheRobot)"),
      ReactionListing(Reaction::kCurious, "walks to the robot at gain · d, stops and faces it (approximateRobot)"),
      ReactionListing(Reaction::kScared, "slows to speed, pushed from the robot (avoidRobot)"),
      ReactionListing(Reaction::kThreatening, "walks into the robot's path at speed (blockRobot)"),
      ParamField("group", &C::group, "", "walk with the members of this group (Moussaïd et al. 2010)"),
      ParamField("group_spacing_m", &C::group_spacing_m, "m", "lateral slots of a group's targets"),
      ParamField("step_s", &C::step_s, "s", "crowd integration step (the trial's crowd takes the smallest)"),
      ParamField("interaction_range_m", &C::interaction_range_m, "m", "neighbours and walls farther are ignored"),
  };
}

std::vector<Param<C>> GroupForceParamList() {
  std::vector<Param<C>> p;
  auto g = [&](const char* name, double GroupForceParams::*m, const char* unit, const char* d) {
    p.push_back(ParamAt<C>(
        name, [m](C& c) -> double& { return c.group_forces.*m; }, unit, d));
  };
  g("group_gaze", &GroupForceParams::gaze_strength, "1/s", "β1 (Moussaïd et al. 2010: 4)");
  g("group_coherence", &GroupForceParams::coherence_strength, "m/s²", "β2 (3)");
  g("group_repulsion", &GroupForceParams::repulsion_strength, "m/s²", "β3 (1)");
  g("group_vision_deg", &GroupForceParams::vision_half_angle_deg, "deg", "head turn limit φ (90)");
  g("group_repulsion_gap_m", &GroupForceParams::repulsion_gap_m, "m", "members closer than bodies + this repel");
  return p;
}

namespace {

SocialForceModel ParseForceModel(const ConfigNode& n) {
  const std::string name = n.AsString();
  if (name == "helbing2000") return SocialForceModel::kHelbingFarkasVicsek2000;
  if (name == "helbing_molnar1995") return SocialForceModel::kHelbingMolnar1995;
  n.Fail(fmt::format("unknown force_model '{}'; expected helbing2000 or helbing_molnar1995", name));
  return SocialForceModel::kHelbingFarkasVicsek2000;
}

const ParamTable<ReactionParams>& ReactionParamTable() {
  using R = ReactionParams;
  static const ParamTable<R> table{
      ParamField("detection_range_m", &R::detection_range_m, "m", "reacts to a robot seen within"),
      ParamField("fov_deg", &R::fov_deg, "deg", "and inside this field of view around the heading"),
      ParamField("duration_s", &R::duration_s, "s", "reacts while the robot is seen, this long in all"),
      ParamField("once", &R::once, "", "never again after duration_s (false: the timer restarts)"),
      ParamField("turn_rate_radps", &R::turn_rate_radps, "rad/s", "turns to face the robot at most this fast"),
      ParamField("speed_mps", &R::speed_mps, "m/s", "scared, threatening: walks at this speed"),
      ParamField("scared_force_m3ps2", &R::scared_force_m3ps2, "m³/s²", "scared: push k / (d − r) from the robot"),
      ParamField("orca_scared_gap_m", &R::orca_scared_gap_m, "m", "scared ORCA person: extra gap to the robot"),
      ParamField("curious_speed_gain_ps", &R::curious_speed_gain_ps, "1/s", "curious: walks at this · distance"),
      ParamField("stop_distance_m", &R::stop_distance_m, "m", "curious: stops, threatening: faces the robot within"),
      ParamField("threat_distance_m", &R::threat_distance_m, "m", "threatening: aims this far ahead of the robot")};
  return table;
}

Reaction ParseReactionKind(const ConfigNode& n) {
  const std::string name = n.AsString();
  for (Reaction r : {Reaction::kRegular, Reaction::kImpassive, Reaction::kSurprised, Reaction::kCurious,
                     Reaction::kScared, Reaction::kThreatening})
    if (name == ReactionName(r)) return r;
  n.Fail(fmt::format("unknown reaction '{}'; expected regular, impassive, surprised, curious, scared or threatening",
                     name));
  return Reaction::kRegular;
}

Vec2 PairOf(const ConfigNode& n, const char* what) {
  const std::vector<double> v = n.AsDoubles();
  if (v.size() != 2 || v[0] < 0 || v[1] < 0) n.Fail(fmt::format("expected {} as two non-negative numbers", what));
  return {v[0], v[1]};
}

}  // namespace

HumanBehaviourMaker PrepareCrowdHuman(const ParamTable<CrowdMemberConfig>& table, CrowdModel model,
                                      const ConfigNode& params, const AgentContext& context) {
  C c;
  c.model = model;
  table.Parse(params, &c);
  if (params.Has("goal") && params.Has("goals")) params.Fail("give either 'goal' or 'goals', not both");
  if (params.Has("goal")) c.goals_m.push_back(context.resolve_point(params["goal"]));
  if (params.Has("goals")) {
    const ConfigNode gs = params["goals"];
    if (!gs.IsSequence() || gs.size() == 0) gs.Fail("expected a non-empty list of points");
    for (std::size_t k = 0; k < gs.size(); ++k) c.goals_m.push_back(context.resolve_point(gs.At(k)));
  }
  if (c.goals_m.empty()) params.Fail("a pedestrian needs a 'goal' or 'goals'");
  if (params.Has("goal_jitter_m")) c.goal_jitter_m = PairOf(params["goal_jitter_m"], "[x_m, y_m]");
  if (params.Has("wait_s")) {
    const Vec2 w = PairOf(params["wait_s"], "[min_s, max_s]");
    if (w.y() < w.x()) params["wait_s"].Fail("wait_s: max below min");
    c.wait_min_s = w.x();
    c.wait_max_s = w.y();
  }
  if (params.Has("initial_velocity_mps")) {
    const std::vector<double> v = params["initial_velocity_mps"].AsDoubles();
    if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]))
      params["initial_velocity_mps"].Fail("expected [vx_mps, vy_mps]");
    c.initial_velocity_mps = Vec2(v[0], v[1]);
  }
  if (params.Has("reaction")) {
    const ConfigNode r = params["reaction"];
    if (r.IsScalar()) {
      c.reaction = ReactionDefaults(ParseReactionKind(r));
    } else {
      c.reaction = ReactionDefaults(ParseReactionKind(r["type"]));
      ReactionParamTable().Parse(r, &c.reaction);
    }
  }
  // from_body_surface is a key of the 1995 model: given alone it selects that model.
  if (params.Has("force_model"))
    c.sf.model = ParseForceModel(params["force_model"]);
  else if (params.Has("from_body_surface"))
    c.sf.model = SocialForceModel::kHelbingMolnar1995;
  if (c.sf.model == SocialForceModel::kHelbingFarkasVicsek2000 && params.Has("from_body_surface"))
    params["from_body_surface"].Fail("from_body_surface belongs to force_model helbing_molnar1995");
  const BodyForceParams& b = c.sf.body;
  if (b.mass_kg <= 0 || b.strength_N < 0 || b.range_m <= 0 || b.stiffness_kgps2 < 0 || b.friction_kgpmps < 0)
    params.Fail("mass_kg and range_m must be positive, strength_N, body_stiffness_kgps2 and friction_kgpmps >= 0");
  if (c.preferred_speed_mps <= 0 || c.speed_sd_mps < 0 || c.sf.max_speed_factor < 1)
    params.Fail("preferred_speed_mps must be positive, speed_sd_mps >= 0, max_speed_factor >= 1");
  if (c.step_s <= 0 || c.step_s > 0.2) params.Fail("step_s must be in (0, 0.2]");
  if (c.interaction_range_m <= 0 || c.goal_tolerance_m <= 0)
    params.Fail("interaction_range_m and goal_tolerance_m must be positive");
  if (c.sf.relaxation_s <= 0 || c.sf.ped_range_m <= 0 || c.sf.wall_range_m <= 0)
    params.Fail("relaxation_s, ped_range_m and wall_range_m must be positive");
  if (c.orca.time_horizon_s <= 0 || c.orca.time_horizon_obst_s <= 0 || c.orca.max_neighbors < 0 ||
      c.orca.neighbor_dist_m <= 0)
    params.Fail("time horizons and neighbor_dist_m must be positive, max_neighbors >= 0");
  if (c.robot_strength_m2ps2 < 0) params.Fail("robot_strength_m2ps2 must be >= 0");
  if (c.orca.safety_space_m < 0 || c.orca.robot_clearance_m < 0)
    params.Fail("safety_space_m and robot_clearance_m must be >= 0");
  if (c.power_law.k_m2 < 0 || c.power_law.tau0_s <= 0 || c.power_law.exponent <= 0 || c.power_law.relaxation_s <= 0 ||
      c.power_law.neighbor_dist_m <= 0 || c.power_law.max_accel_mps2 <= 0)
    params.Fail("k_m2 must be >= 0; tau0_s, exponent, relaxation_s, neighbor_dist_m and max_accel_mps2 positive");
  if (model == CrowdModel::kOrca && !c.group.empty())
    params.Fail("groups need the social_force model or the power_law model (Moussaïd et al. 2010 forces)");
  c.agent_index = context.index;
  c.start = context.start;
  c.radius_m = context.radius_m;
  c.periodic = context.periodic;
  if (c.periodic.on()) {
    // Each pair must meet through one image only: every range within half the band.
    const char axis = c.periodic.axis == 0 ? 'x' : 'y';
    const double reach = CrowdReach(c);
    if (reach > 0.5 * c.periodic.length_m())
      params.Fail(
          fmt::format("the periodic band ({} in [{}, {}] m, {} m long) is shorter than twice this person's "
                      "neighbour range ({} m): lengthen the band or shorten the range",
                      axis, c.periodic.from_m, c.periodic.to_m, c.periodic.length_m(), reach));
    const double s = c.start.position()[c.periodic.axis];
    if (s < c.periodic.from_m || s >= c.periodic.to_m)
      params.Fail(fmt::format("this person starts at {} = {} m, outside the periodic band [{}, {}) m", axis, s,
                              c.periodic.from_m, c.periodic.to_m));
  }
  // The walls, built once per configuration and shared read-only by every pedestrian's trials.
  if (context.world) {
    const mjModel* m = context.world->model();
    const double range = std::max(c.interaction_range_m, c.orca.time_horizon_obst_s * 2.6 + 0.5);
    auto build = [m, range] {
      return new ObstacleSegments(ObstacleSegments::FromWorld(m, 0.05, std::min(range, 6.0)));
    };
    c.walls = SharedOrMade<ObstacleSegments>(context.prepared, "crowd/walls", build);
    if (model == CrowdModel::kOrca) {
      auto polygons = [m] { return new OrcaObstacles(StaticObstaclePolygons(m)); };
      c.obstacles = SharedOrMade<OrcaObstacles>(context.prepared, "crowd/orca_obstacles", polygons);
    }
  }
  return [c] { return std::make_unique<CrowdHuman>(c); };
}

void CrowdHuman::Join(SharedObjects& trial) {
  crowd_ = trial.GetOrMake<Crowd>("crowd", [] { return new Crowd(); });
  member_ = crowd_->Join(config_);
}

void CrowdHuman::Reset(Rng& rng) {
  if (!crowd_) {  // used outside a trial: a crowd of one
    crowd_ = std::make_shared<Crowd>();
    member_ = crowd_->Join(config_);
  }
  crowd_->Reset(member_, rng);
}

void CrowdHuman::Observe(const Perception& perception) {
  if (crowd_) crowd_->Perceive(perception);
}

Pose2 CrowdHuman::PoseAt(double t_s, double) { return crowd_->PoseAt(member_, t_s); }

void CrowdHuman::AppendMetrics(AgentMetrics* out) const {
  if (crowd_) return crowd_->AppendMetrics(member_, &out->values);
  Crowd alone;  // never joined or reset: the same names, from a fresh member
  alone.AppendMetrics(alone.Join(config_), &out->values);
}

AgentStatus CrowdHuman::Status() const {
  const bool has_goal = !config_.cycle && !config_.goals_m.empty();
  AgentStatus s{.has_goal = has_goal, .done = crowd_ && crowd_->done(member_)};
  if (crowd_) s.state = crowd_->state(member_);
  if (has_goal) s.destination = config_.goals_m.back();
  return s;
}

}  // namespace hrisim
