// Scenario files: every kind of bad input gets a message with file:line:column and what was
// expected; the CLI exits with status 2 and writes nothing.
#include <cstdlib>
#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "fixture.h"

namespace hrisim {
namespace {

using test::ConfigErrorOf;
using test::ScenarioFromYaml;

const char* kRobot =
    "  - {name: robot, kind: robot, start: robot_start, goal: robot_goal, controller: {type: go_to_goal}}\n";

std::string ErrorOf(const std::string& yaml) {
  return ConfigErrorOf([&] { ScenarioFromYaml(yaml); });
}

// "<file>:<line>:<col>: <what>" with the line given.
void ExpectAt(const std::string& msg, int line, const std::string& what) {
  EXPECT_TRUE(std::regex_search(msg, std::regex("scenario\\.yaml:" + std::to_string(line) + ":[0-9]+: ")))
      << "expected line " << line << " in: " << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << "expected '" << what << "' in: " << msg;
}

TEST(ScenarioErrors, UnknownTopLevelKey) {
  const std::string msg = ErrorOf("world: $WORLDS/crossing_room.xml\nagentz: []\n");
  ExpectAt(msg, 2, "unknown key 'agentz'; expected one of: name, world");
}

TEST(ScenarioErrors, WrongType) {
  const std::string msg =
      ErrorOf(std::string("world: $WORLDS/crossing_room.xml\ntiming:\n  timeout_s: soon\nagents:\n") + kRobot);
  ExpectAt(msg, 3, "expected a number, found 'soon'");
}

TEST(ScenarioErrors, MissingRequiredKey) {
  const std::string msg = ErrorOf("world: $WORLDS/crossing_room.xml\nseed: 3\n");
  ExpectAt(msg, 1, "missing required key 'agents'");
}

TEST(ScenarioErrors, UnknownSiteListsTheSites) {
  const std::string msg = ErrorOf(
      "world: $WORLDS/crossing_room.xml\nagents:\n  - {name: robot, kind: robot, start: robot_start, goal: nowhere, "
      "controller: {type: go_to_goal}}\n");
  ExpectAt(msg, 3, "no site 'nowhere'");
  EXPECT_NE(msg.find("robot_goal"), std::string::npos) << msg;
}

TEST(ScenarioErrors, UnknownControllerListsTheKnownOnes) {
  const std::string msg = ErrorOf(
      "world: $WORLDS/crossing_room.xml\nagents:\n  - name: robot\n    kind: robot\n    start: robot_start\n"
      "    controller: {type: teleport}\n");
  ExpectAt(msg, 6, "unknown controller 'teleport'; known: go_to_goal");
}

TEST(ScenarioErrors, InvalidYamlSyntax) {
  const std::string msg = ErrorOf("world: $WORLDS/crossing_room.xml\nagents: [\n  {name: a\n");
  EXPECT_NE(msg.find("invalid YAML"), std::string::npos) << msg;
  EXPECT_TRUE(std::regex_search(msg, std::regex("scenario\\.yaml:[0-9]+:[0-9]+: "))) << msg;
}

TEST(ScenarioErrors, BadScriptStep) {
  const std::string msg = ErrorOf(std::string("world: $WORLDS/crossing_room.xml\nagents:\n") + kRobot +
                                  "  - name: h\n    kind: human\n    start: human_start\n    behaviour:\n"
                                  "      type: script\n      steps:\n        - {move_to: [1, 1]}\n");
  ExpectAt(msg, 10, "missing required key 'speed_mps'");
}

TEST(ScenarioErrors, BadPointShape) {
  const std::string msg = ErrorOf(
      "world: $WORLDS/crossing_room.xml\nagents:\n  - {name: robot, kind: robot, start: [1, 2, 3, 4], "
      "controller: {type: go_to_goal}}\n");
  ExpectAt(msg, 3, "expected [x_m, y_m], [x_m, y_m, yaw_deg] or a site name, found a list of 4");
}

TEST(ScenarioErrors, DuplicateAgentName) {
  const std::string msg = ErrorOf(std::string("world: $WORLDS/crossing_room.xml\nagents:\n") + kRobot + kRobot);
  ExpectAt(msg, 4, "duplicate agent name 'robot'");
}

TEST(ScenarioErrors, UnknownParameterOfAController) {
  const std::string msg = ErrorOf(
      "world: $WORLDS/crossing_room.xml\nagents:\n  - {name: robot, kind: robot, start: robot_start, goal: "
      "robot_goal,\n"
      "     controller: {type: go_to_goal, max_sped: 3}}\n");
  ExpectAt(msg, 4, "unknown key 'max_sped'");
}

TEST(ScenarioErrors, ImpossibleTiming) {
  const std::string msg = ErrorOf(std::string("world: $WORLDS/crossing_room.xml\ntiming: {physics_dt_s: 0.01, "
                                              "control_rate_hz: 500}\nagents:\n") +
                                  kRobot);
  ExpectAt(msg, 2, "control_rate_hz must be in (0, 100]");
}

TEST(Scenario, ParsesAValidFile) {
  const Scenario s =
      ScenarioFromYaml(std::string("name: ok\nseed: 42\nworld: $WORLDS/crossing_room.xml\nagents:\n") + kRobot);
  EXPECT_EQ(s.name, "ok");
  EXPECT_EQ(s.seed, 42u);
  ASSERT_EQ(s.agents.size(), 1u);
  ASSERT_EQ(s.agents[0].goals.size(), 1u);
  EXPECT_DOUBLE_EQ(s.agents[0].goals[0].x_m, 3.5);
  EXPECT_DOUBLE_EQ(s.world->config().agents[0].start.y_m, 2.4);
}

// Placement checks follow what the behaviour declares (HumanBehaviour::prescribed), not its
// name: a script's positions are given, so a point in the lab's west wall (inner face x = −1.5)
// is its author's to choose; the pacing plugin chooses nothing either but does not declare it,
// so the same point is refused, and the two overlapping scripted starts are accepted.
TEST(Scenario, PlacementChecksFollowTheBehavioursDeclaration) {
  const std::string lab = "world: $WORLDS/lab.xml\nagents:\n";
  const Scenario s = ScenarioFromYaml(
      lab +
      "  - {name: p, kind: human, start: [1, -3], behaviour: {type: script, steps: [{move_to: [-1.4, -3], "
      "speed_mps: 0.5}]}}\n"
      "  - {name: q, kind: human, start: [1.2, -3], behaviour: {type: script, steps: [{wait_s: 1}]}}\n");
  EXPECT_TRUE(s.agents[0].prescribed);
  EXPECT_TRUE(s.agents[1].prescribed);
  const std::string msg =
      ErrorOf(lab + "  - {name: p, kind: human, start: [1, -3], behaviour: {type: pacing, to: [-1.4, -3]}}\n");
  ExpectAt(msg, 3, "the point (-1.40, -3.00) of person 'p' is 0.100 m from static geometry");
}

// The command line: bad input → exit status 2, a message naming the place, nothing written.
TEST(Cli, BadScenarioExitsWithStatus2AndWritesNothing) {
  const std::string dir = test::TempDir();
  const std::string path = test::WriteFile(dir, "bad.yaml", "world: nowhere.xml\nagents: []\n");
  const std::string out = dir + "/out";
  const std::string cmd = std::string(HRISIM_BINARY) + " run " + path + " --out " + out + " 2>" + dir + "/err.txt";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  std::ifstream err(dir + "/err.txt");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("bad.yaml:1:"), std::string::npos) << text;
}

TEST(Cli, UnknownOptionExitsWithStatus2) {
  const std::string cmd = std::string(HRISIM_BINARY) + " run --bogus x.yaml 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace
}  // namespace hrisim
