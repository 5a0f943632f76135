// Local planner and plan execution (issue 4): conflict geometry, velocity modes, and the
// orderings of E1, E2 and E5 on small trial counts (real MuJoCo trials).
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "batch/sweep.h"
#include "sim/trial.h"
#include "fixture.h"
#include "execution/conflict.h"
#include "common/geometry.h"
#include "execution/velocity_modes/velocity_mode.h"
#include "execution/velocity_modes/registry.h"
#include "execution/plan_execution.h"
#include "planning/social_planner.h"

namespace hrisim {
namespace {

HumanEstimate Human(Vec2 p, Vec2 v = Vec2::Zero()) {
  HumanEstimate h;
  h.position_m = p;
  h.velocity_mps = v;
  h.radius_m = 0.25;
  return h;
}

const std::vector<Vec2> kLine{{0, 0}, {5, 0}};

TEST(Conflict, ImmediateOccupancyPathHasLengthL) {
  const std::vector<Vec2> t = ImmediateOccupancyPath(kLine, 1.2);
  EXPECT_NEAR(PathLength(t), 1.2, 1e-9);
  EXPECT_NEAR(t.back().x(), 1.2, 1e-9);
  EXPECT_NEAR(PathLength(ImmediateOccupancyPath({{0, 0}, {0.5, 0}}, 1.2)), 0.5, 1e-9);  // short path
}

TEST(Conflict, DiscIntersectsAreaOfConflict) {
  const std::vector<Vec2> t = ImmediateOccupancyPath(kLine, 1.2);
  EXPECT_TRUE(InConflict(t, 0.26, {1.0, 0.5}, 0.25));  // 0.5 < 0.26 + 0.25
  EXPECT_FALSE(InConflict(t, 0.26, {1.0, 0.52}, 0.25));
  EXPECT_FALSE(InConflict(t, 0.26, {2.0, 0.0}, 0.25));  // beyond l = 1.2 (+ radii)
  EXPECT_TRUE(InConflict(t, 0.26, {1.6, 0.0}, 0.25));   // 0.4 from the end of T_l
}

TEST(Conflict, ClassifiesGoalPathAndPotentialFuture) {
  ConflictConfig c;
  const std::vector<HumanEstimate> on_path{Human({1.0, 0.1})};
  EXPECT_EQ(ClassifyConflict(kLine, {5, 0}, 0.26, on_path, c).kind, ConflictKind::kPath);
  // An occupied goal far away is not yet a conflict; near, it is.
  const std::vector<HumanEstimate> at_goal{Human({5.0, 0.0})};
  EXPECT_EQ(ClassifyConflict(kLine, {5, 0}, 0.26, at_goal, c).kind, ConflictKind::kNone);
  EXPECT_EQ(ClassifyConflict({{4, 0}, {5, 0}}, {5, 0}, 0.26, at_goal, c).kind, ConflictKind::kGoal);
  // Walking towards the occupancy path from the side: a potential future conflict.
  const std::vector<HumanEstimate> coming{Human({0.8, 1.5}, {0, -0.5})};
  EXPECT_EQ(ClassifyConflict(kLine, {5, 0}, 0.26, coming, c).kind, ConflictKind::kPotentialFuture);
  const std::vector<HumanEstimate> leaving{Human({0.8, 1.5}, {0, 0.5})};
  EXPECT_EQ(ClassifyConflict(kLine, {5, 0}, 0.26, leaving, c).kind, ConflictKind::kNone);
}

std::unique_ptr<VelocityMode> Mode(const std::string& yaml) {
  return PrepareVelocityMode(ParseYamlString(yaml, "test.yaml"))();
}

// The start times of one robot's periodic plans on an empty 20 m strip, driving towards a goal
// it does not reach in `duration_s` (docs/models.md#plan-execution: the replan clock).
std::vector<double> PlanStarts(ReplanClock clock, uint64_t seed, double duration_s) {
  ExecutionConfig config;
  config.latency_mean_s = 0.3;
  config.latency_jitter_s = 0.1;
  config.replan_clock = clock;
  auto grid = std::make_shared<const OccupancyGrid>(MakeEmptyGrid({0, -1}, {20, 1}, 0.15));
  const ConfigNode params =
      ParseYamlString("{cost_model: optimistic, safe_cost_model: static, planner: astar}", "t.yaml");
  const CostModelContext context{kB21Radius_m};
  const SocialPlannerMaker optimistic = PrepareSocialPlanner(params["cost_model"], params["planner"], context);
  const SocialPlannerMaker safe = PrepareSocialPlanner(params["safe_cost_model"], params["planner"], context);
  PlanExecutor executor(config, grid, optimistic(), safe(), Mode("none"));
  executor.Reset(seed, {19.5, 0.0});
  std::vector<double> starts;
  ExecutionInput in;
  in.pose = {0.5, 0.0, 0.0};
  for (int tick = 0; tick * 0.05 <= duration_s; ++tick) {  // the 20 Hz control loop
    in.t_s = tick * 0.05;
    const int before = executor.stats().plans;
    executor.Step(in);
    if (executor.stats().plans > before) starts.push_back(in.t_s);
  }
  return starts;
}

TEST(PlanExecution, FixedReplanClockKeepsTwoRobotsInLockstep) {
  // Whatever each plan took, both robots start planning at 0, 1, 2, … s: they look at the world
  // at the same instants for the whole trial (E2a's A and B, docs/models.md#plan-execution).
  const std::vector<double> a = PlanStarts(ReplanClock::kFixed, 1, 30.0);
  const std::vector<double> b = PlanStarts(ReplanClock::kFixed, 2, 30.0);
  ASSERT_EQ(a.size(), 31u);
  EXPECT_EQ(a, b);
}

TEST(PlanExecution, AfterPlanClockDriftsWithEachPlansComputationTime) {
  const std::vector<double> a = PlanStarts(ReplanClock::kAfterPlan, 1, 100.0);
  const std::vector<double> b = PlanStarts(ReplanClock::kAfterPlan, 2, 100.0);
  // One plan per second on average (the latency's mean is idled away, not added)...
  for (const std::vector<double>* s : {&a, &b}) {
    ASSERT_GE(s->size(), 90u);
    EXPECT_NEAR((s->back() - s->front()) / static_cast<double>(s->size() - 1), 1.0, 0.05);
  }
  // ...but each plan's own time shifts every later start: the two clocks drift apart (a random
  // walk of sd 0.1 s · √(2n): ≈ 1.4 s after 100 plans), by more than a control tick.
  ASSERT_EQ(a.front(), b.front());
  double max_offset_s = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    max_offset_s = std::max(max_offset_s, std::abs(a[k] - b[k]));
  EXPECT_GT(max_offset_s, 0.2);
}

TEST(Conflict, PlanPassingSideIsRelativeToTheNearestMovingHuman) {
  HumanEstimate walker;
  walker.position_m = {1.5, 3.0};
  walker.velocity_mps = {0.0, -0.2};  // walking −y: "in front" is below it
  const std::vector<Vec2> straight = {{0.0, 2.4}, {3.5, 2.4}};
  const std::vector<Vec2> over = {{0.0, 2.4}, {1.5, 3.8}, {3.5, 2.4}};
  const std::vector<Vec2> parallel = {{0.0, 2.4}, {0.0, 0.4}};
  std::vector<HumanEstimate> humans = {walker};
  EXPECT_EQ(PlanPassingSide(straight, humans), PassingSide::kFront);
  EXPECT_EQ(PlanPassingSide(over, humans), PassingSide::kBehind);
  EXPECT_EQ(PlanPassingSide(parallel, humans), PassingSide::kNone);
  HumanEstimate standing = walker;
  standing.velocity_mps = Vec2::Zero();
  EXPECT_EQ(PlanPassingSide(straight, std::vector<HumanEstimate>{standing}), PassingSide::kNone);
  // A farther walker does not count; the nearest moving one does.
  HumanEstimate far = walker;
  far.position_m = {3.0, 0.0};
  far.velocity_mps = {0.0, 0.2};
  humans = {far, walker};
  EXPECT_EQ(PlanPassingSide(over, humans), PassingSide::kBehind);
}

TEST(VelocityModes, StopInFrontStopsOnlyForHumansAhead) {
  auto mode = Mode("{type: stop_in_front}");
  VelocityInput in;
  in.pose = {0, 0, 0};
  in.max_speed_mps = 0.5;
  in.remaining_m = &kLine;
  std::vector<HumanEstimate> h{Human({0.9, 0.2})};
  in.humans = h;
  EXPECT_EQ(mode->SpeedLimit(in), 0.0);
  h[0].position_m = {-0.9, 0.0};  // behind
  EXPECT_EQ(mode->SpeedLimit(in), 0.5);
  h[0].position_m = {1.1, 0.0};  // beyond 1 m
  EXPECT_EQ(mode->SpeedLimit(in), 0.5);
}

TEST(VelocityModes, ProjectionSlowsForACrossingHuman) {
  auto mode = Mode("{type: projection}");
  VelocityInput in;
  in.pose = {0, 0, 0};
  in.max_speed_mps = 0.2;
  in.speed_mps = 0.2;
  in.remaining_m = &kLine;
  std::vector<HumanEstimate> h{Human({0.8, 2.0}, {0, -0.5})};  // reaches the line in 4 s, where the robot would be
  in.humans = h;
  const double v = mode->SpeedLimit(in);
  EXPECT_LT(v, 0.2);
  h[0].velocity_mps = {0, 0.5};  // walking away
  EXPECT_EQ(mode->SpeedLimit(in), 0.2);
}

// A robot on a straight path approaching the path of a human crossing at 90°, integrated
// kinematically at 20 Hz: keep_distance brakes before the crossing, waits, restarts after the
// human has passed, and never re-accelerates while braking or waiting (Fig 3.26).
TEST(VelocityModes, KeepDistanceBrakesWaitsRestartsWithoutReacceleration) {
  auto mode = Mode("{type: keep_distance, min_distance_m: 1.3}");
  const std::vector<Vec2> path{{0, 0}, {8, 0}};
  const double dt = 0.05, accel = 0.5, vmax = 0.5;
  double s = 0.0, v = 0.0, command = 0.0, min_dist = 1e9;
  // Slow (0.4 m/s) and close: slowing down is not enough, the robot has to wait for it.
  Vec2 human{2.5, -2.0};
  const Vec2 human_v{0.0, 0.4};
  std::vector<VelocityPhase> phases;
  std::vector<double> limits;
  std::string trace;
  for (double t = 0; t < 40 && s < 7.9; t += dt) {
    const std::vector<Vec2> remaining = SubPath(path, s, 8.0);
    VelocityInput in;
    in.pose = {s, 0, 0};
    in.speed_mps = v;
    in.command_mps = command;
    in.max_speed_mps = vmax;
    in.max_accel_mps2 = accel;
    in.remaining_m = &remaining;
    const std::vector<HumanEstimate> hs{Human(human, human_v)};
    in.humans = hs;
    command = mode->SpeedLimit(in);
    phases.push_back(mode->phase());
    limits.push_back(command);
    trace += fmt::format("t={:.2f} s={:.2f} v={:.3f} lim={:.3f} {} h=({:.2f},{:.2f})\n", t, s, v, command,
                         VelocityPhaseName(mode->phase()), human.x(), human.y());
    v += std::clamp(command - v, -accel * dt, accel * dt);
    s += v * dt;
    human += human_v * dt;
    min_dist = std::min(min_dist, (human - Vec2(s, 0)).norm());
  }
  std::map<VelocityPhase, int> seen;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    ++seen[phases[k]];
    if (k > 0 && phases[k] == VelocityPhase::kBrake && phases[k - 1] == VelocityPhase::kBrake) {
      EXPECT_LE(limits[k], limits[k - 1] + 1e-12) << "re-acceleration while braking at step " << k;
    }
    if (phases[k] == VelocityPhase::kWait) {
      EXPECT_EQ(limits[k], 0.0);
    }
  }
  EXPECT_GT(seen[VelocityPhase::kBrake], 0);
  EXPECT_GT(seen[VelocityPhase::kWait], 0) << trace;
  EXPECT_GT(seen[VelocityPhase::kRestart], 0);
  EXPECT_GE(min_dist, 1.2);
  EXPECT_GT(s, 7.8);  // and it got there
}

// --- orderings on real trials (small counts; the acceptance numbers come from full runs) ---

struct VariantStats {
  std::vector<TrialResult> trials;
  double Median(const std::function<double(const TrialResult&)>& f) const {
    std::vector<double> v;
    for (const auto& t : trials) v.push_back(f(t));
    std::sort(v.begin(), v.end());
    return v.empty() ? NAN : v[v.size() / 2];
  }
  int Count(TrialOutcome outcome) const {
    int n = 0;
    for (const auto& t : trials) n += t.outcome == outcome;
    return n;
  }
};

std::map<std::string, VariantStats> RunVariants(const std::string& file, int trials) {
  const Sweep sweep = LoadSweep(test::SourceDir() + "/scenarios/" + file);
  std::map<std::string, VariantStats> out;
  for (const SweepConfiguration& c : sweep.configurations)
    for (int r = 0; r < trials; ++r)
      out[c.variant].trials.push_back(RunTrial(c.scenario, TrialSeed(c.scenario.seed, c.variant, c.point_text, r)));
  return out;
}

double Ttg(const TrialResult& r) { return r.agents[0].time_to_goal_s; }

TEST(Orderings, E1ContextGoesStraightAndArrivesBeforeStatic) {
  auto v = RunVariants("e1-crossing.yaml", 3);
  EXPECT_EQ(v["static"].Count(TrialOutcome::kSuccess), 3);
  EXPECT_EQ(v["context"].Count(TrialOutcome::kSuccess), 3);
  EXPECT_LT(v["context"].Median(Ttg), v["static"].Median(Ttg));
  EXPECT_LT(v["context"].Median([](auto& r) { return r.agents[0].motion.max_lateral_deviation_m; }), 0.1);
  EXPECT_GT(v["static"].Median([](auto& r) { return r.agents[0].motion.max_lateral_deviation_m; }), 0.3);
  EXPECT_GT(v["context"].Median([](auto& r) { return r.agents[0].motion.alpha_min_deg; }), 75.0);
  EXPECT_LT(v["context"].Median([](auto& r) { return r.agents[0].motion.alpha_max_deg; }), 105.0);
  // Static swerves, then switches: its plans change; ContextCost's do not.
  EXPECT_GE(v["static"].Median([](auto& r) { return r.agents[0].extra[2].second; }), 2.0);  // plan_changes
  EXPECT_EQ(v["context"].Median([](auto& r) { return r.agents[0].extra[2].second; }), 0.0);
  // Fig 3.17/3.18 at the thesis' size: first in front, last behind, ≈ 40 s (Fig 3.23).
  auto extra = [](const std::string& name) {
    return [name](const TrialResult& r) {
      for (const auto& [k, x] : r.agents[0].extra)
        if (k == name) return static_cast<double>(x);
      return static_cast<double>(NAN);
    };
  };
  EXPECT_EQ(v["static"].Median(extra("first_plan_front")), 1.0);
  EXPECT_EQ(v["static"].Median(extra("last_plan_behind")), 1.0);
  EXPECT_GT(v["static"].Median(extra("plans_front")), 5.0) << "growing detours in front, replanned at 1 Hz";
  EXPECT_GT(v["static"].Median(Ttg), 34.0);
  EXPECT_LT(v["static"].Median(Ttg), 46.0);
}

TEST(Orderings, E5ContextKeepsItsDistanceAndDoesNotRotate) {
  auto v = RunVariants("e5-lab-crossing.yaml", 4);
  auto rotation = [](const TrialResult& r) { return r.agents[0].motion.total_rotation_rad; };
  auto min_dist = [](const TrialResult& r) { return r.agents[0].min_distance_m[1]; };
  EXPECT_LT(v["context"].Median(rotation), v["static"].Median(rotation));
  EXPECT_LT(v["context"].Median(rotation), 0.3);
  EXPECT_GT(v["context"].Median(min_dist), v["static"].Median(min_dist));
  EXPECT_GT(v["context"].Median(min_dist), 1.1);
}

TEST(Orderings, E2CorridorPredictiveDeadlocksLessThanOptimistic) {
  auto v = RunVariants("e2a-corridor.yaml", 3);
  EXPECT_GT(v["A"].Count(TrialOutcome::kDeadlock), v["C"].Count(TrialOutcome::kDeadlock));
}

}  // namespace
}  // namespace hrisim
