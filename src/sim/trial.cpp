#include "sim/trial.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/core.h>

#include "world/mujoco_errors.h"

namespace hrisim {

namespace {

MotionMetrics MakeMotionMetrics(const Scenario& s, const std::vector<std::unique_ptr<Agent>>& agents) {
  MotionMetricsConfig c;
  c.stop_speed_mps = s.timing.stop_speed_mps;
  std::vector<Vec2> starts, goals;
  const Vec2 none(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    starts.push_back(s.world->config().agents[i].start.position());
    if (!s.agents[i].goals.empty())
      goals.push_back(s.agents[i].goals.back().position());
    else
      goals.push_back(agents[i]->Status().destination.value_or(none));
  }
  return MotionMetrics(c, starts, goals);
}

// More people than trials.csv gives columns of their own (docs/crowds.md#columns).
bool IsCrowd(const Scenario& s) {
  std::size_t humans = 0;
  for (const AgentConfig& a : s.agents) humans += a.kind == AgentKind::kHuman;
  return humans > kPairColumnsMaxHumans;
}

bool Culls(const Scenario& s) { return s.timing.cull_distant_people && IsCrowd(s); }

// The Verlet list's skin (Trial::UpdateNearPairs): wider lists fewer rebuilds, each step tests
// more pairs; 0.5 m is ≈ 0.2 s of walking between rebuilds at 0.5 people per m² (performance
// only: every overlap is found whatever its value).
constexpr double kOverlapSkin_m = 0.5;

// √d2 < the sum of radii, decided without the root when d2 is clearly larger.
bool Overlap(double d2, double together_m) {
  return d2 <= 1.0000001 * together_m * together_m && std::sqrt(d2) < together_m;
}

}  // namespace

void StandardMetrics(const Scenario& s, std::size_t i, AgentResult* a) {
  const ReferencePath& ref = s.agents[i].reference;
  a->collision = a->collisions > 0 || a->radius_overlaps > 0 ? 1.0 : 0.0;
  a->shortest_path_m = ref.length_m;
  if (a->outcome != AgentOutcome::kNoGoal) a->success = a->outcome == AgentOutcome::kReached && a->collision == 0.0;
  if (a->outcome == AgentOutcome::kReached && !std::isnan(ref.length_m))
    a->path_efficiency = ref.length_m > 0 ? ref.length_m / std::max(a->path_length_m, ref.length_m) : 1.0;
  if (!std::isnan(a->success) && !std::isnan(ref.length_m)) a->spl = a->success > 0 ? a->path_efficiency : 0.0;
  if (!std::isnan(ref.rotation_rad))
    a->path_irregularity_rad = std::max(0.0, a->motion.total_rotation_rad - ref.rotation_rad);
  if (s.agents[i].kind == AgentKind::kRobot)
    for (std::size_t j = 0; j < s.agents.size(); ++j)
      if (j != i && s.agents[j].kind == AgentKind::kHuman)
        a->min_distance_to_humans_m = std::isnan(a->min_distance_to_humans_m)
                                          ? a->min_distance_m[j]
                                          : std::min(a->min_distance_to_humans_m, a->min_distance_m[j]);
}

Trial::Trial(const Scenario& scenario, uint64_t seed, TrialOptions options)
    : scenario_(scenario),
      sleep_(*scenario.world, SleepConfig{.enabled = scenario.timing.sleeping_items, .copy_model = Culls(scenario)}),
      m_(sleep_.model()),
      stepper_(m_, scenario.timing.integrator),
      seed_(seed),
      options_(options),
      agents_(BuildAgents(scenario, options.objects)),
      motion_(MakeMotionMetrics(scenario, agents_)) {
  InstallMujocoHandlers();
  if (Culls(scenario)) culling_ = std::make_unique<PersonCulling>(*scenario.world, sleep_.own_model());
  d_ = mj_makeData(m_);
  mj_resetData(m_, d_);
  motion_every_steps_ = std::max(1L, std::lround(motion_.period_s() / m_->opt.timestep));
  motion_sample_.resize(agents_.size());
  status_.resize(agents_.size());
  const std::size_t n = agents_.size();
  const auto& handles = scenario.world->agents();
  perception_.agents.resize(n);
  // Each group name its number, in the order the names first appear (AgentView::group).
  std::vector<std::string> group_names;
  group_of_agent_.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string name = agents_[i]->group_name();
    if (name.empty()) continue;
    auto it = std::find(group_names.begin(), group_names.end(), name);
    if (it == group_names.end()) it = group_names.insert(group_names.end(), name);
    group_of_agent_[i] = static_cast<int>(it - group_names.begin());
  }
  poses_.resize(n);
  velocities_.assign(n, Vec2::Zero());
  results_.resize(n);
  progress_anchor_.resize(n);
  progress_anchor_t_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (scenario.agents[i].kind != AgentKind::kHuman) robots_.push_back(i);
  using PairDistances = TimingConfig::PairDistances;
  const PairDistances pairs = scenario.timing.pair_distances;
  all_pair_distances_ = pairs == PairDistances::kAll || (pairs == PairDistances::kAuto && !IsCrowd(scenario));
  min_distance2_m2_.assign(n * n, std::numeric_limits<double>::infinity());
  if (all_pair_distances_) {
    overlapping_.assign(n * n, 0);
  } else {
    // Two people's pair is not measured: NaN, not infinity (infinity: never both present).
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (scenario.agents[i].kind == AgentKind::kHuman && scenario.agents[j].kind == AgentKind::kHuman)
          min_distance2_m2_[i * n + j] = std::numeric_limits<double>::quiet_NaN();
    double largest_m = 0;
    for (const AgentHandle& h : handles) largest_m = std::max(largest_m, h.radius_m);
    // Every overlap is closer than the sum of two radii; the margin keeps the grid's own d² test
    // from dropping a pair the overlap test below would count.
    overlap_reach_m_ = std::max(2.0 * largest_m * 1.001, 1e-3);
  }
  path_checks_.resize(n);
  freezing_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Each agent's own stream, from the trial's seed and its name: reordering, adding or
    // removing an agent does not change another's draws (docs/architecture.md).
    Rng agent_rng(MixSeed(seed_, Fnv1a64(scenario.agents[i].name)));
    agents_[i]->Reset(agent_rng);
    const double steps = agents_[i]->control_period_s() / m_->opt.timestep;
    const long every = std::max(1L, std::lround(steps));
    control_every_steps_.push_back(every);
    // A stream of its own (the name plus a suffix), so switching the jitter on leaves every
    // other draw of the agent unchanged.
    long phase = 0;
    if (scenario.timing.control_phase_jitter) {
      Rng clock_rng(MixSeed(seed_, Fnv1a64(scenario.agents[i].name + "/control_phase")));
      phase = std::min(every - 1, static_cast<long>(clock_rng.Uniform(0.0, every)));
    }
    control_phase_steps_.push_back(phase);
    perception_.agents[i].radius_m = handles[i].radius_m;
    if (scenario.agents[i].path_grid)
      path_checks_[i] = std::make_unique<PathCheck>(scenario.agents[i].path_grid, handles[i].radius_m);
    perception_.agents[i].is_human = scenario.agents[i].kind == AgentKind::kHuman;
    results_[i].name = handles[i].name;
    results_[i].min_distance_m.assign(n, std::numeric_limits<double>::infinity());
    results_[i].min_distance_m[i] = std::numeric_limits<double>::quiet_NaN();
  }
  // Humans take their script pose before anything is observed.
  for (std::size_t i = 0; i < n; ++i) agents_[i]->Actuate(d_, 0.0, m_->opt.timestep);
  mj_forward(m_, d_);
  ReadStatus();
  present_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    poses_[i] = ReadAgentPose(handles[i], d_);
    progress_anchor_[i] = poses_[i].position();
    present_[i] = status_[i].present;
  }
  UpdateMetrics();
  SampleMotion();
  if (options_.record_trajectory) Record();
  // A goal the static map proves unreachable ends the trial before its first step.
  for (const AgentConfig& a : scenario.agents)
    if (!a.unreachable.empty()) {
      outcome_ = TrialOutcome::kNoPath;
      message_ = a.unreachable;
      break;
    }
  // Outside planners start their trial (docs/external-planners.md): a failure is this trial's error.
  const TrialInfo info{scenario.name, seed_};
  for (std::size_t i = 0; i < n && !outcome_; ++i) {
    try {
      agents_[i]->Begin(info);
    } catch (const std::exception& e) {
      Fail(i, e.what());
    }
  }
  if (outcome_) NotifyEnd();
}

