// Every registered entry of the other five families (the built-ins and the test plugins) through
// the same cases: cost models, velocity modes and action selectors on fixed inputs; robot
// controllers and human behaviours in a short trial in two worlds, without an error or a NaN pose.
// A new entry is tested the moment it is registered; one that needs parameters to run names them
// in kControllerParams / kBehaviourParams below, and a registered entry without them fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "agents/human_behaviours/registry.h"
#include "agents/robot_controllers/registry.h"
#include "common/params.h"
#include "execution/velocity_modes/registry.h"
#include "fixture.h"
#include "planning/cost_models/registry.h"
#include "sim/trial.h"
#include "tasks/action_selectors/registry.h"

namespace hrisim {
namespace {

TEST(CostModelConformance, EveryRegisteredModelFillsAFiniteLayer) {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {6, 4}, 0.15);
  for (int y = 0; y < grid.height; ++y) grid.occupied[grid.Index({20, y})] = 1;
  const std::vector<HumanEstimate> humans = {
      {.position_m = {2.0, 2.0}, .velocity_mps = {0.5, 0.0}, .yaw_rad = 0.0, .radius_m = 0.25},
      {.position_m = {4.5, 1.0}, .velocity_mps = {0.0, 0.0}, .yaw_rad = 1.0, .radius_m = 0.3}};
  for (const std::string& name : CostModels().Names()) {
    SCOPED_TRACE(name);
    const std::unique_ptr<CostModel> model = MakeCostModel(name);
    ASSERT_TRUE(model);
    EXPECT_EQ(model->name(), name);
    CostLayer layer;
    for (int repeat = 0; repeat < 2; ++repeat) {  // a reused layer gives the same result
      model->Evaluate(grid, humans, &layer);
      ASSERT_EQ(layer.width, grid.width);
      ASSERT_EQ(layer.height, grid.height);
      EXPECT_EQ(layer.directional, model->directional());
      ASSERT_EQ(layer.blocked.size(), static_cast<size_t>(grid.num_cells()));
      ASSERT_EQ(layer.social.size(), static_cast<size_t>(grid.num_cells()) * (layer.directional ? kNumDirections : 1));
      int bad = 0;
      for (float v : layer.social) bad += !(std::isfinite(v) && v >= 0.0f && v <= layer.scale * 1.0001f);
      EXPECT_EQ(bad, 0) << "σ values outside [0, scale] or not finite";
    }
    model->Evaluate(grid, {}, &layer);
    int without_humans = 0;
    for (int i = 0; i < grid.num_cells(); ++i) without_humans += layer.blocked[i] || layer.MaxSocial(i) > 0.0f;
    EXPECT_EQ(without_humans, 0) << "no humans, no cost";
  }
}

TEST(VelocityModeConformance, EveryRegisteredModeStaysWithinZeroAndTheMaximum) {
  const std::vector<Vec2> path = {{0, 0}, {2, 0}, {4, 0}};
  const std::vector<std::vector<HumanEstimate>> scenes = {
      {},
      {{.position_m = {1.0, 0.0}, .velocity_mps = {0, 0}, .yaw_rad = 0, .radius_m = 0.25}},
      {{.position_m = {3.0, -1.5}, .velocity_mps = {0, 0.6}, .yaw_rad = kPi / 2, .radius_m = 0.25}}};
  for (const std::string& name : VelocityModes().Names()) {
    SCOPED_TRACE(name);
    const VelocityModeMaker make = PrepareVelocityMode(ParseYamlString("{type: " + name + "}", "conformance.yaml"));
    std::unique_ptr<VelocityMode> mode = make();
    for (const auto& humans : scenes) {
      mode->Reset();
      VelocityInput in;
      in.remaining_m = &path;
      in.humans = humans;
      in.max_speed_mps = 0.5;
      for (int step = 0; step < 40; ++step) {
        const double v = mode->SpeedLimit(in);
        ASSERT_TRUE(std::isfinite(v));
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, in.max_speed_mps + 1e-12);
        EXPECT_STRNE(VelocityPhaseName(mode->phase()), "?");
        in.command_mps = v;
        in.speed_mps = std::min(v, in.speed_mps + 0.05 * in.max_accel_mps2);
      }
    }
  }
}

