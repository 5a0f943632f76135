// The standard metric set (docs/metrics.md) on analytic trajectories with known values, the
// reference path on a grid with one known detour, and the counterfactual human cost on real
// trials: exactly 0 for a scripted human, > 0 for a walking human who gives way, exactly 0 for a
// walking human the robot never meets (the person's own draws are kept without the robot).
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "batch/runner.h"
#include "batch/sweep.h"
#include "fixture.h"
#include "results/trials_csv.h"
#include "sim/motion_metrics.h"
#include "sim/reference_path.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

constexpr double kDt = 0.1;
constexpr double kTol = 1e-9;

// Agent tracks as functions of time, sampled every kDt from t = 0 to t_end (inclusive).
struct Track {
  std::function<Vec2(double)> at;
  bool is_human = false;
  bool has_goal = false;
  std::function<bool(double)> goal_open = [](double) { return false; };
  double radius_m = 0.25;
};

std::vector<MotionSummary> Sample(const std::vector<Track>& tracks, double t_end, MotionMetricsConfig c = {}) {
  std::vector<Vec2> starts, goals;
  for (const Track& t : tracks) {
    starts.push_back(t.at(0));
    goals.push_back(t.has_goal ? t.at(t_end) : Vec2(NAN, NAN));
  }
  MotionMetrics m(c, starts, goals);
  std::vector<AgentMotion> sample(tracks.size());
  const int n = static_cast<int>(std::lround(t_end / kDt));
  for (int k = 0; k <= n; ++k) {
    const double t = k * kDt;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      const Vec2 p = tracks[i].at(t);
      const Vec2 ahead = tracks[i].at(t + 1e-3) - p;
      sample[i].pose = {p.x(), p.y(), ahead.norm() > 0 ? std::atan2(ahead.y(), ahead.x()) : 0.0};
      sample[i].is_human = tracks[i].is_human;
      sample[i].has_goal = tracks[i].has_goal;
      sample[i].goal_open = tracks[i].has_goal && tracks[i].goal_open(t);
      sample[i].radius_m = tracks[i].radius_m;
    }
    m.Sample(t, sample);
  }
  return m.Summaries();
}

Track Line(Vec2 from, Vec2 velocity, bool is_human = false) {
  return {[=](double t) { return Vec2(from + velocity * t); }, is_human};
}

TEST(StandardMetrics, ConstantSpeedLineHasItsSpeedAndNoAccelerationOrJerk) {
  Track robot = Line({0, 0}, {1.0, 0});
  robot.has_goal = true;
  robot.goal_open = [](double) { return true; };
  const auto s = Sample({robot, Line({2.5, 1.0}, {0, 0}, true)}, 5.0);
  EXPECT_NEAR(s[0].speed_mean_mps, 1.0, kTol);
  EXPECT_NEAR(s[0].speed_max_mps, 1.0, kTol);
  EXPECT_NEAR(s[0].accel_max_mps2, 0.0, 1e-6);
  EXPECT_NEAR(s[0].jerk_max_mps3, 0.0, 1e-4);
  EXPECT_NEAR(s[0].active_s, 5.0, kTol);
  // The human stands 1 m beside the line at x = 2.5: personal (< 1.2 m) while |x − 2.5| < 0.663,
  // i.e. x = 1.9 … 3.1 (13 samples); social (< 3.6 m) while |x − 2.5| < 3.458: the other 37.
  const ProximityStats& p = s[0].proximity;
  EXPECT_NEAR(p.time_intimate_s, 0.0, kTol);
  EXPECT_NEAR(p.time_personal_s, 1.3, kTol);
  EXPECT_NEAR(p.time_social_s, 3.7, kTol);
  EXPECT_NEAR(p.observed_s, 5.0, kTol);
  EXPECT_NEAR(p.time_space_violation_s, 0.0, kTol);
  double sum = 0;
  for (int k = 1; k <= 50; ++k) sum += std::hypot(0.1 * k - 2.5, 1.0);
  EXPECT_NEAR(p.mean_closest_m(), sum / 50, kTol);
  EXPECT_NEAR(s[0].mean_distance_m[1], sum / 50, kTol);
  // It drove into the person's personal zone; the person did not move.
  EXPECT_EQ(p.robot_on_person_personal, 1);
  EXPECT_EQ(p.person_on_robot_personal, 0);
  EXPECT_EQ(p.robot_on_person_intimate, 0);
  EXPECT_TRUE(std::isnan(p.min_ttc_s));  // passes 1 m beside: the discs (0.5 m) never touch
  EXPECT_EQ(s[0].failure_to_progress, 0);
  // Humans have no proximity of their own.
  EXPECT_EQ(s[1].proximity.samples, 0);
}

