// Scenarios that build on others (docs/scenario-format.md#extends): `extends:` merges another
// file under this one (its relative paths resolved against it, errors at its file:line:col),
// `--add-variant` adds a variant from the command line, `crowd_model:` switches every crowd
// member's model; and a deadlock's message names who was stuck (docs/metrics.md#outcome-messages).
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "batch/sweep.h"
#include "fixture.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;
using test::ConfigErrorOf;

// A base scenario in DIR/base/ with its world relative to it, and a robot and a person.
std::string WriteBase(const std::string& dir, const std::string& extra = "") {
  fs::create_directories(dir + "/base");
  const std::string world = fs::relative(test::WorldFile("lab"), dir + "/base").string();
  return test::WriteFile(dir + "/base", "base.yaml",
                         "name: base\n"
                         "world: " +
                             world +
                             "\n"
                             "timing: {timeout_s: 40}\n"
                             "agents:\n"
                             "  - name: robot\n"
                             "    kind: robot\n"
                             "    start: [2.0, -3.0, 0]\n"
                             "    goal: [9, -3]\n"
                             "    limits: {max_speed_mps: 0.4}\n"
                             "    controller: {type: go_to_goal}\n"
                             "  - name: person\n"
                             "    kind: human\n"
                             "    start: [6, 0]\n"
                             "    behaviour: {type: script, steps: [{wait_s: 1}]}\n"
                             "variants:\n"
                             "  slow: {agents.robot.limits.max_speed_mps: 0.2}\n"
                             "  fast: {agents.robot.limits.max_speed_mps: 0.5}\n" +
                             extra);
}

TEST(ScenarioExtends, TheExampleAddsAVariantToE1AndRuns) {
  const std::string file = test::SourceDir() + "/scenarios/examples/e1-my-variant.yaml";
  const Sweep sweep = LoadSweep(file, [] {
    SweepOverrides o;
    o.trials = 1;
    return o;
  }());
  ASSERT_EQ(sweep.configurations.size(), 3u);
  EXPECT_EQ(sweep.configurations[0].variant, "static");
  EXPECT_EQ(sweep.configurations[1].variant, "context");
  EXPECT_EQ(sweep.configurations[2].variant, "fast_context");
  const Scenario& s = sweep.configurations[2].scenario;
  EXPECT_EQ(s.name, "e1-my-variant");
  EXPECT_EQ(fs::path(s.world->config().world_file).filename(), "crossing_room.xml");
  const TrialResult r = RunTrial(s, ListTrials(sweep)[2].seed);
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
}

TEST(ScenarioExtends, MergesByNameAndResolvesPathsAgainstTheFileThatWroteThem) {
  const std::string dir = test::TempDir();
  WriteBase(dir);
  fs::create_directories(dir + "/mine/deeper");
  const std::string file = test::WriteFile(dir + "/mine/deeper", "mine.yaml",
                                           "extends: ../../base/base.yaml\n"
                                           "timing: {deadlock_window_s: 20}\n"
                                           "agents:\n"
                                           "  - name: robot\n"
                                           "    goal: [8, -3]\n"
                                           "  - name: second\n"
                                           "    kind: human\n"
                                           "    start: [6, -6]\n"
                                           "    behaviour: {type: script, steps: [{wait_s: 1}]}\n"
                                           "variants:\n"
                                           "  fast: {agents.robot.limits.max_speed_mps: 0.45}\n"
                                           "  mine: {}\n"
                                           "  slow: ~\n");
  const Sweep sweep = LoadSweep(file);
  ASSERT_EQ(sweep.configurations.size(), 2u);
  EXPECT_EQ(sweep.configurations[0].variant, "fast");  // in the base's place, replaced
  EXPECT_EQ(sweep.configurations[1].variant, "mine");
  const Scenario& s = sweep.configurations[0].scenario;
  EXPECT_EQ(s.name, "base");
  EXPECT_EQ(s.timing.timeout_s, 40);          // the base's ...
  EXPECT_EQ(s.timing.deadlock_window_s, 20);  // ... with this file's key added
  ASSERT_EQ(s.agents.size(), 3u);
  EXPECT_EQ(s.agents[0].name, "robot");
  ASSERT_EQ(s.agents[0].goals.size(), 1u);
  EXPECT_DOUBLE_EQ(s.agents[0].goals[0].position().x(), 8.0);                  // this file's goal ...
  EXPECT_EQ(s.agents[0].node["controller"]["type"].AsString(), "go_to_goal");  // ... the base's controller
  EXPECT_DOUBLE_EQ(s.agents[0].node["limits"]["max_speed_mps"].AsDouble(), 0.45);
  EXPECT_EQ(s.agents[2].name, "second");
  EXPECT_EQ(fs::path(s.world->config().world_file).filename(), "lab.xml");
}