TEST(ActionSelectorConformance, EveryRegisteredSelectorPicksACandidateOrNone) {
  const std::vector<TaskGoal> goals = {
      {.id = 0, .item = 0, .item_name = "a", .from = {"A", {1, 0, 0}}, .to = {"G", {0, 1, 0}}, .place = {}},
      {.id = 1, .item = 1, .item_name = "b", .from = {"B", {2, 0, 0}}, .to = {"G", {0, 1, 0}}, .place = {}}};
  const std::vector<TaskAction> candidates = {
      {.kind = ActionKind::kPick, .goal = 0, .item = 0, .location = "A", .pose = {1, 0, 0}},
      {.kind = ActionKind::kPick, .goal = 1, .item = 1, .location = "B", .pose = {2, 0, 0}}};
  const ActionCostFn cost = [](const TaskAction& a) { return a.pose.x_m * 10.0; };
  const LegCostFn leg = [](const Pose2& from, const Pose2& to) { return (to.position() - from.position()).norm(); };
  for (const std::string& name : ActionSelectors().Names()) {
    SCOPED_TRACE(name);
    std::unique_ptr<ActionSelector> selector =
        PrepareActionSelector(ParseYamlString("{type: " + name + "}", "conformance.yaml"))(leg);
    EXPECT_STREQ(selector->name(), name.c_str());
    EXPECT_FALSE(selector->Select({}, std::nullopt, Hands{}, goals, cost).has_value()) << "no candidates, no choice";
    const std::optional<ActionChoice> choice = selector->Select(candidates, std::nullopt, Hands{}, goals, cost);
    ASSERT_TRUE(choice.has_value());
    EXPECT_TRUE(choice->action.goal == 0 || choice->action.goal == 1);
    EXPECT_FALSE(std::isinf(choice->cost) && choice->cost < 0);
  }
}

// Two worlds with their sites: the thesis' crossing room and the lab.
struct World {
  std::string file, robot_start, robot_goal, human_start, human_goal;
};
const World kWorlds[] = {{"crossing_room", "robot_start", "robot_goal", "human_start", "human_goal"},
                         {"lab", "robot_south", "robot_north", "human_start", "human_goal"}};

std::string Replace(std::string text, const std::map<std::string, std::string>& vars) {
  for (const auto& [key, value] : vars)
    for (std::size_t p = text.find(key); p != std::string::npos; p = text.find(key)) text.replace(p, key.size(), value);
  return text;
}

// A controller's map for the conformance trial; `{}` = its defaults. $RG is the world's robot goal.
const std::map<std::string, std::string> kControllerParams = {
    {"go_to_goal", "{type: go_to_goal}"},
    {"hanp", "{type: hanp, cost_model: context, velocity_mode: keep_distance}"},
    {"external", "{type: external, command: [python3, $SRC/examples/planners/straight_to_goal.py]}"},
    {"plugin", std::string("{type: plugin, library: ") + HRISIM_EXAMPLE_PLUGIN + "}"},
    // task: its own world (the kitchen), below
};
// A behaviour's map; $HG is the world's human goal.
const std::map<std::string, std::string> kBehaviourParams = {
    {"script", "{type: script, steps: [{move_to: $HG, speed_mps: 0.6}]}"},
    {"walking", "{type: walking, goal: $HG}"},
    {"social_force", "{type: social_force, goal: $HG}"},
    {"orca", "{type: orca, goal: $HG}"},
    {"power_law", "{type: power_law, goal: $HG}"},
    {"pacing", "{type: pacing, to: $HG, speed_mps: 0.5, laps: 1}"},
    {"replay", "{type: replay, recording: $SRC/models/recordings/zara01, track: 1, t0_s: 0}"},
};