TEST(StandardMetrics, ClosestApproachAndTimeToCollisionHeadOn) {
  // Head-on at 1 m/s each, 0.3 m lateral offset, radii 0.25: the discs touch when the gap along
  // x is √(0.5² − 0.3²) = 0.4. Sampled until t = 2 (gap 6 m): TTC = (6 − 0.4) / 2 = 2.8 s.
  const auto s = Sample({Line({0, 0}, {1, 0}), Line({10, 0.3}, {-1, 0}, true)}, 2.0);
  EXPECT_NEAR(s[0].proximity.min_ttc_s, 2.8, 1e-9);
  EXPECT_NEAR(TimeToCollision({6, 0.3}, {-2, 0}, 0.5), 2.8, 1e-12);
  EXPECT_TRUE(std::isnan(TimeToCollision({6, 0.6}, {-2, 0}, 0.5)));  // passes by
  EXPECT_TRUE(std::isnan(TimeToCollision({6, 0}, {2, 0}, 0.5)));     // moving apart
  EXPECT_EQ(TimeToCollision({0.3, 0}, {2, 0}, 0.5), 0.0);            // already touching
}

TEST(StandardMetrics, PersonWalkingIntoAStandingRobotIsThePersonsIntrusion) {
  const auto s = Sample({Line({0, 0}, {0, 0}), Line({3, 0}, {-1, 0}, true)}, 2.5);
  EXPECT_EQ(s[0].proximity.person_on_robot_personal, 1);
  EXPECT_EQ(s[0].proximity.robot_on_person_personal, 0);
  EXPECT_EQ(s[0].proximity.person_on_robot_intimate, 0);  // stops at 0.5 m
  // Both closing, the robot faster: the robot entered.
  PairSample both{{0, 0}, {0.2, 0}, {1.3, 0}, {1.25, 0}, 0.25, 0.25, 0.1};
  EXPECT_EQ(ZoneEntry(both, 1.2), 1);
  PairSample outside{{0, 0}, {0.01, 0}, {1.5, 0}, {1.4, 0}, 0.25, 0.25, 0.1};
  EXPECT_EQ(ZoneEntry(outside, 1.2), 0);
}

TEST(StandardMetrics, KnownJerkProfile) {
  // x(t) = j t³ / 6: the third finite difference of a cubic is exact, j_k = j at every sample
  // from the fourth on; a_k = (x_k − 2x_{k−1} + x_{k−2}) / Δt² = j (t_k − Δt).
  const double j = 0.6;
  Track robot{[=](double t) { return Vec2(j * t * t * t / 6, 0); }};
  const auto s = Sample({robot}, 3.0);
  EXPECT_NEAR(s[0].jerk_mean_mps3, j, 1e-6);
  EXPECT_NEAR(s[0].jerk_max_mps3, j, 1e-6);
  EXPECT_NEAR(s[0].accel_max_mps2, j * (3.0 - kDt), 1e-6);
  const double v_last = (j / 6) * (27.0 - std::pow(2.9, 3)) / kDt;
  EXPECT_NEAR(s[0].speed_max_mps, v_last, 1e-9);
}