void Trial::Fail(std::size_t agent, const std::string& what) {
  outcome_ = TrialOutcome::kError;
  message_ = fmt::format("trial {} seed {}, step {} (t={:.3f} s), agent {}: {}", scenario_.name, seed_, steps_,
                         d_->time, scenario_.agents[agent].name, what);
}

void Trial::NotifyEnd() {
  const std::string_view outcome = TrialOutcomeName(outcome_.value_or(TrialOutcome::kError));
  for (auto& a : agents_) {
    try {
      a->End(outcome);
    } catch (const std::exception&) {
      // The trial's outcome stands; a planner that fails to hear its end is replaced next trial.
    }
  }
}

void Trial::SampleMotion() {
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    motion_sample_[i].pose = poses_[i];
    motion_sample_[i].is_human = scenario_.agents[i].kind == AgentKind::kHuman;
    motion_sample_[i].goal_open = status_[i].has_goal && !status_[i].done;
    motion_sample_[i].has_goal = status_[i].has_goal;
    motion_sample_[i].radius_m = perception_.agents[i].radius_m;
  }
  motion_.Sample(d_->time, motion_sample_);
}

void Trial::ReadStatus() {
  state_since_s_.resize(agents_.size(), d_->time);
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AgentStatus before = status_[i];
    status_[i] = agents_[i]->Status();
    const AgentStatus& now = status_[i];
    if (std::strcmp(before.state, now.state) != 0 || std::strcmp(before.velocity_phase, now.velocity_phase) != 0 ||
        before.waiting_for != now.waiting_for)
      state_since_s_[i] = d_->time;
  }
}