constexpr const char* kTrial = R"(
world: $WORLDS/$MAP.xml
timing: {timeout_s: 8}
agents:
  - name: robot
    kind: robot
    start: $RS
    goal: $RG
    limits: {max_speed_mps: 0.5}
    controller: $CONTROLLER
  - name: person
    kind: human
    start: $HS
    behaviour: $BEHAVIOUR
)";

// Runs the trial and checks it ran: no error, every recorded pose finite.
void ExpectARunningTrial(const std::string& yaml) {
  const Scenario s = test::ScenarioFromYaml(yaml);
  TrialOptions options;
  options.record_trajectory = true;
  const TrialResult r = RunTrial(s, 7, options);
  EXPECT_NE(r.outcome, TrialOutcome::kError) << r.message;
  ASSERT_FALSE(r.trajectory.empty());
  int bad = 0;
  for (const TrajectorySample& t : r.trajectory)
    for (const Pose2& p : t.poses) bad += !(std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad));
  EXPECT_EQ(bad, 0) << "NaN or infinite poses";
  for (const AgentResult& a : r.agents) EXPECT_TRUE(std::isfinite(a.path_length_m)) << a.name;
}

std::map<std::string, std::string> Vars(const World& w, const std::string& controller, const std::string& behaviour) {
  return {{"$CONTROLLER", controller}, {"$BEHAVIOUR", behaviour}, {"$MAP", w.file},      {"$RS", w.robot_start},
          {"$RG", w.robot_goal},       {"$HS", w.human_start},    {"$HG", w.human_goal}, {"$SRC", test::SourceDir()}};
}

TEST(RobotControllerConformance, EveryRegisteredControllerRunsInTwoWorlds) {
  for (const std::string& name : RobotControllers().Names()) {
    SCOPED_TRACE(name);
    if (name == "task") continue;  // KitchenTaskRuns
    const auto params = kControllerParams.find(name);
    ASSERT_NE(params, kControllerParams.end())
        << "controller '" << name << "' has no conformance parameters: add it to kControllerParams";
    for (const World& w : kWorlds) {
      SCOPED_TRACE(w.file);
      ExpectARunningTrial(
          Replace(kTrial, Vars(w, params->second, "{type: script, steps: [{move_to: $HG, speed_mps: 0.6}]}")));
    }
  }
}

// The task controller needs items and locations: the kitchen, on both bases.
TEST(RobotControllerConformance, KitchenTaskRuns) {
  for (const char* model : {"b21", "b21_planar"}) {
    SCOPED_TRACE(model);
    ExpectARunningTrial(std::string(R"(
world: $WORLDS/kitchen.xml
timing: {timeout_s: 8}
agents:
  - name: R
    kind: robot
    model: )") + model + R"(
    start: robot_start
    controller:
      type: task
      goals: [{item: knife_B, from: B, to: G}]
  - name: H
    kind: human
    start: human_start
    behaviour: {type: script, steps: [{move_to: P, speed_mps: 1.0}]}
items:
  - {name: knife_B, kind: knife, at: item_B}
)");
  }
}

TEST(HumanBehaviourConformance, EveryRegisteredBehaviourRunsInTwoWorlds) {
  for (const std::string& name : HumanBehaviours().Names()) {
    SCOPED_TRACE(name);
    const auto params = kBehaviourParams.find(name);
    ASSERT_NE(params, kBehaviourParams.end())
        << "behaviour '" << name << "' has no conformance parameters: add it to kBehaviourParams";
    for (const World& w : kWorlds) {
      SCOPED_TRACE(w.file);
      ExpectARunningTrial(Replace(kTrial, Vars(w, "{type: hanp}", params->second)));
    }
  }
}

}  // namespace
}  // namespace hrisim