TEST(StandardMetrics, FailureToProgressCountsEachStallOnce) {
  // Stands 12 s with its goal open (one failure, not two), drives 2 s, stands 6 s (another).
  Track robot{[](double t) { return Vec2(t < 12 ? 0.0 : t < 14 ? (t - 12) : 2.0, 0); }};
  robot.has_goal = true;
  robot.goal_open = [](double) { return true; };
  EXPECT_EQ(Sample({robot}, 20.0)[0].failure_to_progress, 2);
  robot.goal_open = [](double t) { return t < 13; };  // the second stand is after its goal
  EXPECT_EQ(Sample({robot}, 20.0)[0].failure_to_progress, 1);
}

TEST(StandardMetrics, MinimumWalkingSpeedIgnoresTheStartAndTheLastMetres) {
  // Accelerates for 1 s, walks 1.5 m/s, slows to 0.5 m/s between t = 4 and 6, walks on.
  Track h{[](double t) {
            if (t < 1) return Vec2(0.75 * t * t, 0);
            double x = 0.75;
            x += 1.5 * (std::min(t, 4.0) - 1);
            if (t > 4) x += 0.5 * (std::min(t, 6.0) - 4);
            if (t > 6) x += 1.5 * (t - 6);
            return Vec2(x, 0);
          },
          true, true};
  h.goal_open = [](double) { return true; };
  const auto s = Sample({h}, 10.0);
  EXPECT_NEAR(s[0].min_walking_speed_mps, 0.5, 1e-9);
}

TEST(StandardMetrics, AgentOrderDoesNotChangeAnyValue) {
  Track robot = Line({0, 0}, {0.8, 0.1});
  robot.has_goal = true;
  robot.goal_open = [](double t) { return t < 6; };
  const Track h1 = Line({5, 3}, {-0.2, -0.9}, true), h2 = Line({2, -2}, {0.1, 0.7}, true);
  const auto a = Sample({robot, h1, h2}, 8.0), b = Sample({h2, h1, robot}, 8.0);
  const MotionSummary &ra = a[0], &rb = b[2];
  EXPECT_EQ(ra.speed_mean_mps, rb.speed_mean_mps);
  EXPECT_EQ(ra.jerk_max_mps3, rb.jerk_max_mps3);
  EXPECT_EQ(ra.proximity.mean_closest_m(), rb.proximity.mean_closest_m());
  EXPECT_EQ(ra.proximity.min_ttc_s, rb.proximity.min_ttc_s);
  EXPECT_EQ(ra.proximity.time_personal_s, rb.proximity.time_personal_s);
  EXPECT_EQ(ra.proximity.robot_on_person_personal, rb.proximity.robot_on_person_personal);
  EXPECT_EQ(ra.mean_distance_m[1], rb.mean_distance_m[1]);
  EXPECT_EQ(ra.mean_distance_m[2], rb.mean_distance_m[0]);
  EXPECT_GT(ra.proximity.time_personal_s + ra.proximity.time_intimate_s, 0.0);  // they do meet
}

TEST(ReferencePath, StraightWhenFreeWithItsTurn) {
  const OccupancyGrid g = MakeEmptyGrid({-1, -1}, {5, 5}, 0.1);
  const ReferencePath r = ShortestPath(g, {0, 0, 0}, {{3, 4}});
  EXPECT_NEAR(r.length_m, 5.0, 1e-12);
  EXPECT_NEAR(r.rotation_rad, std::atan2(4, 3), 1e-12);
  const ReferencePath two = ShortestPath(g, {0, 0, 0}, {{3, 0}, {3, 4}});
  EXPECT_NEAR(two.length_m, 7.0, 1e-12);
  EXPECT_NEAR(two.rotation_rad, kPi / 2, 1e-12);
}