Trial::~Trial() {
  if (d_) mj_deleteData(d_);
}

double Trial::time_s() const { return d_->time; }

void Trial::Perceive() {
  perception_.t_s = d_->time;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    perception_.agents[i].pose = poses_[i];
    perception_.agents[i].velocity_mps = velocities_[i];
    perception_.agents[i].group = present_[i] ? group_of_agent_[i] : -1;  // an absent mate walks with no one
  }
}

bool Trial::Step() {
  if (finished()) return false;
  const double dt = m_->opt.timestep;
  bool perceived = false;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (steps_ % control_every_steps_[i] != control_phase_steps_[i]) continue;
    if (!perceived) Perceive();
    perceived = true;
    perception_.self = static_cast<int>(i);
    try {
      agents_[i]->Control(perception_);
    } catch (const std::exception& e) {  // a controller's failure ends this trial, not the sweep
      Fail(i, e.what());
      NotifyEnd();
      return false;
    }
  }
  // Kinematic bodies take the pose of the step's end, so a pose read after mj_step is exact.
  for (auto& a : agents_) a->Actuate(d_, d_->time + dt, dt);
  if (culling_) culling_->BeforeStep(d_);
  sleep_.BeforeStep(d_);
  stepper_.Step(d_);
  sleep_.AfterStep(d_);
  ++steps_;
  ReadStatus();

  const auto& handles = scenario_.world->agents();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const Pose2 p = ReadAgentPose(handles[i], d_);
    // Appearing or leaving is no motion: an absent agent's body is parked out of the world
    // (docs/recordings.md#absent-people), so it has no velocity and walks no path.
    const bool present = status_[i].present;
    // A crowd member wrapping round a periodic band moved by the nearest image of its jump
    // (docs/crowds.md#periodic-corridor); without a band, and inside it, the plain difference.
    const Vec2 delta =
        present && present_[i] ? scenario_.periodic.MinImage(p.position() - poses_[i].position()) : Vec2::Zero();
    present_[i] = present;
    velocities_[i] = delta / dt;
    results_[i].path_length_m += delta.norm();
    poses_[i] = p;
  }
  UpdateMetrics();
  CountContacts();
  if (steps_ % motion_every_steps_ == 0) SampleMotion();
  if (options_.record_trajectory && d_->time + 1e-9 >= next_record_s_) Record();
  CheckEnd();
  if (finished()) {
    AttributeEnd();
    NotifyEnd();
  }
  return !finished();
}

