// The plugin mechanism from outside the library (docs/architecture.md): a global planner, a
// cost model with its own parameter, a velocity mode and a human behaviour, each written in one
// file of tests/plugins/ and registered with one line, run in a sweep next to the built-in
// ones and listed by `hrisim list`'s formatter.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "agents/components.h"
#include "agents/human_behaviours/registry.h"
#include "agents/robot_controllers/registry.h"
#include "results/csv_table.h"
#include "batch/runner.h"
#include "batch/sweep.h"
#include "fixture.h"
#include "plugins/plugins.h"
#include "planning/global_planners/registry.h"

namespace hrisim {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// E1's crossing with the built-in stack and one variant per plugin.
constexpr const char* kSweep = R"(
name: plugins
world: $WORLDS/crossing_room.xml
seed: 3
trials: 1
timing: {timeout_s: 90, deadlock_window_s: 60}
agents:
  - name: robot
    kind: robot
    start: robot_start
    goal: robot_goal
    limits: {max_speed_mps: 0.2, max_accel_mps2: 0.5}
    controller: {type: hanp, cost_model: static, cell_size_m: 0.15, replan_rate_hz: 1, latency_s: 0.3,
                 velocity_mode: {type: projection, horizon_s: 5}}
  - name: interferer
    kind: human
    start: human_start
    behaviour: {type: script, steps: [{move_to: human_goal, speed_mps: 0.2}]}
variants:
  builtin: {}
  wide_berth: {agents.robot.controller.cost_model: {type: wide_berth, width_m: 1.2, social_scale: 20}}
  straight_line: {agents.robot.controller.planner: straight_line, agents.robot.controller.cost_model: none,
                  agents.robot.controller.safe_cost_model: none}
  creep: {agents.robot.controller.velocity_mode: {type: creep, radius_m: 2.5, factor: 0.25}}
  pacing: {agents.interferer.behaviour: {type: pacing, to: [1.5, 3.0], speed_mps: 0.4, laps: 2}}
)";

std::string Expand(std::string yaml) {
  const std::string token = "$WORLDS";
  for (std::size_t p = yaml.find(token); p != std::string::npos; p = yaml.find(token))
    yaml.replace(p, token.size(), test::SourceDir() + "/models/worlds");
  return yaml;
}