TEST(ReferencePath, OneKnownDetourAroundAWall) {
  // A wall x ∈ [2.0, 2.2], y ∈ [−1, 1] between (0, 0) and (4, 0): the shortest path goes over a
  // corner, √(2² + 1²) + 0.2 + √(1.8² + 1²) = 4.4952 m; the grid's cell centres add < 1 cell.
  OccupancyGrid g = MakeEmptyGrid({-1, -3}, {5, 3}, 0.1);
  for (int k = 0; k < g.num_cells(); ++k) {
    const Vec2 c = CellCenter(g, g.CellOf(k));
    if (c.x() > 2.0 && c.x() < 2.2 && std::abs(c.y()) < 1.0) g.occupied[k] = 1;
  }
  const double optimum = std::sqrt(5.0) + 0.2 + std::sqrt(1.8 * 1.8 + 1.0);
  const ReferencePath r = ShortestPath(g, {0, 0, 0}, {{4, 0}});
  EXPECT_GE(r.length_m, optimum - 1e-6);
  EXPECT_LE(r.length_m, optimum + 0.1);
  EXPECT_FALSE(SegmentFree(g, {0, 0}, {4, 0}));
  for (std::size_t k = 1; k < r.points.size(); ++k) EXPECT_TRUE(SegmentFree(g, r.points[k - 1], r.points[k]));
  // Up to the corner, level along the wall, down to the goal: 2 atan(1/2) + atan(1/1.8).
  EXPECT_NEAR(r.rotation_rad, 2 * std::atan2(1.0, 2.0) + std::atan2(1.0, 1.8), 0.1);
  // Closed off: no reference.
  for (int k = 0; k < g.num_cells(); ++k) {
    const Vec2 c = CellCenter(g, g.CellOf(k));
    if (c.x() > 2.0 && c.x() < 2.2) g.occupied[k] = 1;
  }
  EXPECT_TRUE(std::isnan(ShortestPath(g, {0, 0, 0}, {{4, 0}}).length_m));
}

TEST(ReferencePath, AgentsWithTheSameMapShareOneGridAndAFarGoalGetsItsOwn) {
  // Two robots of one radius with their points on the lab's map search one raster; a third
  // whose goal lies 20 m beyond the walls needs a larger one (the grid covers every point).
  const Scenario s = test::ScenarioFromYaml(R"(
world: $WORLDS/lab.xml
agents:
  - {name: a, kind: robot, start: [2, -3, 0], goal: [9, -3], controller: {type: go_to_goal}}
  - {name: b, kind: robot, start: [2, -5, 0], goal: [9, -5], controller: {type: go_to_goal}}
  - {name: c, kind: robot, start: [2, -7, 0], goal: [40, -7], controller: {type: go_to_goal}}
)");
  ASSERT_TRUE(s.agents[0].path_grid && s.agents[2].path_grid);
  EXPECT_EQ(s.agents[0].path_grid.get(), s.agents[1].path_grid.get());
  EXPECT_NE(s.agents[0].path_grid.get(), s.agents[2].path_grid.get());
  EXPECT_GT(s.agents[2].path_grid->width, s.agents[0].path_grid->width);
  EXPECT_NEAR(s.agents[0].reference.length_m, 7.0, 1e-9);
  EXPECT_NEAR(s.agents[1].reference.length_m, 7.0, 1e-9);
}

std::map<std::string, double> Numbers(const Scenario& s, const TrialResult& r) {
  std::map<std::string, double> out;
  for (const MetricValue& m : FlattenMetrics(s, r))
    if (!m.is_text) out[m.name] = m.value;
  return out;
}