void Trial::RunUntil(double t_s) {
  while (!finished() && d_->time + 0.5 * m_->opt.timestep < t_s) Step();
}

void Trial::UpdateAllPairs() {
  const std::size_t n = agents_.size();
  for (std::size_t i = 0; i < n; ++i) {
    // Every pair on every step, row by row through contiguous memory (n = 1,000 is 500,000 pairs
    // a step); the square root only where the sum of radii is near.
    if (!present_[i]) continue;
    AgentResult& r = results_[i];
    const Vec2 p = poses_[i].position();
    const double radius_m = perception_.agents[i].radius_m;
    double* min2 = &min_distance2_m2_[i * n];
    uint8_t* was = &overlapping_[i * n];
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!present_[j]) continue;  // an absent agent is out of the world
      const double d2 = (p - poses_[j].position()).squaredNorm();
      min2[j] = std::min(min2[j], d2);
      const bool overlap = Overlap(d2, radius_m + perception_.agents[j].radius_m);
      if (overlap && !was[j]) ++r.radius_overlaps, ++results_[j].radius_overlaps;
      was[j] = overlap;
    }
  }
}

void Trial::UpdateNearPairs() {
  const std::size_t n = agents_.size();
  // The robots' rows: every pair with a robot in it (n per robot, not n²/2).
  for (const std::size_t k : robots_) {
    if (!present_[k]) continue;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == k || !present_[j]) continue;
      if (j < k && scenario_.agents[j].kind != AgentKind::kHuman) continue;  // in j's row
      const std::size_t a = std::min(j, k), b = std::max(j, k);
      const double d2 = (poses_[a].position() - poses_[b].position()).squaredNorm();
      double& min2 = min_distance2_m2_[a * n + b];
      min2 = std::min(min2, d2);
    }
  }
  // Overlaps of every pair, as UpdateAllPairs counts them: an onset where a pair of present
  // agents overlaps now and did not after the last step; a pair with an absent agent keeps its
  // state until both are back. A pair overlapping now is closer than overlap_reach_m_, so while
  // no agent has moved half the skin since the candidates were listed, it is among them.
  bool rebuild = !candidates_valid_ || candidates_present_ != present_;
  const double half_skin2 = 0.25 * kOverlapSkin_m * kOverlapSkin_m;
  for (std::size_t i = 0; i < n && !rebuild; ++i)
    rebuild = present_[i] && (poses_[i].position() - candidates_at_[i]).squaredNorm() > half_skin2;
  if (rebuild) {
    grid_points_.clear();
    grid_agent_.clear();
    candidates_at_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      candidates_at_[i] = poses_[i].position();
      if (present_[i]) grid_points_.push_back(poses_[i].position()), grid_agent_.push_back(i);
    }
    candidates_present_ = present_;
    candidates_valid_ = true;
    const double listed_m = overlap_reach_m_ + kOverlapSkin_m;
    overlap_grid_.Rebuild(grid_points_, listed_m);
    overlap_candidates_.clear();
    for (std::size_t a = 0; a < grid_points_.size(); ++a) {
      overlap_grid_.Query(grid_points_[a], listed_m, &near_);
      const std::size_t i = grid_agent_[a];
      for (const int b : near_)
        if (grid_agent_[b] > i) overlap_candidates_.push_back(i * n + grid_agent_[b]);
    }
  }
  overlap_now_.clear();
  for (const std::size_t k : overlap_candidates_) {
    const std::size_t i = k / n, j = k % n;
    const double d2 = (poses_[i].position() - poses_[j].position()).squaredNorm();
    if (Overlap(d2, perception_.agents[i].radius_m + perception_.agents[j].radius_m)) overlap_now_.push_back(k);
  }
  for (const std::size_t k : overlap_pairs_)
    if (!present_[k / n] || !present_[k % n]) overlap_now_.push_back(k);
  std::sort(overlap_now_.begin(), overlap_now_.end());
  for (const std::size_t k : overlap_now_)
    if (!std::binary_search(overlap_pairs_.begin(), overlap_pairs_.end(), k))
      ++results_[k / n].radius_overlaps, ++results_[k % n].radius_overlaps;
  overlap_pairs_.swap(overlap_now_);
}

