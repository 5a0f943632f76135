// The freezing robot (docs/metrics.md#freezing): the time a robot stands although a path exists,
// and who stood when a deadlock or a timeout ended the trial; the encounter suite's scenarios.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/reproduce.h"
#include "batch/runner.h"
#include "batch/sweep.h"
#include "fixture.h"
#include "results/trials_csv.h"
#include "sim/freezing.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

TEST(FreezingMeter, CountsStandingWhileThePathCheckSaysYes) {
  FreezingMeter meter(FreezingConfig{.check_period_s = 0.5});
  int checks = 0;
  auto yes = [&] { return ++checks, true; };
  for (int k = 0; k < 1000; ++k) meter.Observe(k * 0.002, 0.002, /*standing=*/true, yes);
  EXPECT_NEAR(meter.freezing_s(), 2.0, 1e-9);
  EXPECT_EQ(checks, 4);  // at 0, 0.5, 1.0, 1.5 s
  meter.Observe(2.0, 0.002, /*standing=*/false, yes);
  meter.Observe(2.002, 0.002, /*standing=*/true, [] { return false; });  // a fresh check on standing again
  EXPECT_NEAR(meter.freezing_s(), 2.0, 1e-9);
}

TEST(PathCheck, OtherAgentsDiscsCloseTheWay) {
  // E2a's 1.2 m corridor as the reachability grid sees it for a B21: cells whose centre is
  // within r − half a diagonal (0.19 m) of the walls at y = ±0.6 are blocked.
  OccupancyGrid g = MakeEmptyGrid({0, -1}, {8, 1}, 0.1);
  for (int k = 0; k < g.num_cells(); ++k) g.occupied[k] = std::abs(CellCenter(g, g.CellOf(k)).y()) > 0.6 - 0.19;
  PathCheck check(std::make_shared<const OccupancyGrid>(g), 0.26);
  auto person = [](double y) { return HumanEstimate{.position_m = {4, y}, .radius_m = 0.25}; };
  EXPECT_TRUE(check.PathExists({1, 0}, {7, 0}, {}));
  // A person at y = 0.3 leaves the robot's centre the band y ∈ [−0.34, −0.21] below it.
  EXPECT_TRUE(check.PathExists({1, 0}, {7, 0}, std::vector{person(0.3)}));
  EXPECT_FALSE(check.PathExists({1, 0}, {7, 0}, std::vector{person(0.0)}));  // in the middle: no room
  EXPECT_FALSE(check.PathExists({1, 0}, {7, 0}, std::vector{person(0.3), person(-0.3)}));
  EXPECT_FALSE(check.PathExists({1, 0}, {7, 0}, std::vector{person(-2.0), HumanEstimate{.position_m = {7, 0}}}))
      << "a person on the goal closes it";
}

// A robot told to stand (go_to_goal without approach gain, facing its goal) in E2a's 1.2 m
// corridor; `people` adds lines to the agents. Deadlock after 6 s of standing, a failure-to-
// progress episode (5 s) open at the end.
std::string StandingRobot(const std::string& people) {
  return "world: $WORLDS/corridor.xml\n"
         "timing: {timeout_s: 10, deadlock_window_s: 6}\n"
         "agents:\n"
         "  - name: robot\n"
         "    kind: robot\n"
         "    start: [1, 0, 0]\n"
         "    goal: [7, 0]\n"
         "    controller: {type: go_to_goal, approach_gain_per_s: 0}\n" +
         people;
}

// Two people who stand wall to wall across the corridor, waiting in their scripts (an open goal).
const char* kWallToWall =
    "  - name: left\n"
    "    kind: human\n"
    "    start: [4, 0.3]\n"
    "    behaviour: {type: script, steps: [{wait_s: 100}]}\n"
    "  - name: right\n"
    "    kind: human\n"
    "    start: [4, -0.3]\n"
    "    behaviour: {type: script, steps: [{wait_s: 100}]}\n";

std::string Column(const Scenario& s, const TrialResult& r, const std::string& name) {
  for (const MetricValue& m : FlattenMetrics(s, r))
    if (m.name == name) return FormatMetricValue(m);
  ADD_FAILURE() << "no column " << name;
  return "";
}