TEST(Plugins, RegisteredFromOutsideTheyAreListedWithTheirParameters) {
  test::RegisterTestPlugins();
  const std::string text = FormatFamilies(ListFamilies());
  for (const char* expected :
       {"global_planners (global planner)", "  straight_line ", "cost_models (cost model)", "  wide_berth ",
        "width_m = 1 ", "velocity_modes (velocity mode)", "  creep ", "factor = 0.25 ", "human_behaviours (behaviour)",
        "  pacing ", "laps = 1 ", "  astar ", "social_cost_length_m = 0.15 ", "  keep_distance ",
        "min_distance_m = 1.3 ", "action_selectors (action selector)", "hysteresis = 5 ", "replan_rate_hz = 1 ",
        "turn_in_place_deg = 28.6479"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  // The built-in one and the plugin are both registered (others may be: "contains", not the list).
  const std::vector<std::string> planners = GlobalPlanners().Names();
  for (const char* name : {"astar", "straight_line"})
    EXPECT_NE(std::find(planners.begin(), planners.end(), name), planners.end()) << name;
}

TEST(Plugins, RunInASweepNextToTheBuiltInOnes) {
  test::RegisterTestPlugins();
  const std::string dir = test::TempDir();
  const Sweep sweep = LoadSweep(test::WriteFile(dir, "plugins.yaml", Expand(kSweep)));
  ASSERT_EQ(sweep.configurations.size(), 5u);
  RunnerOptions ro;
  ro.out_dir = dir + "/out";
  ro.jobs = 2;
  ro.progress = false;
  const RunnerReport r = RunSweep(sweep, ro);
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.errors, 0u);
  const CsvTable t = ParseCsv(ReadAll(ro.out_dir + "/trials.csv"), "trials.csv");
  ASSERT_EQ(t.rows.size(), 5u);
  std::map<std::string, const CsvRecord*> by_variant;
  const int variant = ColumnIndex(t, "variant");
  for (const CsvRecord& row : t.rows) by_variant[row.fields[variant]] = &row;
  auto num = [&](const std::string& v, const std::string& column) {
    const int c = ColumnIndex(t, column);
    EXPECT_GE(c, 0) << column;
    return c < 0 ? NAN : std::stod(by_variant.at(v)->fields[c]);
  };
  for (const auto& [v, row] : by_variant)
    EXPECT_EQ(row->fields[ColumnIndex(t, "outcome")], "success") << v << ": " << row->text;

  // The straight-line planner drives the start–goal line; the built-in Static swerves.
  EXPECT_LT(num("straight_line", "robot.max_lateral_deviation_m"), 0.05);
  EXPECT_GT(num("builtin", "robot.max_lateral_deviation_m"), 0.2);
  // The wide bubble keeps the robot further from the interferer than Static.
  EXPECT_GT(num("wide_berth", "robot.min_distance_interferer_m"), num("builtin", "robot.min_distance_interferer_m"));
  // Creeping near people costs time.
  EXPECT_GT(num("creep", "robot.time_to_goal_s"), num("builtin", "robot.time_to_goal_s") + 2.0);
  // The pacing person walks out and back across the robot's line instead of crossing once: the
  // robot meets it at another place and time. (Every configuration of a sweep must write the
  // same columns, so a behaviour with metrics of its own runs in a sweep of its own.)
  EXPECT_NE(num("pacing", "robot.time_to_goal_s"), num("builtin", "robot.time_to_goal_s"));
  EXPECT_NE(num("pacing", "robot.min_distance_interferer_m"), num("builtin", "robot.min_distance_interferer_m"));
}

TEST(Plugins, CombinationsThatCannotWorkAndBadParametersAreRefusedAtLoad) {
  test::RegisterTestPlugins();
  std::string yaml = Expand(kSweep);
  // ContextCost's direction-dependent costs with a planner that ignores directions.
  std::string bad = yaml;
  bad.replace(bad.find("cost_model: static,"), 19, "cost_model: context, planner: straight_line,");
  std::string msg = test::ConfigErrorOf([&] { LoadSweep(test::WriteFile(test::TempDir(), "scenario.yaml", bad)); });
  EXPECT_NE(msg.find("scenario.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cost model 'context' gives direction-dependent costs"), std::string::npos) << msg;
  // A plugin's unknown parameter is rejected with its place, listing the allowed keys.
  bad = yaml;
  bad.replace(bad.find("cost_model: static,"), 19, "cost_model: {type: wide_berth, widht_m: 2},");
  msg = test::ConfigErrorOf([&] { LoadSweep(test::WriteFile(test::TempDir(), "scenario.yaml", bad)); });
  EXPECT_NE(msg.find("widht_m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("width_m"), std::string::npos) << msg;
  // An unknown planner lists the registered ones, plugins included.
  bad = yaml;
  bad.replace(bad.find("cost_model: static,"), 19, "cost_model: static, planner: rrt_star,");
  msg = test::ConfigErrorOf([&] { LoadSweep(test::WriteFile(test::TempDir(), "scenario.yaml", bad)); });
  EXPECT_NE(msg.find("unknown global planner 'rrt_star'; known: astar"), std::string::npos) << msg;
  EXPECT_NE(msg.find("straight_line"), std::string::npos) << msg;
  // astar's own neighbourhood wins over the cost model's; a bad one names the known ones.
  bad = yaml;
  bad.replace(bad.find("cost_model: static,"), 19, "cost_model: static, planner: {type: astar, neighborhood: 12},");
  msg = test::ConfigErrorOf([&] { LoadSweep(test::WriteFile(test::TempDir(), "scenario.yaml", bad)); });
  EXPECT_NE(msg.find("unknown neighborhood '12'; known: 8, 16, forward16"), std::string::npos) << msg;
}

}  // namespace
}  // namespace hrisim