void Trial::UpdateMetrics() {
  const std::size_t n = agents_.size();
  const double dt = steps_ > 0 ? m_->opt.timestep : 0.0;
  if (all_pair_distances_)
    UpdateAllPairs();
  else
    UpdateNearPairs();
  for (std::size_t i = 0; i < n; ++i) {
    AgentResult& r = results_[i];
    const AgentStatus& status = status_[i];
    const bool open = status.has_goal && !status.done;
    const bool standing = open && velocities_[i].norm() < scenario_.timing.stop_speed_mps;
    if (standing) r.stopped_time_s += dt;
    if (path_checks_[i]) freezing_[i].Observe(d_->time, dt, standing, [&] { return PathExistsNow(i); });
    if (status.has_goal && status.done && std::isnan(r.time_to_goal_s)) r.time_to_goal_s = d_->time;
  }
}

bool Trial::PathExistsNow(std::size_t robot) {
  others_.clear();
  for (std::size_t j = 0; j < agents_.size(); ++j)
    if (j != robot && present_[j])
      others_.push_back({.position_m = poses_[j].position(), .radius_m = perception_.agents[j].radius_m});
  return path_checks_[robot]->PathExists(poses_[robot].position(), scenario_.agents[robot].goals.back().position(),
                                         others_);
}

void Trial::AttributeEnd() {
  if (outcome_ != TrialOutcome::kDeadlock && outcome_ != TrialOutcome::kTimeout) return;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const bool stood = motion_.Stalled(i);
    if (stood) standing_at_end_.push_back(scenario_.agents[i].name);
    if (path_checks_[i]) results_[i].frozen_at_end = stood && PathExistsNow(i) ? 1.0 : 0.0;
  }
  if (message_.empty()) {
    message_ = UnfinishedAgents();
    const std::string warnings = DescribeWarnings(d_);
    if (!warnings.empty()) message_ += "; " + warnings;
  }
}

std::string Trial::UnfinishedAgents() const {
  std::string out = fmt::format("{} at t={:.1f} s:", TrialOutcomeName(*outcome_), d_->time);
  bool any = false;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AgentStatus& s = status_[i];
    if (!s.has_goal || s.done) continue;
    const bool robot = scenario_.agents[i].kind == AgentKind::kRobot;
    const Vec2 p = poses_[i].position();
    // The plan executor's states in words (Fig 3.9, docs/metrics.md#outcome-messages); other
    // agents' states as they name them, or their motion when they name none.
    std::string state = s.state;
    if (robot && state == "idle") state = "no plan";
    if (robot && state == "safe") state = "safe hold";
    if (state.empty()) state = velocities_[i].norm() < scenario_.timing.stop_speed_mps ? "standing" : "walking";
    if (s.waiting_for >= 0 && s.waiting_for < static_cast<int>(agents_.size()))
      state += " for " + scenario_.agents[s.waiting_for].name;
    if (state == "moving" && *s.velocity_phase && std::strcmp(s.velocity_phase, "cruise") != 0)
      state += fmt::format(" (velocity mode: {})", s.velocity_phase);
    out += fmt::format("{} {} at ({:.2f}, {:.2f}) {} for {:.1f} s", any ? ";" : "", scenario_.agents[i].name, p.x(),
                       p.y(), state, d_->time - state_since_s_[i]);
    if (robot) out += fmt::format(", no progress for {:.1f} s", d_->time - progress_anchor_t_[i]);
    any = true;
  }
  if (!any) out += " every agent with a goal reached it";
  return out;
}