TEST(Freezing, ARobotStandingWhileTheWayIsFreeFreezes) {
  const Scenario s = test::ScenarioFromYaml(StandingRobot(""));
  const TrialResult r = RunTrial(s, 1);
  ASSERT_EQ(r.outcome, TrialOutcome::kDeadlock) << r.message;
  const AgentResult& robot = r.agents[0];
  EXPECT_NEAR(robot.freezing_s, r.sim_time_s, 0.05);  // standing all along, the way free
  EXPECT_LE(robot.freezing_s, robot.stopped_time_s + 1e-9);
  EXPECT_EQ(robot.frozen_at_end, 1.0);
  EXPECT_EQ(Column(s, r, "standing_at_end"), "robot");
  EXPECT_EQ(Column(s, r, "robot.frozen_at_end"), "1");
}

TEST(Freezing, ARobotBlockedByAWallToWallCrowdDoesNotFreeze) {
  const Scenario s = test::ScenarioFromYaml(StandingRobot(kWallToWall));
  const TrialResult r = RunTrial(s, 1);
  ASSERT_EQ(r.outcome, TrialOutcome::kDeadlock) << r.message;
  const AgentResult& robot = r.agents[0];
  EXPECT_GT(robot.stopped_time_s, 5.0);
  EXPECT_EQ(robot.freezing_s, 0.0);
  EXPECT_EQ(robot.frozen_at_end, 0.0);
  // Everyone with an open goal stood: the robot and both people, in the world's order.
  EXPECT_EQ(Column(s, r, "standing_at_end"), "robot+left+right");
}

TEST(Freezing, OnlyDeadlocksAndTimeoutsNameWhoStood) {
  // The robot drives to its goal (go_to_goal's default gain): success, no attribution.
  std::string yaml = StandingRobot("");
  yaml.replace(yaml.find(", approach_gain_per_s: 0"), std::string(", approach_gain_per_s: 0").size(), "");
  yaml.replace(yaml.find("goal: [7, 0]"), std::string("goal: [7, 0]").size(), "goal: [2, 0]");  // 1 m at 0.2 m/s
  const Scenario s = test::ScenarioFromYaml(yaml);
  const TrialResult r = RunTrial(s, 1);
  ASSERT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  EXPECT_EQ(Column(s, r, "standing_at_end"), "");
  EXPECT_EQ(Column(s, r, "robot.frozen_at_end"), "");
  EXPECT_LT(r.agents[0].freezing_s, 0.5);  // only before it starts rolling
}

const std::vector<std::string> kSuite = {"encounter-suite-corridor", "encounter-suite-crossings",
                                         "encounter-suite-two-people", "encounter-suite-group",
                                         "encounter-suite-people"};

std::string ScenarioFile(const std::string& id) { return test::SourceDir() + "/scenarios/" + id + ".yaml"; }

Sweep OneTrialEach(const std::string& id) {
  SweepOverrides o;
  o.trials = 1;
  return LoadSweep(ScenarioFile(id), o);
}

// Every file of the suite parses into its configurations and is an experiment of `reproduce`.
TEST(EncounterSuite, ScenariosParseAndAreExperiments) {
  std::vector<std::string> ids;
  for (const ExperimentPlan& p : LoadExperiments(ExperimentsFile(test::SourceDir() + "/scenarios")))
    ids.push_back(p.id);
  int configurations = 0;
  for (const std::string& id : kSuite) {
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
    configurations += static_cast<int>(OneTrialEach(id).configurations.size());
  }
  // 3 planners × (head-on, overtaking, 45°, 90°, 135°, two people, group) + the standing robot +
  // person versus person.
  EXPECT_EQ(configurations, 3 * 7 + 2);
}

std::string RunCsv(const Sweep& sweep, int jobs) {
  RunnerOptions o;
  o.out_dir = test::TempDir();
  o.jobs = jobs;
  o.progress = false;
  const RunnerReport report = RunSweep(sweep, o);
  EXPECT_TRUE(report.complete);
  EXPECT_EQ(report.errors, 0u);
  std::ifstream in(o.out_dir + "/trials.csv", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::filesystem::remove_all(o.out_dir);
  return ss.str();
}

// The corridor's encounters, freezing columns included, are the same on one worker as on two.
TEST(EncounterSuite, CorridorIsTheSameForAnyNumberOfJobs) {
  const Sweep sweep = OneTrialEach("encounter-suite-corridor");
  const std::string one = RunCsv(sweep, 1);
  EXPECT_NE(one.find("robot.freezing_s"), std::string::npos);
  EXPECT_EQ(one, RunCsv(sweep, 2));
}

}  // namespace
}  // namespace hrisim