TEST(StandardMetrics, E1RobotSucceedsWithAnEfficiencyBelowOne) {
  const Sweep sweep = LoadSweep(test::SourceDir() + "/scenarios/e1-crossing.yaml");
  const SweepConfiguration& c = sweep.configurations.front();
  const auto v = Numbers(c.scenario, RunTrial(c.scenario, 5));
  EXPECT_EQ(v.at("robot.success"), 1.0);
  EXPECT_EQ(v.at("robot.collision"), 0.0);
  EXPECT_NEAR(v.at("robot.shortest_path_m"), 3.5, 1e-9);  // (0, 2.4) → (3.5, 2.4), nothing in the way
  EXPECT_GT(v.at("robot.path_efficiency"), 0.5);
  EXPECT_LE(v.at("robot.path_efficiency"), 1.0);
  EXPECT_EQ(v.at("robot.spl"), v.at("robot.path_efficiency"));
  EXPECT_GE(v.at("robot.path_irregularity_rad"), 0.0);
  EXPECT_GT(v.at("robot.speed_mean_mps"), 0.1);
  EXPECT_LE(v.at("robot.speed_mean_mps"), v.at("robot.speed_max_mps"));
  EXPECT_GT(v.at("robot.min_distance_to_humans_m"), 0.5);
  EXPECT_EQ(v.at("robot.min_distance_to_humans_m"), v.at("robot.min_distance_interferer_m"));
  EXPECT_NEAR(v.at("robot.share_intimate") + v.at("robot.share_personal") + v.at("robot.share_social"),
              (v.at("robot.time_intimate_s") + v.at("robot.time_personal_s") + v.at("robot.time_social_s")) /
                  v.at("sim_time_s"),
              0.01);
  auto text = [&](const TrialResult& r) {
    std::map<std::string, std::string> out;
    for (const MetricValue& m : FlattenMetrics(c.scenario, r)) out[m.name] = FormatMetricValue(m);
    return out;
  };
  EXPECT_EQ(text(RunTrial(c.scenario, 5)), text(RunTrial(c.scenario, 5)));  // same seed, same values
}

// --- counterfactual -------------------------------------------------------------------------

Sweep WithCounterfactual(const std::string& file) {
  SweepOverrides o;
  o.counterfactual = true;
  return LoadSweep(file, o);
}

TrialResult RunPaired(const Scenario& s, uint64_t seed) {
  TrialResult r = RunTrial(s, seed);
  ApplyCounterfactual(RunTrial(*s.counterfactual, seed), &r);
  return r;
}

TEST(Counterfactual, ExactlyZeroForAScriptedHuman) {
  const Sweep sweep = WithCounterfactual(test::SourceDir() + "/scenarios/e1-crossing.yaml");
  for (const SweepConfiguration& c : sweep.configurations) {
    ASSERT_TRUE(c.scenario.counterfactual);
    ASSERT_EQ(c.scenario.counterfactual->agents.size(), 1u);
    EXPECT_EQ(c.scenario.counterfactual_removed, std::vector<std::string>{"robot"});
    const auto v = Numbers(c.scenario, RunPaired(c.scenario, 7));
    EXPECT_EQ(v.at("interferer.cf_extra_time_to_goal_s"), 0.0) << c.variant;
    EXPECT_EQ(v.at("interferer.cf_extra_path_length_m"), 0.0);
    EXPECT_EQ(v.at("interferer.cf_extra_rotation_rad"), 0.0);
    EXPECT_FALSE(v.count("robot.cf_extra_time_to_goal_s"));  // the removed agent has none
  }
}

TEST(Counterfactual, PositiveForAWalkingHumanWhoGivesWayZeroWhenTheyNeverMeet) {
  const Sweep sweep = WithCounterfactual(test::SourceDir() + "/tests/data/counterfactual-walker.yaml");
  ASSERT_EQ(sweep.configurations.size(), 2u);
  const Scenario& yield = sweep.configurations[0].scenario;
  const Scenario& apart = sweep.configurations[1].scenario;
  std::vector<double> times;
  for (uint64_t seed : {1, 2, 3}) {
    const auto y = Numbers(yield, RunPaired(yield, seed));
    EXPECT_GT(y.at("human.cf_extra_time_to_goal_s"), 0.1) << seed;
    EXPECT_GT(y.at("human.cf_min_speed_drop_mps"), 0.1) << seed;
    EXPECT_GE(y.at("human.cf_extra_path_length_m"), 0.0) << seed;
    const TrialResult r = RunPaired(apart, seed);
    const auto a = Numbers(apart, r);
    EXPECT_EQ(a.at("human.cf_extra_time_to_goal_s"), 0.0) << seed;
    EXPECT_EQ(a.at("human.cf_extra_path_length_m"), 0.0) << seed;
    EXPECT_EQ(a.at("human.cf_extra_rotation_rad"), 0.0) << seed;
    EXPECT_EQ(a.at("human.cf_min_speed_drop_mps"), 0.0) << seed;
    times.push_back(a.at("human.time_to_goal_s"));
  }
  // The person's speed and start are drawn per trial: the zeros above are the same draws.
  EXPECT_NE(times[0], times[1]);
}