void Trial::CountContacts() {
  const std::size_t n = agents_.size();
  const std::vector<int>& owner = scenario_.world->geom_agent();
  // The touching pairs as sorted indices ia · (n + 1) + ib (ia < ib, slot n = static geometry):
  // a step costs its contacts, not the (n + 1)² pairs (2,000 people: 4 million).
  touching_.clear();
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    if (con.dist > 0) continue;
    int a = owner[con.geom1], b = owner[con.geom2];
    if (a == -2 || b == -2) continue;  // items are handled by tasks, not collisions
    if (a == b) continue;
    // The floor is where robots stand, not an obstacle.
    if ((a == -1 && m_->geom_type[con.geom1] == mjGEOM_PLANE) || (b == -1 && m_->geom_type[con.geom2] == mjGEOM_PLANE))
      continue;
    const std::size_t ia = a < 0 ? n : static_cast<std::size_t>(a);
    const std::size_t ib = b < 0 ? n : static_cast<std::size_t>(b);
    touching_.push_back(std::min(ia, ib) * (n + 1) + std::max(ia, ib));
  }
  std::sort(touching_.begin(), touching_.end());
  touching_.erase(std::unique(touching_.begin(), touching_.end()), touching_.end());
  for (const std::size_t k : touching_)
    if (!std::binary_search(in_contact_.begin(), in_contact_.end(), k)) {  // an onset
      const std::size_t ia = k / (n + 1), ib = k % (n + 1);
      ++results_[ia].collisions;
      if (ib < n) ++results_[ib].collisions;
    }
  in_contact_.swap(touching_);
}

void Trial::Record() {
  TrajectorySample s;
  s.t_s = d_->time;
  s.poses = poses_;
  // The mean speed since the previous sample (path walked over the time), not the last physics
  // step's: a one-step difference turns the walking model's last step onto its goal (up to
  // goal_tolerance_m) into 25 m/s when that step is a sampled one
  // (docs/results-browser.md#what-the-time-series-record-for-it).
  const double since_s = trajectory_.empty() ? 0.0 : s.t_s - trajectory_.back().t_s;
  recorded_path_m_.resize(agents_.size(), 0.0);
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const double walked_m = results_[i].path_length_m - recorded_path_m_[i];
    s.speeds_mps.push_back(since_s > 0 ? walked_m / since_s : velocities_[i].norm());
    recorded_path_m_[i] = results_[i].path_length_m;
  }
  recorded_plan_id_.resize(agents_.size(), -1);
  recorded_intent_id_.resize(agents_.size(), -1);
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AgentStatus& a = status_[i];
    s.plan_ids.push_back(a.plan_id);
    s.states.push_back(a.state);
    s.velocity_phases.push_back(a.velocity_phase);
    if (a.plan && a.plan_id != recorded_plan_id_[i] && (!a.plan->empty() || recorded_plan_id_[i] >= 0)) {
      s.new_plans.emplace_back(i, *a.plan);
      recorded_plan_id_[i] = a.plan_id;
    }
    if (a.intent && a.intent_id != recorded_intent_id_[i]) {
      s.new_intents.emplace_back(i, *a.intent);
      recorded_intent_id_[i] = a.intent_id;
    }
  }
  trajectory_.push_back(std::move(s));
  next_record_s_ += scenario_.timing.record_period_s;
}

