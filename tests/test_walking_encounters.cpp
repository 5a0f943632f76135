// The walking person past other people and robots (docs/human-model.md#passing-side-by-side), in
// real MuJoCo trials in the lab: head-on it steps to its preferred side, it overtakes a slower
// robot and walks around a standing one, a robot that stops for it is given way to (the person
// goes), several crossings are decided nearest first, and the trials are the same for any
// number of jobs.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "common/io.h"
#include "fixture.h"
#include "results/csv_table.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

// The lab (models/worlds/lab.xml, open floor x ∈ [-1.5, 13], y ∈ [-8.5, 1.5]) with `agents`.
std::string Lab(const std::string& agents) {
  return "world: $WORLDS/lab.xml\nseed: 3\ntiming: {timeout_s: 40, deadlock_window_s: 15}\nagents:\n" + agents;
}

std::string Person(const std::string& name, const std::string& start, const std::string& goal,
                   const std::string& extra = "") {
  return "  - name: " + name + "\n    kind: human\n    start: " + start +
         "\n    behaviour: {type: walking, goal: " + goal + ", preferred_speed_mps: 1.5" + extra + "}\n";
}

// A blind robot driving straight to its goal (go_to_goal); goal = start: it stands.
std::string BlindRobot(const std::string& start, const std::string& goal, double max_speed_mps = 0.5) {
  return "  - name: robot\n    kind: robot\n    model: b21\n    start: " + start + "\n    goal: " + goal +
         "\n    limits: {max_speed_mps: " + std::to_string(max_speed_mps) + "}\n    controller: {type: go_to_goal}\n";
}