TEST(Counterfactual, RemovesTheNamedAgentsAndRefusesBadNames) {
  const std::string base = R"(
name: cf
world: $WORLDS/lab.xml
agents:
  - {name: R, kind: robot, start: robot_north, goal: robot_south, controller: {type: go_to_goal}}
  - {name: H, kind: robot, start: robot_south, goal: robot_north, controller: {type: go_to_goal}}
)";
  const Scenario s = test::ScenarioFromYaml(base + "counterfactual: {remove: [R]}\n");
  ASSERT_TRUE(s.counterfactual);
  ASSERT_EQ(s.counterfactual->agents.size(), 1u);
  EXPECT_EQ(s.counterfactual->agents[0].name, "H");
  const Scenario off = test::ScenarioFromYaml(base + "counterfactual: {remove: [R], enabled: false}\n");
  EXPECT_FALSE(off.counterfactual);
  const std::string unknown =
      test::ConfigErrorOf([&] { test::ScenarioFromYaml(base + "counterfactual: {remove: [Q]}\n"); });
  EXPECT_NE(unknown.find("scenario.yaml:7:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("no agent 'Q' to remove; agents: R, H"), std::string::npos) << unknown;
  EXPECT_NE(test::ConfigErrorOf([&] {
              test::ScenarioFromYaml(base + "counterfactual: true\n");
            }).find("removing every agent leaves nobody"),
            std::string::npos);
  EXPECT_NE(test::ConfigErrorOf([&] {
              test::ScenarioFromYaml(base + "counterfactual: [R]\n");
            }).find("expected true, false or {remove"),
            std::string::npos);
}

TEST(Counterfactual, SameTrialsCsvForAnyNumberOfJobs) {
  const Sweep sweep = WithCounterfactual(test::SourceDir() + "/tests/data/counterfactual-walker.yaml");
  std::vector<std::string> csv;
  for (int jobs : {1, 2}) {
    RunnerOptions o;
    o.out_dir = test::TempDir() + "/out";
    o.jobs = jobs;
    o.progress = false;
    const RunnerReport r = RunSweep(sweep, o);
    EXPECT_GT(r.counterfactual_wall_s, 0.0);
    std::ifstream in(o.out_dir + "/trials.csv");
    csv.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  EXPECT_NE(csv[0].find("human.cf_extra_time_to_goal_s"), std::string::npos);
  EXPECT_EQ(csv[0], csv[1]);
}

}  // namespace
}  // namespace hrisim

namespace hrisim {
namespace {

// min_distance_<agent>_m for a human named "to_humans" would repeat the robot's
// min_distance_to_humans_m: refused when the sweep is loaded, naming the column.
TEST(StandardMetrics, AnAgentNameThatRepeatsAColumnIsRefused) {
  const std::string dir = test::TempDir();
  const std::string file = test::WriteFile(dir, "clash.yaml", "name: clash\nworld: " + test::WorldFile("lab") + R"(
agents:
  - {name: robot, kind: robot, start: robot_north, goal: robot_south, controller: {type: go_to_goal}}
  - {name: to_humans, kind: human, start: [1, -3.5], behaviour: {type: walking, goal: [11, -3.5]}}
)");
  const std::string e = test::ConfigErrorOf([&] { LoadSweep(file); });
  EXPECT_NE(e.find("two trials.csv columns would be named 'robot.min_distance_to_humans_m'"), std::string::npos) << e;
}

}  // namespace
}  // namespace hrisim