void Trial::CheckEnd() {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
    if (d_->warning[w].number > 0) {
      outcome_ = TrialOutcome::kError;
      message_ = fmt::format("physics diverged at t={:.3f} s: {}", d_->time, DescribeWarnings(d_));
      return;
    }
  }
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (status_[i].failed) {
      outcome_ = TrialOutcome::kNoPath;
      message_ = fmt::format("{} gave up: no path to its goal (t={:.1f} s)", scenario_.agents[i].name, d_->time);
      return;
    }
  }
  bool any_goal = false, all_done = true, all_stuck = true, any_open_robot = false;
  const TimingConfig& timing = scenario_.timing;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (!status_[i].has_goal) continue;
    any_goal = true;
    all_done = all_done && status_[i].done;
    // Deadlock watches robots only: a scripted human's waiting is its script, not a deadlock.
    if (status_[i].done || scenario_.agents[i].kind != AgentKind::kRobot) continue;
    any_open_robot = true;
    if ((poses_[i].position() - progress_anchor_[i]).norm() > timing.deadlock_progress_m) {
      progress_anchor_[i] = poses_[i].position();
      progress_anchor_t_[i] = d_->time;
    }
    all_stuck = all_stuck && d_->time - progress_anchor_t_[i] >= timing.deadlock_window_s;
  }
  if (any_goal && all_done)
    outcome_ = TrialOutcome::kSuccess;
  else if (any_open_robot && all_stuck)
    outcome_ = TrialOutcome::kDeadlock;
  else if (d_->time >= timing.timeout_s - 0.5 * m_->opt.timestep)
    outcome_ = TrialOutcome::kTimeout;
}

TrialResult Trial::Result() const {
  TrialResult r;
  r.scenario = scenario_.name;
  r.seed = seed_;
  r.finished = outcome_.has_value();
  r.outcome = outcome_.value_or(TrialOutcome::kError);
  r.message = message_;
  if (r.message.empty()) r.message = DescribeWarnings(d_);
  r.sim_time_s = d_->time;
  r.steps = steps_;
  r.agents = results_;
  const std::size_t n = r.agents.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d2 = min_distance2_m2_[i * n + j];
      if (std::isinf(d2)) continue;  // never both present: stays infinite
      r.agents[i].min_distance_m[j] = r.agents[j].min_distance_m[i] = std::sqrt(d2);
    }
  r.standing_at_end = standing_at_end_;
  const std::vector<MotionSummary> motion = motion_.Summaries();
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    AgentResult& a = r.agents[i];
    a.motion = motion[i];
    if (path_checks_[i]) a.freezing_s = freezing_[i].freezing_s();
    AgentMetrics own;
    agents_[i]->AppendMetrics(&own);
    a.extra = std::move(own.values);
    a.extra_text = std::move(own.text);
    const AgentStatus status = agents_[i]->Status();  // after End, too
    r.final_plans.push_back(status.plan ? *status.plan : std::vector<Vec2>{});
    if (!status.has_goal)
      a.outcome = AgentOutcome::kNoGoal;
    else
      a.outcome = status.done ? AgentOutcome::kReached : AgentOutcome::kNotReached;
    StandardMetrics(scenario_, i, &a);
  }
  r.trajectory = trajectory_;
  return r;
}

void ApplyCounterfactual(const TrialResult& without, TrialResult* with) {
  if (with->outcome == TrialOutcome::kError || without.outcome == TrialOutcome::kError) return;
  for (AgentResult& a : with->agents)
    for (const AgentResult& b : without.agents) {
      if (a.name != b.name) continue;
      if (a.outcome == AgentOutcome::kReached && b.outcome == AgentOutcome::kReached)
        a.cf_extra_time_to_goal_s = a.time_to_goal_s - b.time_to_goal_s;
      a.cf_extra_path_length_m = a.path_length_m - b.path_length_m;
      a.cf_extra_rotation_rad = a.motion.total_rotation_rad - b.motion.total_rotation_rad;
      a.cf_min_speed_drop_mps = b.motion.min_walking_speed_mps - a.motion.min_walking_speed_mps;
    }
}

TrialResult RunTrial(const Scenario& scenario, uint64_t seed, TrialOptions options) {
  try {
    Trial trial(scenario, seed, options);
    while (trial.Step()) {
    }
    return trial.Result();
  } catch (const std::exception& e) {
    TrialResult r;
    r.scenario = scenario.name;
    r.seed = seed;
    r.outcome = TrialOutcome::kError;
    r.finished = true;
    r.message = e.what();
    return r;
  }
}

}  // namespace hrisim