TEST(ScenarioExtends, AnErrorInTheExtendedFileNamesItsLine) {
  const std::string dir = test::TempDir();
  WriteBase(dir);
  // Line 8 of base.yaml is the robot's controller; an unknown key in it, through a variant of this file.
  const std::string file = test::WriteFile(dir, "mine.yaml",
                                           "extends: base/base.yaml\n"
                                           "agents:\n"
                                           "  - name: robot\n"
                                           "    radius_m: -1\n");
  const std::string msg = ConfigErrorOf([&] { LoadSweep(file); });
  EXPECT_TRUE(std::regex_search(msg, std::regex("mine\\.yaml:4:15: radius_m must be positive"))) << msg;
  const std::string bad_base = test::WriteFile(dir, "mine2.yaml", "extends: base/base.yaml\nname: x\n");
  test::WriteFile(dir + "/base", "base.yaml",
                  std::string("world: ") + test::WorldFile("lab") +
                      "\nagents:\n  - name: robot\n    kind: robot\n    start: [2, -3]\n    goal: [9, -3]\n"
                      "    controller: {type: go_to_goal, speeed: 1}\n");
  const std::string msg2 = ConfigErrorOf([&] { LoadSweep(bad_base); });
  EXPECT_TRUE(std::regex_search(msg2, std::regex("base/base\\.yaml:7:36: unknown key 'speeed'"))) << msg2;
}

TEST(ScenarioExtends, AnInheritedVariantsBadPathNamesTheExtendedFile) {
  const std::string dir = test::TempDir();
  WriteBase(dir, "  broken: {agents.robot.limitz.max_speed_mps: 0.1}\n");
  const std::string file = test::WriteFile(dir, "mine.yaml", "extends: base/base.yaml\n");
  const std::string msg = ConfigErrorOf([&] { LoadSweep(file); });
  EXPECT_TRUE(std::regex_search(msg, std::regex("base/base\\.yaml:18:12: override 'agents\\.robot\\.limitz"))) << msg;
}

TEST(ScenarioExtends, MissingFilesAndCyclesAreErrorsAtTheExtendsLine) {
  const std::string dir = test::TempDir();
  const std::string missing = test::WriteFile(dir, "a.yaml", "name: a\nextends: nope.yaml\n");
  const std::string msg = ConfigErrorOf([&] { LoadSweep(missing); });
  EXPECT_TRUE(std::regex_search(msg, std::regex("a\\.yaml:2:10: extends 'nope\\.yaml': no scenario file"))) << msg;
  test::WriteFile(dir, "b.yaml", "extends: c.yaml\n");
  test::WriteFile(dir, "c.yaml", "extends: b.yaml\n");
  const std::string cycle = ConfigErrorOf([&] { LoadScenario(dir + "/b.yaml"); });
  EXPECT_TRUE(std::regex_search(cycle, std::regex("c\\.yaml:1:10: extends 'b\\.yaml' makes a cycle: b\\.yaml -> "
                                                  "c\\.yaml -> b\\.yaml")))
      << cycle;
}

