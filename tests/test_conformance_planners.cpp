// Every registered global planner (the built-ins and the test plugins) through the same cases,
// in OMPL's manner: the contract of planning/global_planners/global_planner.h, checked for each
// name in GlobalPlanners().Names(), so a new planner is tested the moment it is registered.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "common/config.h"
#include "common/config_error.h"
#include "common/params.h"
#include "planning/cost_models/registry.h"
#include "planning/global_planners/astar.h"
#include "planning/global_planners/registry.h"

namespace hrisim {
namespace {

// A 6 m × 4 m room on a 15 cm grid with a wall across x ∈ [2.7, 3.0] m, open for y > 3 m, and a
// closed 0.9 m box around (5.25, 0.75) m.
OccupancyGrid ConformanceGrid() {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {6, 4}, 0.15);
  auto block = [&](int x, int y) {
    grid.occupied[grid.Index({x, y})] = 1;
    grid.obstacle[grid.Index({x, y})] = 1;
  };
  for (int y = 0; y < 20; ++y) block(18, y), block(19, y);
  for (int x = 32; x <= 38; ++x) block(x, 2), block(x, 8);
  for (int y = 2; y <= 8; ++y) block(32, y), block(38, y);
  return grid;
}

struct Case {
  std::string what;
  Vec2 start_m, goal_m;
  bool found;
  PlanStatus status;
};

const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = {
      {"a free path", {0.5, 0.5}, {1.9, 2.3}, true, PlanStatus::kFound},
      {"off-grid-centre ends", {0.41, 0.37}, {2.13, 1.01}, true, PlanStatus::kFound},
      {"start off the map", {-1.0, 0.5}, {1.0, 1.0}, false, PlanStatus::kStartOffMap},
      {"goal off the map", {0.5, 0.5}, {6.5, 1.0}, false, PlanStatus::kGoalOffMap},
      {"start in a wall", {2.8, 1.0}, {1.0, 1.0}, false, PlanStatus::kStartBlocked},
      {"goal in a wall", {0.5, 0.5}, {2.8, 1.0}, false, PlanStatus::kGoalBlocked},
      {"goal enclosed", {0.5, 0.5}, {5.25, 0.75}, false, PlanStatus::kNoPath},
  };
  return cases;
}

// The contract violations of one planner entry, one line each (empty: it conforms). Statuses are
// checked where the planner cannot know better (off the map, in a wall); "no path" may be any
// failure status, since a planner that searches less than astar finds less.
std::vector<std::string> PlannerViolations(const Registry<GlobalPlannerFactory>::Entry& entry) {
  std::vector<std::string> out;
  const OccupancyGrid grid = ConformanceGrid();
  const std::unique_ptr<CostModel> model = MakeCostModel("static");
  CostLayer layer;
  model->Evaluate(grid, {}, &layer);
  const GlobalPlannerMaker make = entry.make(DefaultsNode("planner"), {model->neighborhood(), model->directional()});
  if (!make) return {"its factory returned no maker"};
  std::unique_ptr<GlobalPlanner> planner = make();
  for (const Case& c : Cases()) {
    const PlanResult r = planner->Plan(grid, layer, c.start_m, c.goal_m);
    const std::string at = fmt::format("{}: {}", entry.name, c.what);
    if (r.found() != (r.status == PlanStatus::kFound)) out.push_back(at + ": found() disagrees with status");
    if (r.found()) {
      if (!r.failure.empty()) out.push_back(at + ": found, with a failure text '" + r.failure + "'");
      if (r.path_m.size() < 2) {
        out.push_back(at + ": found, with fewer than two path points");
        continue;
      }
      if (r.path_m.front() != c.start_m) out.push_back(at + ": the path does not start exactly at the start");
      if (r.path_m.back() != c.goal_m) out.push_back(at + ": the path does not end exactly at the goal");
      for (const Vec2& p : r.path_m) {
        Cell cell;
        if (!WorldToCell(grid, p, &cell) || grid.occupied[grid.Index(cell)]) {
          out.push_back(at + fmt::format(": the path passes ({:.2f}, {:.2f}), off the map or in a wall", p.x(), p.y()));
          break;
        }
      }
      if (!(r.length_m > 0) || !std::isfinite(r.cost)) out.push_back(at + ": found, with no length or cost");
    } else {
      if (r.failure.empty()) out.push_back(at + ": not found, and no reason given");
      if (!r.path_m.empty()) out.push_back(at + ": not found, yet a path");
    }
    if (c.found && !r.found()) out.push_back(at + ": expected a path, got '" + r.failure + "'");
    if (!c.found && r.found()) out.push_back(at + ": expected no path, got one");
    if (!c.found && c.status != PlanStatus::kNoPath && r.status != c.status)
      out.push_back(at + fmt::format(": status {} (expected {})", PlanStatusName(r.status), PlanStatusName(c.status)));
  }
  // The capability flag is what PrepareGlobalPlanner acts on, for a registered planner: one that
  // does not read direction-dependent costs is refused with ContextCost, one that does is not.
  const std::vector<std::string> registered = GlobalPlanners().Names();
  if (std::find(registered.begin(), registered.end(), entry.name) != registered.end()) {
    const std::unique_ptr<CostModel> context = MakeCostModel("context");
    const bool reads = make()->reads_directions();
    std::string refusal;
    try {
      PrepareGlobalPlanner(ParseYamlString("{type: " + entry.name + "}", "conformance.yaml"), *context);
    } catch (const ConfigError& e) {
      refusal = e.what();
    }
    if (reads && !refusal.empty()) out.push_back(entry.name + ": reads directions, yet refused: " + refusal);
    if (!reads && refusal.find("direction-dependent") == std::string::npos)
      out.push_back(entry.name + ": ignores directions, yet accepted with ContextCost");
  }
  return out;
}