struct LabRun {
  Scenario scenario;
  TrialResult result;
  int Index(const std::string& name) const {
    for (std::size_t i = 0; i < scenario.agents.size(); ++i)
      if (scenario.agents[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << name;
    return 0;
  }
  // The largest (sign +1) or the smallest (−1) x or y of an agent over the trial.
  double Extreme(const std::string& name, bool x, double sign) const {
    double best = -1e9;
    for (const TrajectorySample& s : result.trajectory) {
      const Pose2& p = s.poses[Index(name)];
      best = std::max(best, sign * (x ? p.x_m : p.y_m));
    }
    return sign * best;
  }
  double MaxY(const std::string& name) const { return Extreme(name, false, 1); }
  double MinY(const std::string& name) const { return Extreme(name, false, -1); }
  // The first time `name`'s coordinate (x or y) passes `value` in the direction of `sign`.
  double TimeAt(const std::string& name, bool x, double value, double sign) const {
    for (const TrajectorySample& s : result.trajectory) {
      const Pose2& p = s.poses[Index(name)];
      if (sign * ((x ? p.x_m : p.y_m) - value) >= 0) return s.t_s;
    }
    return -1;
  }
  bool Ever(const std::string& name, const std::string& state) const {
    for (const TrajectorySample& s : result.trajectory)
      if (state == s.states[Index(name)]) return true;
    return false;
  }
};

LabRun RunLab(const std::string& agents, uint64_t seed = 1) {
  LabRun r{test::ScenarioFromYaml(Lab(agents)), {}};
  r.result = RunTrial(r.scenario, seed, {.record_trajectory = true});
  return r;
}

// Everyone reached their goal, nobody touched anybody.
void ExpectAllThroughWithoutContact(const LabRun& r) {
  EXPECT_EQ(r.result.outcome, TrialOutcome::kSuccess) << r.result.message;
  for (const AgentResult& a : r.result.agents) {
    EXPECT_EQ(a.outcome, AgentOutcome::kReached) << a.name;
    EXPECT_EQ(a.collisions, 0) << a.name;
    EXPECT_EQ(a.radius_overlaps, 0) << a.name;
  }
}

TEST(WalkingEncounters, HeadOnPeopleBothStepToTheirRight) {
  // West walks +x (its right is −y), east walks −x (its right is +y), on the same line.
  const LabRun r = RunLab(Person("west", "[1, -3.5]", "[11, -3.5]") + Person("east", "[11, -3.5]", "[1, -3.5]"));
  ExpectAllThroughWithoutContact(r);
  EXPECT_LT(r.MinY("west"), -3.5 - 0.15);
  EXPECT_GT(r.MaxY("west"), -3.5 - 0.02);  // not to its left
  EXPECT_GT(r.MaxY("east"), -3.5 + 0.15);
  EXPECT_LT(r.MinY("east"), -3.5 + 0.02);
  EXPECT_TRUE(r.Ever("west", "passing"));
}

TEST(WalkingEncounters, LeftPreferenceMirrorsTheSides) {
  const std::string left = ", passing_side: left";
  const LabRun r =
      RunLab(Person("west", "[1, -3.5]", "[11, -3.5]", left) + Person("east", "[11, -3.5]", "[1, -3.5]", left));
  ExpectAllThroughWithoutContact(r);
  EXPECT_GT(r.MaxY("west"), -3.5 + 0.15);
  EXPECT_LT(r.MinY("east"), -3.5 - 0.15);
}

TEST(WalkingEncounters, HeadOnOffsetKeepsTheSideAlreadyOpen) {
  // 0.4 m apart sideways, each with the other on its right: both keep that side (a short step
  // out) rather than cross the other's path to pass on the preferred side.
  const LabRun r = RunLab(Person("west", "[1, -3.3]", "[11, -3.3]") + Person("east", "[11, -3.7]", "[1, -3.7]"));
  ExpectAllThroughWithoutContact(r);
  EXPECT_GT(r.MaxY("west"), -3.3 + 0.05);
  EXPECT_LT(r.MinY("west"), -3.3 + 0.02);
  EXPECT_LT(r.MinY("east"), -3.7 - 0.05);
}

TEST(WalkingEncounters, OvertakesASlowerRobotOnItsLeft) {
  // The robot drives +x at 0.4 m/s 2.5 m ahead of the person on its line; the person passes it
  // on the robot's left (+y) and is first at its goal.
  const LabRun r = RunLab(BlindRobot("[3.5, -3.5, 0]", "[10, -3.5]", 0.4) + Person("human", "[1, -3.5]", "[12, -3.5]"));
  ExpectAllThroughWithoutContact(r);
  EXPECT_GT(r.MaxY("human"), -3.5 + 0.5);
  EXPECT_GT(r.MinY("human"), -3.5 - 0.02);
  EXPECT_LT(r.TimeAt("human", true, 10.5, 1), r.TimeAt("robot", true, 9.9, 1));  // it passed
}

TEST(WalkingEncounters, WalksAroundARobotStandingInItsWay) {
  const LabRun r = RunLab(BlindRobot("[6, -3.5, 0]", "[6, -3.5]") + Person("human", "[1, -3.5]", "[11, -3.5]"));
  ExpectAllThroughWithoutContact(r);
  // Beside the robot by contact (≈ 0.56 m) and more, on its left: overtaking side (keep right).
  EXPECT_GT(r.MaxY("human"), -3.5 + 0.56);
  const AgentResult& h = r.result.agents[r.Index("human")];
  EXPECT_LT(h.time_to_goal_s, 10.0 / 1.5 + 2.5);  // no waiting
}

// The who-goes rule when both wait: the ContextCost robot stops for the person (keep_distance)
// on the person's line; a standing robot gives way, so the person goes, around it.
TEST(WalkingEncounters, ARobotThatStopsForThePersonIsWalkedAround) {
  const std::string robot =
      "  - name: robot\n    kind: robot\n    model: b21\n    start: [6, -0.5, -1.5708]\n    goal: [6, -6.5]\n"
      "    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5, max_turn_rate_radps: 1.0}\n"
      "    controller: {type: hanp, cost_model: context, cell_size_m: 0.15,\n"
      "                 velocity_mode: {type: keep_distance, min_distance_m: 1.3}}\n";
  const LabRun r = RunLab(robot + Person("human", "[6.3, -7.8]", "[6.3, 1.0]"));
  ExpectAllThroughWithoutContact(r);
  EXPECT_TRUE(r.Ever("human", "passing"));
  EXPECT_GT(r.Extreme("human", true, 1), 6.0 + 0.56);  // walking north it kept right (+x) of the robot
}

TEST(WalkingEncounters, SeveralCrossingsAreDecidedNearestFirst) {
  // Walking +x, the person meets A (crossing at x = 4, there first: the person passes behind)
  // and then B (crossing at x = 8, later than the person: the person goes first).
  const LabRun r = RunLab(Person("human", "[0.5, -3.5]", "[11.5, -3.5]") + Person("a", "[4, -1.2]", "[4, -7.5]") +
                          Person("b", "[8, -8]", "[8, 1]", ", start_delay_s: 4.0"));
  ExpectAllThroughWithoutContact(r);
  EXPECT_LT(r.TimeAt("a", false, -3.5, -1), r.TimeAt("human", true, 4, 1));
  EXPECT_LT(r.TimeAt("human", true, 8, 1), r.TimeAt("b", false, -3.5, 1));
}

TEST(WalkingEncounters, AGroupWalkingAbreastKeepsItsLines) {
  // Three people 0.7 m apart walking together at one speed: none is passed by the others (they
  // keep pace), each walks its straight line.
  const LabRun r = RunLab(Person("a", "[1, -2.8]", "[11, -2.8]") + Person("b", "[1, -3.5]", "[11, -3.5]") +
                          Person("c", "[1, -4.2]", "[11, -4.2]"));
  ExpectAllThroughWithoutContact(r);
  for (const char* name : {"a", "b", "c"}) {
    EXPECT_FALSE(r.Ever(name, "passing")) << name;
    EXPECT_LT(r.MaxY(name) - r.MinY(name), 0.02) << name;
  }
}

TEST(WalkingEncounters, AGroupMateOnThePreferredSideSendsThePersonRoundTheOtherSide) {
  // A robot stands on the person's line; keep-right would take the person round its left (+y),
  // where a mate walks abreast 0.7 m away. The person takes the free side (−y), the mate its
  // own, and nobody touches anybody (docs/human-model.md, "Groups and occupied sides").
  const LabRun r = RunLab(BlindRobot("[8, -3.5, 0]", "[8, -3.5]") + Person("human", "[0, -3.5]", "[12.5, -3.5]") +
                          Person("mate", "[0, -2.8]", "[12.5, -2.8]"));
  ExpectAllThroughWithoutContact(r);
  EXPECT_LT(r.MinY("human"), -3.5 - 0.5);
  EXPECT_LT(r.MaxY("human"), -3.5 + 0.05);
  EXPECT_GT(r.MinY("mate"), -3.5 + 0.5);  // the mate kept to the robot's left
}

TEST(WalkingEncounters, TwoPeopleCrossingTheRobotGetThroughTheSameForAnyNumberOfJobs) {
  const std::string dir = test::TempDir();
  for (const char* jobs : {"1", "2"}) {
    const std::string cmd = std::string(HRISIM_BINARY) + " run " + test::SourceDir() +
                            "/scenarios/encounters-two-people.yaml --trials 2 -q --jobs " + jobs + " --out " + dir +
                            "/j" + jobs + " >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const std::string a = ReadFile(dir + "/j1/trials.csv");
  EXPECT_EQ(a, ReadFile(dir + "/j2/trials.csv"));
  // Both people get past the robot and each other (2 trials × 2 variants), with either planner.
  const CsvTable t = ParseCsv(a, "trials.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  const std::size_t outcome = std::find(t.header.begin(), t.header.end(), "outcome") - t.header.begin();
  for (const auto& row : t.rows) EXPECT_EQ(row.fields.at(outcome), "success") << row.fields[0];
}

}  // namespace
}  // namespace hrisim