TEST(ScenarioAddVariant, AddsAVariantBesideTheFilesOwnConfiguration) {
  const std::string dir = test::TempDir();
  const std::string file =
      test::WriteFile(dir, "one.yaml",
                      std::string("world: ") + test::WorldFile("lab") +
                          "\ntiming: {timeout_s: 60}\nagents:\n  - name: robot\n    kind: robot\n    "
                          "start: [2, -3]\n    goal: [9, -3]\n    limits: "
                          "{max_speed_mps: 0.2}\n    controller: {type: "
                          "go_to_goal}\n");
  SweepOverrides o;
  o.variants = {"quick=agents.robot.limits={max_speed_mps: 0.4, max_accel_mps2: 0.6},timing.timeout_s=30"};
  const Sweep sweep = LoadSweep(file, o);
  ASSERT_EQ(sweep.configurations.size(), 2u);
  EXPECT_EQ(sweep.configurations[0].variant, "default");
  EXPECT_EQ(sweep.configurations[1].variant, "quick");
  EXPECT_EQ(sweep.configurations[1].scenario.timing.timeout_s, 30);
  EXPECT_DOUBLE_EQ(sweep.configurations[1].scenario.agents[0].node["limits"]["max_accel_mps2"].AsDouble(), 0.6);
  // The default keeps the unvaried run's seeds.
  EXPECT_EQ(ListTrials(sweep)[0].seed, sweep.configurations[0].scenario.seed);

  o.variants = {"quick=timing.timeout"};
  EXPECT_NE(ConfigErrorOf([&] { LoadSweep(file, o); }).find("'timing.timeout' is not PATH=VALUE"), std::string::npos);
  o.variants = {"quick=timing.timeoutz=3"};
  const std::string msg = ConfigErrorOf([&] { LoadSweep(file, o); });
  EXPECT_NE(msg.find("unknown key 'timeoutz'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("variant 'quick'"), std::string::npos) << msg;
}

TEST(ScenarioCrowdModel, OneKeySwitchesEveryCrowdMember) {
  const std::string crowd = test::SourceDir() + "/scenarios/crowd-crossing.yaml";
  SweepOverrides o;
  o.trials = 1;
  o.sets = {"crowd_model=orca"};
  const Sweep orca = LoadSweep(crowd, o);
  EXPECT_EQ(orca.configurations[0].scenario.crowd_model, "orca");
  o.sets.clear();
  const Sweep social_force = LoadSweep(crowd, o);
  // The same trial, the people walking by another model: after 20 s (the first departures are
  // up to 12 s late) the pedestrians are elsewhere.
  Trial a(social_force.configurations[0].scenario, 7), b(orca.configurations[0].scenario, 7);
  a.RunUntil(20.0);
  b.RunUntil(20.0);
  double apart_m = 0.0;
  for (std::size_t i = 1; i < a.perception().agents.size(); ++i)
    apart_m += (a.perception().agents[i].pose.position() - b.perception().agents[i].pose.position()).norm();
  EXPECT_GT(apart_m, 1.0);
  // A key only the social force model has is refused by ORCA, naming the switch.
  const std::string dir = test::TempDir();
  const std::string file =
      test::WriteFile(dir, "c.yaml",
                      std::string("world: ") + test::WorldFile("lab") +
                          "\ncrowd_model: orca\nagents:\n  - name: p\n    kind: human\n    start: [2, -3]\n    "
                          "behaviour: {type: social_force, goals: [[9, -3]], force_model: helbing2000}\n");
  const std::string msg = ConfigErrorOf([&] { LoadScenario(file); });
  EXPECT_NE(msg.find("unknown key 'force_model'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("crowd_model: orca"), std::string::npos) << msg;
  o.sets = {"crowd_model=rvo"};
  EXPECT_NE(ConfigErrorOf([&] { LoadSweep(crowd, o); }).find("unknown crowd model 'rvo'"), std::string::npos);
}

// A robot whose goal a person stands on waits for that person until the deadlock window ends
// the trial; the message names the robot, where it is, whom it waits for and for how long.
TEST(ScenarioOutcomeMessage, ADeadlockNamesWhoWaitsForWhom) {
  const Scenario s = test::ScenarioFromYaml(
      "world: $WORLDS/lab.xml\n"
      "timing: {timeout_s: 60, deadlock_window_s: 8}\n"
      "agents:\n"
      "  - name: robot\n"
      "    kind: robot\n"
      "    start: [2, -3, 0]\n"
      "    goal: [6, -3]\n"
      "    limits: {max_speed_mps: 0.5}\n"
      "    controller: {type: hanp, cost_model: none, wait_timeout_s: 30, latency_jitter_s: 0}\n"
      "  - name: blocker\n"
      "    kind: human\n"
      "    start: [6, -3]\n"
      "    behaviour: {type: script, steps: [{wait_s: 100}]}\n");
  const TrialResult r = RunTrial(s, 1);
  ASSERT_EQ(r.outcome, TrialOutcome::kDeadlock) << r.message;
  EXPECT_TRUE(std::regex_search(
      r.message,
      std::regex("^deadlock at t=[0-9.]+ s: robot at \\([0-9.]+, -[23]\\.[0-9]+\\) waiting for blocker for "
                 "[0-9.]+ s, no progress for [0-9.]+ s; blocker at \\(6\\.00, -3\\.00\\) standing for [0-9.]+ s$")))
      << r.message;
  EXPECT_EQ(r.message.find('\n'), std::string::npos);
  EXPECT_EQ(RunTrial(s, 1).message, r.message);  // deterministic
}

}  // namespace
}  // namespace hrisim