TEST(PlannerConformance, EveryRegisteredPlannerKeepsTheContract) {
  const std::vector<std::string> names = GlobalPlanners().Names();
  ASSERT_GE(names.size(), 2u) << "the built-ins and the test plugin";
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    for (const std::string& v : PlannerViolations(GlobalPlanners().Find(name))) ADD_FAILURE() << v;
  }
}

// The conformance check catches a planner that returns a path not ending at the goal: astar's
// result with the last point moved 10 cm short, as a planner that forgot to replace the goal
// cell's centre by the goal would.
class ShortOfTheGoal final : public GlobalPlanner {
 public:
  PlanResult Plan(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m) override {
    PlanResult r = astar_->Plan(grid, costs, start_m, goal_m);
    if (r.found()) r.path_m.back() -= Vec2(0.1, 0.0);
    return r;
  }
  bool reads_directions() const override { return true; }

 private:
  std::unique_ptr<GlobalPlanner> astar_ = MakeAstar(Neighborhood::kSixteen);
};

TEST(PlannerConformance, CatchesAPathNotEndingAtTheGoal) {
  const Registry<GlobalPlannerFactory>::Entry broken{
      "short_of_the_goal", "a broken planner", {}, [](const ConfigNode&, const PlannerContext&) -> GlobalPlannerMaker {
        return [] { return std::make_unique<ShortOfTheGoal>(); };
      }};
  const std::vector<std::string> violations = PlannerViolations(broken);
  ASSERT_FALSE(violations.empty());
  int not_at_goal = 0;
  for (const std::string& v : violations)
    not_at_goal += v.find("does not end exactly at the goal") != std::string::npos;
  EXPECT_EQ(not_at_goal, 2) << "both cases with a path";
}

// A planner that reports success without a status and a failure without a reason.
class Careless final : public GlobalPlanner {
 public:
  PlanResult Plan(const OccupancyGrid&, const CostLayer&, Vec2, Vec2) override { return {}; }
  bool reads_directions() const override { return false; }
};

TEST(PlannerConformance, CatchesAFailureWithoutAReason) {
  const Registry<GlobalPlannerFactory>::Entry careless{
      "careless", "a broken planner", {}, [](const ConfigNode&, const PlannerContext&) -> GlobalPlannerMaker {
        return [] { return std::make_unique<Careless>(); };
      }};
  const std::vector<std::string> violations = PlannerViolations(careless);
  int no_reason = 0;
  for (const std::string& v : violations) no_reason += v.find("no reason given") != std::string::npos;
  EXPECT_EQ(no_reason, static_cast<int>(Cases().size()));
}

}  // namespace
}  // namespace hrisim
