// Pick-and-place tasks (thesis §4.1.6, Listing 4.1, Fig 4.5): action generation from goals and
// hands, the selector's hysteresis, the sequencer's states and pre-emption, and whole kitchen
// trials in which the items really end up at G in MuJoCo.
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "sim/trial.h"
#include "results/trials_csv.h"
#include "fixture.h"
#include "tasks/action_cost.h"
#include "tasks/action_generation.h"
#include "tasks/action_selectors/action_selector.h"
#include "tasks/sequencer.h"
#include "tasks/task_metrics.h"
#include "tasks/action_selectors/fixed_order.h"
#include "tasks/action_selectors/opportunistic.h"
#include "planning/cost_models/registry.h"

namespace hrisim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TaskGoal Goal(int id, int item, const std::string& from, const std::string& to, bool plate = false) {
  TaskGoal g;
  g.id = id;
  g.item = item;
  g.item_name = "item" + std::to_string(item);
  g.needs_both_hands = plate;
  g.from = {from, {static_cast<double>(id), 1.0, 0.0}};
  g.to = {to, {0.0, -1.0, 0.0}};
  return g;
}

std::vector<std::string> Describe(const std::vector<TaskAction>& actions) {
  std::vector<std::string> out;
  for (const TaskAction& a : actions)
    out.push_back(std::string(ActionKindName(a.kind)) + " " + std::to_string(a.item) + "@" + a.location);
  return out;
}

using Strings = std::vector<std::string>;

TEST(ActionGeneration, FreeHandsPickEveryItem) {
  const std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 11, "A", "G")};
  EXPECT_EQ(Describe(GenerateActions(goals, Hands{})), (Strings{"pick 10@B", "pick 11@A"}));
}

TEST(ActionGeneration, CarriedItemIsPlacedAndTheFreeHandMayPick) {
  const std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 11, "A", "G")};
  Hands h;
  ASSERT_TRUE(h.Take(10, false));
  EXPECT_EQ(Describe(GenerateActions(goals, h)), (Strings{"place 10@G", "pick 11@A"}));
}

TEST(ActionGeneration, CarryingTwoItemsOnlyPlaces) {
  const std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 11, "A", "G"), Goal(2, 12, "C", "G")};
  Hands h;
  ASSERT_TRUE(h.Take(10, false));
  ASSERT_TRUE(h.Take(11, false));
  EXPECT_FALSE(h.CanTake(false));
  EXPECT_EQ(Describe(GenerateActions(goals, h)), (Strings{"place 10@G", "place 11@G"}));
}

TEST(ActionGeneration, APlateNeedsBothHands) {
  const std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 20, "T", "G", /*plate=*/true)};
  EXPECT_EQ(Describe(GenerateActions(goals, Hands{})), (Strings{"pick 10@B", "pick 20@T"}));
  Hands one;
  ASSERT_TRUE(one.Take(10, false));
  EXPECT_EQ(Describe(GenerateActions(goals, one)), (Strings{"place 10@G"}));  // no plate with one hand
  Hands plate;
  ASSERT_TRUE(plate.Take(20, true));
  EXPECT_EQ(plate.FreeCount(), 0);
  EXPECT_EQ(plate.CarriedCount(), 1);
  EXPECT_EQ(Describe(GenerateActions(goals, plate)), (Strings{"place 20@G"}));  // and nothing else
  EXPECT_TRUE(plate.Release(20));
  EXPECT_EQ(plate.FreeCount(), 2);
}

// Costs by location, as a path-cost model would give them.
ActionCostFn CostByLocation(const std::map<std::string, double>* costs) {
  return [costs](const TaskAction& a) { return costs->at(a.location); };
}

TEST(ActionSelector, HysteresisKeepsTheCurrentOfTwoNearlyEqualActions) {
  const std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 11, "A", "G")};
  const std::vector<TaskAction> actions = GenerateActions(goals, Hands{});
  CostActionSelector selector({.hysteresis = 5.0});
  std::map<std::string, double> costs = {{"A", 40.0}, {"B", 41.0}};
  auto first = selector.Select(actions, std::nullopt, Hands{}, goals, CostByLocation(&costs));
  ASSERT_TRUE(first);
  EXPECT_EQ(first->action.location, "A");  // the cheaper one, both charged the hysteresis
  EXPECT_DOUBLE_EQ(first->cost, 45.0);
  // B becomes slightly cheaper, then A again, ...: the robot stays with A.
  for (int k = 0; k < 20; ++k) {
    costs = {{"A", 40.0 + (k % 2 ? 3.0 : -1.0)}, {"B", 40.0}};
    auto next = selector.Select(actions, first->action, Hands{}, goals, CostByLocation(&costs));
    EXPECT_EQ(next->action.location, "A") << k;
  }
  costs = {{"A", 40.0}, {"B", 34.0}};  // clearly better: switch
  EXPECT_EQ(selector.Select(actions, first->action, Hands{}, goals, CostByLocation(&costs))->action.location, "B");
  CostActionSelector none({.hysteresis = 0.0});  // without hysteresis the same wobble switches
  costs = {{"A", 41.0}, {"B", 40.0}};
  EXPECT_EQ(none.Select(actions, first->action, Hands{}, goals, CostByLocation(&costs))->action.location, "B");
}

TEST(ActionSelector, UnreachableActionsAreWaitedFor) {
  const std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 11, "A", "G")};
  const std::vector<TaskAction> actions = GenerateActions(goals, Hands{});
  CostActionSelector selector;
  std::map<std::string, double> costs = {{"A", kInf}, {"B", 50.0}};
  EXPECT_EQ(selector.Select(actions, std::nullopt, Hands{}, goals, CostByLocation(&costs))->action.location, "B");
  costs = {{"A", kInf}, {"B", kInf}};
  auto wait = selector.Select(actions, actions[1], Hands{}, goals, CostByLocation(&costs));
  EXPECT_EQ(wait->action.location, "A");  // the running one
  EXPECT_TRUE(std::isinf(wait->cost));
}

TEST(ActionSelector, SpareHandCostPrefersFillingTheSecondHand) {
  const std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 11, "A", "G")};
  Hands h;
  h.Take(10, false);
  const std::vector<TaskAction> actions = GenerateActions(goals, h);
  std::map<std::string, double> costs = {{"A", 15.0}, {"G", 14.5}};
  EXPECT_EQ(CostActionSelector({.hysteresis = 5.0})
                .Select(actions, std::nullopt, h, goals, CostByLocation(&costs))
                ->action.location,
            "G");
  EXPECT_EQ(CostActionSelector({.hysteresis = 5.0, .spare_hand_place_cost = 10.0})
                .Select(actions, std::nullopt, h, goals, CostByLocation(&costs))
                ->action.location,
            "A");
}

TEST(ActionSelector, FixedOrderFollowsThePlan) {
  const std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 11, "A", "G")};
  FixedOrderSelector fixed;
  std::map<std::string, double> costs = {{"A", 1.0}, {"B", 100.0}, {"G", 50.0}};
  EXPECT_EQ(fixed.Select(GenerateActions(goals, Hands{}), std::nullopt, Hands{}, goals, CostByLocation(&costs))
                ->action.location,
            "B");
  Hands h;
  h.Take(10, false);
  EXPECT_EQ(fixed.Select(GenerateActions(goals, h), std::nullopt, h, goals, CostByLocation(&costs))->action.location,
            "G");
}

// E4's kitchen in miniature (docs/action-selection.md): approach poses A and B on the counter
// 1.5 m apart, G 1.45 m in front of B; γ = 10 per metre of straight line, no humans.
const Pose2 kA{3.5, 3.95, 0.0}, kB{5.0, 3.95, 0.0}, kG{5.0, 2.5, 0.0};

std::vector<TaskGoal> KnivesToG() {
  std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 11, "A", "G")};
  goals[0].from.approach = kB;
  goals[1].from.approach = kA;
  for (TaskGoal& g : goals) g.to.approach = kG;
  return goals;
}

double Gamma(const Pose2& a, const Pose2& b) { return 10.0 * (a.position() - b.position()).norm(); }
const LegCostFn kStraightLegs = [](const Pose2& a, const Pose2& b) { return Gamma(a, b); };

// The rating now, from the robot at `robot`, with `blocked` locations unavailable (a human there).
ActionCostFn FromRobot(Pose2 robot, std::set<std::string> blocked = {}) {
  return [robot, blocked](const TaskAction& a) { return blocked.count(a.location) ? kInf : Gamma(robot, a.pose); };
}

CostActionSelector Completion(double hysteresis = 1.5, double fraction = 0.0) {
  return CostActionSelector({.hysteresis = hysteresis, .hysteresis_fraction = fraction}, kStraightLegs);
}

TEST(CompletionCost, TwoItemsForOnePlaceAreCarriedTogether) {
  const std::vector<TaskGoal> goals = KnivesToG();
  Hands b;
  ASSERT_TRUE(b.Take(10, false));
  // Holding B's knife at B: fetch A's and place both (B→A→G) rather than G→A→G.
  EXPECT_NEAR(CompletionCost(kB, goals, b, kStraightLegs), Gamma(kB, kA) + Gamma(kA, kG), 1e-9);
  // Nothing held, at G: either knife first, then the other, then back: the cheaper round.
  EXPECT_NEAR(CompletionCost(kG, goals, Hands{}, kStraightLegs), Gamma(kG, kB) + Gamma(kB, kA) + Gamma(kA, kG), 1e-9);
  // Both held at A: one trip to G; nothing open: 0.
  Hands both = b;
  ASSERT_TRUE(both.Take(11, false));
  EXPECT_NEAR(CompletionCost(kA, goals, both, kStraightLegs), Gamma(kA, kG), 1e-9);
  EXPECT_EQ(CompletionCost(kA, {}, Hands{}, kStraightLegs), 0.0);
  // A leg without a path makes the completion impossible.
  const LegCostFn no_way_to_a = [](const Pose2& a, const Pose2& b) {
    return (b.position() - kA.position()).norm() < 1e-9 ? kInf : Gamma(a, b);
  };
  const std::vector<TaskGoal> a_only = {goals[1]};
  EXPECT_TRUE(std::isinf(CompletionCost(kG, a_only, Hands{}, no_way_to_a)));
}

TEST(ActionSelector, CompletionFillsTheSpareHandWhereListing41PlacesFirst) {
  // Fig 4.8 A-30: R holds B's knife at B and H has left A. G is 5 cm nearer than A, so the
  // next-leg rating of Listing 4.1 places first (B-G-A-G); the completion fetches A (B-A-G).
  const std::vector<TaskGoal> goals = KnivesToG();
  Hands h;
  ASSERT_TRUE(h.Take(10, false));
  const std::vector<TaskAction> actions = GenerateActions(goals, h);
  EXPECT_EQ(
      CostActionSelector({.hysteresis = 1.5}).Select(actions, std::nullopt, h, goals, FromRobot(kB))->action.location,
      "G");
  CostActionSelector next_only({.hysteresis = 1.5, .rating = ActionRating::kNextAction}, kStraightLegs);
  EXPECT_EQ(next_only.Select(actions, std::nullopt, h, goals, FromRobot(kB))->action.location, "G");
  const auto choice = Completion().Select(actions, std::nullopt, h, goals, FromRobot(kB));
  EXPECT_EQ(choice->action.location, "A");
  EXPECT_NEAR(choice->cost, Gamma(kB, kA) + Gamma(kA, kG) + 1.5, 1e-9);  // rated with its completion
}

TEST(ActionSelector, ABusyHumanAtAMakesTheRobotPlaceFirst) {
  // Fig 4.8 A-80: H still stands at A when the pick at B ends: A is unavailable now, whatever
  // the completion would save, so R places at G first (B-G-A-G) and waits for A afterwards.
  const std::vector<TaskGoal> goals = KnivesToG();
  Hands h;
  ASSERT_TRUE(h.Take(10, false));
  const std::vector<TaskAction> actions = GenerateActions(goals, h);
  EXPECT_EQ(Completion().Select(actions, std::nullopt, h, goals, FromRobot(kB, {"A"}))->action.location, "G");
  Hands none;
  const std::vector<TaskGoal> a_only = {goals[1]};
  const auto wait =
      Completion().Select(GenerateActions(a_only, none), std::nullopt, none, a_only, FromRobot(kG, {"A"}));
  EXPECT_EQ(wait->action.location, "A");  // the only action left: waited for
  EXPECT_TRUE(std::isinf(wait->cost));
}

TEST(ActionSelector, CompletionSwitchesToTheFreedLocationWhenTheTripIsShorter) {
  // Fig 4.8 A-5: R heads for B; H leaves A when R is as far from A as from B. A-B-G is shorter
  // than B-A-G by |AG| - |BG| (≈ 0.64 m), which the next-leg rating cannot see: it keeps B.
  const std::vector<TaskGoal> goals = KnivesToG();
  const std::vector<TaskAction> actions = GenerateActions(goals, Hands{});
  const Pose2 robot{4.25, 2.6, 0.0};  // on the bisector of A and B
  ASSERT_NEAR(Gamma(robot, kA), Gamma(robot, kB), 1e-9);
  const TaskAction to_b = actions[0];
  ASSERT_EQ(to_b.location, "B");
  EXPECT_EQ(Completion().Select(actions, to_b, Hands{}, goals, FromRobot(robot))->action.location, "A");
  CostActionSelector next_only({.hysteresis = 1.5, .rating = ActionRating::kNextAction}, kStraightLegs);
  EXPECT_EQ(next_only.Select(actions, to_b, Hands{}, goals, FromRobot(robot))->action.location, "B");
  // While H stands on A, B it is.
  EXPECT_EQ(Completion().Select(actions, std::nullopt, Hands{}, goals, FromRobot(robot, {"A"}))->action.location, "B");
}

TEST(ActionSelector, HysteresisFractionGrowsWithTheRunningActionsCost) {
  const std::vector<TaskGoal> goals = {Goal(0, 10, "B", "G"), Goal(1, 11, "A", "G")};
  const std::vector<TaskAction> actions = GenerateActions(goals, Hands{});
  CostActionSelector selector({.hysteresis = 1.0, .hysteresis_fraction = 0.03});
  const TaskAction to_a = actions[1];
  std::map<std::string, double> costs = {{"A", 100.0}, {"B", 96.5}};  // gain 3.5 < 1 + 3
  EXPECT_EQ(selector.Select(actions, to_a, Hands{}, goals, CostByLocation(&costs))->action.location, "A");
  costs = {{"A", 100.0}, {"B", 95.5}};  // gain 4.5 > 4
  EXPECT_EQ(selector.Select(actions, to_a, Hands{}, goals, CostByLocation(&costs))->action.location, "B");
  costs = {{"A", 10.0}, {"B", 8.5}};  // a short path: the constant part alone (1.3)
  EXPECT_EQ(selector.Select(actions, to_a, Hands{}, goals, CostByLocation(&costs))->action.location, "B");
}

TEST(Sequencer, StatesCompletionAndFailure) {
  Sequencer seq(std::make_unique<CostActionSelector>());
  std::vector<int> completed, failed;
  seq.set_monitor({[&](const TaskGoal& g) { completed.push_back(g.id); },
                   [&](const TaskGoal& g, const std::string&) { failed.push_back(g.id); }});
  std::map<std::string, double> costs = {{"A", 10.0}, {"G", 10.0}};
  const ActionCostFn cost = CostByLocation(&costs);
  EXPECT_EQ(seq.Cycle(Hands{}, cost).kind, SequencerDecision::Kind::kNone);
  EXPECT_EQ(seq.state(), SequencerState::kIdle);
  seq.AddGoal(Goal(0, 11, "A", "G"));
  auto d = seq.Cycle(Hands{}, cost);
  EXPECT_EQ(d.kind, SequencerDecision::Kind::kStart);
  EXPECT_EQ(seq.state(), SequencerState::kExecuting);
  EXPECT_EQ(seq.Cycle(Hands{}, cost).kind, SequencerDecision::Kind::kContinue);
  seq.ActionFailed("slipped");
  EXPECT_EQ(seq.state(), SequencerState::kFailure);
  EXPECT_EQ(failed, std::vector<int>{0});
  EXPECT_EQ(seq.Cycle(Hands{}, cost).kind, SequencerDecision::Kind::kNone);  // remains until reset
  seq.Reset();
  EXPECT_EQ(seq.Cycle(Hands{}, cost).kind, SequencerDecision::Kind::kStart);  // retries the pick
  seq.ActionSucceeded();                                                      // a pick does not achieve the goal
  EXPECT_TRUE(completed.empty());
  Hands h;
  h.Take(11, false);
  d = seq.Cycle(h, cost);
  ASSERT_EQ(d.kind, SequencerDecision::Kind::kStart);
  EXPECT_EQ(d.choice->action.kind, ActionKind::kPlace);
  seq.ActionSucceeded();
  EXPECT_EQ(completed, std::vector<int>{0});
  EXPECT_EQ(seq.state(), SequencerState::kIdle);
  EXPECT_EQ(seq.preemptions(), 0);
}

TEST(Sequencer, GoalsCanChangeWhileRunning) {
  Sequencer seq(std::make_unique<CostActionSelector>());
  std::map<std::string, double> costs = {{"A", 30.0}, {"B", 10.0}};
  const ActionCostFn cost = CostByLocation(&costs);
  seq.AddGoal(Goal(0, 11, "A", "G"));
  EXPECT_EQ(seq.Cycle(Hands{}, cost).choice->action.location, "A");
  seq.AddGoal(Goal(1, 10, "B", "G"));  // a much cheaper goal arrives
  const auto d = seq.Cycle(Hands{}, cost);
  EXPECT_EQ(d.kind, SequencerDecision::Kind::kPreempt);
  EXPECT_EQ(d.choice->action.location, "B");
  EXPECT_TRUE(seq.RemoveGoal(1));  // and is withdrawn
  EXPECT_EQ(seq.Cycle(Hands{}, cost).kind, SequencerDecision::Kind::kPreempt);
  EXPECT_EQ(seq.current()->location, "A");
  EXPECT_EQ(seq.preemptions(), 1);  // the withdrawal dropped B; it was not an opportunity
}

TEST(Sequencer, FixedOrderNeverPreempts) {
  Sequencer seq(std::make_unique<FixedOrderSelector>(), {/*reselect_while_running=*/false});
  std::map<std::string, double> costs = {{"A", 1.0}, {"B", 100.0}};
  seq.AddGoal(Goal(0, 10, "B", "G"));
  seq.AddGoal(Goal(1, 11, "A", "G"));
  EXPECT_EQ(seq.Cycle(Hands{}, CostByLocation(&costs)).choice->action.location, "B");
  for (int k = 0; k < 5; ++k)
    EXPECT_EQ(seq.Cycle(Hands{}, CostByLocation(&costs)).kind, SequencerDecision::Kind::kContinue);
  EXPECT_EQ(seq.preemptions(), 0);
}

// The real cost model: a human stepping in front of the current target makes it expensive
// enough that the sequencer switches to the other one.
TEST(Sequencer, PreemptsWhenAHumanStepsInFrontOfTheTarget) {
  auto grid = std::make_shared<const OccupancyGrid>(MakeEmptyGrid({-1.0, -4.0}, {7.0, 4.0}, 0.15));
  PathCostEstimator estimator(grid, MakeCostModel("static"), MakeAstar(Neighborhood::kSixteen));
  TaskGoal a = Goal(0, 10, "A", "G"), b = Goal(1, 11, "B", "G");
  a.from.approach = {4.0, 0.8, 0.0};
  b.from.approach = {4.0, -1.0, 0.0};  // a little farther from the robot at (0, 0)
  Sequencer seq(std::make_unique<CostActionSelector>(CostSelectorConfig{.hysteresis = 5.0}));
  seq.AddGoal(a);
  seq.AddGoal(b);
  const ActionCostFn cost = [&](const TaskAction& act) { return estimator.Cost(act.pose.position()); };
  std::vector<HumanEstimate> humans;
  estimator.Begin({0.0, 0.0}, humans);
  EXPECT_EQ(seq.Cycle(Hands{}, cost).choice->action.location, "A");
  for (int k = 0; k < 3; ++k) {  // nothing changes: no switch
    estimator.Begin({0.5 * k, 0.1 * k}, humans);
    EXPECT_EQ(seq.Cycle(Hands{}, cost).kind, SequencerDecision::Kind::kContinue);
  }
  HumanEstimate h;
  h.position_m = {3.2, 0.7};  // steps in front of A, facing the robot
  h.yaw_rad = kPi;
  humans.push_back(h);
  estimator.Begin({1.0, 0.2}, humans);
  const auto d = seq.Cycle(Hands{}, cost);
  EXPECT_EQ(d.kind, SequencerDecision::Kind::kPreempt);
  EXPECT_EQ(d.choice->action.location, "B");
  EXPECT_EQ(seq.preemptions(), 1);
}

TEST(TaskMetrics, SequencesMergeRepeatedStopsAndClassify) {
  EXPECT_EQ(FormatLocationSequence({"B", "A", "G", "G"}), "B-A-G");
  EXPECT_EQ(FormatLocationSequence({"B", "G", "A", "G"}), "B-G-A-G");
  const std::vector<std::string> classes = {"B-G-A-G", "B-A-G", "A-B-G"};
  EXPECT_EQ(ClassifySequence("A-B-G", classes), 2);
  EXPECT_EQ(ClassifySequence("A-G-B-G", classes), -1);
}

// The E4 kitchen with short manipulation times: R moves both knives to G.
std::string KitchenTask(const std::string& selector, double human_wait_s, const std::string& extra = "") {
  return R"(
world: $WORLDS/kitchen.xml
timing: {timeout_s: 90, deadlock_window_s: 60}
agents:
  - name: R
    kind: robot
    model: b21_planar
    start: robot_start
    limits: {max_speed_mps: 0.5}
    controller:
      type: task
      action_selector: )" +
         selector + R"(
      pick_duration_s: 1
      place_duration_s: 1
      sequence_classes: [B-G-A-G, B-A-G, A-B-G]
      goals:
        - {item: knife_B, from: B, to: G, place_offset_m: [-0.06, 0]}
        - {item: knife_A, from: A, to: G, place_offset_m: [0.06, 0]}
      navigation: {cost_model: static}
)" + extra +
         R"(
  - name: H
    kind: human
    start: human_start
    behaviour:
      type: script
      steps: [{wait_s: )" +
         std::to_string(human_wait_s) + R"(}, {move_to: P, speed_mps: 1.0}]
items:
  - {name: knife_B, kind: knife, at: item_B}
  - {name: knife_A, kind: knife, at: item_A}
)";
}

double Metric(const Scenario& s, const TrialResult& r, const std::string& name) {
  for (const MetricValue& m : FlattenMetrics(s, r))
    if (m.name == name) return m.value;
  ADD_FAILURE() << "no metric " << name;
  return std::nan("");
}

std::string TextMetric(const Scenario& s, const TrialResult& r, const std::string& name) {
  for (const MetricValue& m : FlattenMetrics(s, r))
    if (m.name == name) return m.text;
  ADD_FAILURE() << "no metric " << name;
  return "";
}

TEST(TaskTrial, ItemsEndUpAtGInMujoco) {
  const Scenario s = test::ScenarioFromYaml(KitchenTask("fixed_order", 30));
  Trial trial(s, 1);
  while (trial.Step()) {
  }
  const TrialResult r = trial.Result();
  ASSERT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  EXPECT_EQ(r.message, "");
  const mjData* d = trial.data();
  const World& w = *s.world;
  const Pose2 g = w.SitePose("item_G");
  for (const auto& [name, dx] : {std::pair<std::string, double>{"knife_B", -0.06}, {"knife_A", 0.06}}) {
    const ItemHandle& it = w.items()[w.FindItem(name)];
    const double* q = d->qpos + it.qpos_adr;
    EXPECT_NEAR(q[0], g.x_m + dx, 0.02) << name;
    EXPECT_NEAR(q[1], g.y_m, 0.02) << name;
    EXPECT_NEAR(q[2], w.SiteHeight("item_G"), 0.005) << name;  // resting on the table
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(d->qvel[it.qvel_adr + k], 0.0, 1e-2) << name;
  }
  EXPECT_EQ(TextMetric(s, r, "R.task_sequence"), "B-G-A-G");
  EXPECT_EQ(TextMetric(s, r, "R.task_class"), "B-G-A-G");
  EXPECT_EQ(Metric(s, r, "R.sequence_class"), 1);
  EXPECT_EQ(Metric(s, r, "R.items_moved"), 2);
  EXPECT_EQ(Metric(s, r, "R.intention_switches"), 0);
  EXPECT_GT(Metric(s, r, "R.done_knife_A_s"), Metric(s, r, "R.done_knife_B_s"));
}

TEST(TaskTrial, OpportunisticRobotSwitchesToAWhenTheHumanLeavesEarly) {
  const Scenario s = test::ScenarioFromYaml(KitchenTask("opportunistic", 2));
  const TrialResult r = RunTrial(s, 1);
  ASSERT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  EXPECT_EQ(TextMetric(s, r, "R.task_sequence"), "A-B-G");
  EXPECT_GE(Metric(s, r, "R.intention_switches"), 1);  // it first headed for B
}

// Fig 4.8 A-30 in the kitchen: H leaves A while R picks at B. From B, G is 5 cm nearer than A:
// Listing 4.1's next-leg rating places first (B-G-A-G); the completion fetches A (B-A-G).
TEST(TaskTrial, CompletionFetchesTheSecondKnifeBeforePlacing) {
  for (const auto& [rating, expected] :
       {std::pair<std::string, std::string>{"completion", "B-A-G"}, {"next_action", "B-G-A-G"}}) {
    std::string yaml = KitchenTask("{type: opportunistic, rating: " + rating + "}", 12);
    yaml.replace(yaml.find("pick_duration_s: 1"), 18, "pick_duration_s: 8");
    const Scenario s = test::ScenarioFromYaml(yaml);
    const TrialResult r = RunTrial(s, 1);
    ASSERT_EQ(r.outcome, TrialOutcome::kSuccess) << rating << ": " << r.message;
    EXPECT_EQ(TextMetric(s, r, "R.task_sequence"), expected) << rating;
  }
}

TEST(TaskTrial, FailedGraspsAreRetriedAfterRecovery) {
  std::string yaml = KitchenTask("fixed_order", 0);
  yaml.replace(yaml.find("      pick_duration_s: 1"), 0,
               "      grasp_failure_probability: 0.5\n      failure_recovery_s: 0.5\n");
  const Scenario s = test::ScenarioFromYaml(yaml);
  const TrialResult r = RunTrial(s, 3);
  ASSERT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  EXPECT_GT(Metric(s, r, "R.grasp_failures"), 0);  // seed 3 slips at least once
  EXPECT_EQ(Metric(s, r, "R.action_failures"), Metric(s, r, "R.grasp_failures"));
  EXPECT_EQ(Metric(s, r, "R.picks"), 2);
  EXPECT_EQ(TextMetric(s, r, "R.task_sequence"), "B-G-A-G");
}

// Sleeping items (world/sleep.h) leave the task as it was: same sequence, times and places.
TEST(TaskTrial, SleepingItemsGiveTheTaskResultsOfATrialWithoutThem) {
  std::vector<double> done_s;
  std::vector<std::vector<double>> items_xyz;
  for (bool sleeping : {true, false}) {
    std::string yaml = KitchenTask("fixed_order", 5);
    yaml.replace(yaml.find("deadlock_window_s: 60}"), 22,
                 std::string("deadlock_window_s: 60, sleeping_items: ") + (sleeping ? "true}" : "false}"));
    const Scenario s = test::ScenarioFromYaml(yaml);
    Trial trial(s, 1);
    trial.RunUntil(1.0);
    // knife_B sleeps before R comes near; knife_A stays awake: H stands in front of it until t = 5 s.
    EXPECT_EQ(trial.item_sleep().sleeps(), sleeping ? 1 : 0);
    EXPECT_EQ(trial.item_sleep().asleep(s.world->FindItem("knife_B")), sleeping);
    EXPECT_FALSE(trial.item_sleep().asleep(s.world->FindItem("knife_A")));
    while (trial.Step()) {
    }
    const TrialResult r = trial.Result();
    ASSERT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
    if (sleeping) {
      EXPECT_GE(trial.item_sleep().wakes(), 2);  // each knife for its pick
    }
    EXPECT_EQ(Metric(s, r, "R.items_moved"), 2);
    done_s.push_back(Metric(s, r, "R.done_knife_A_s"));
    std::vector<double> xyz;
    for (const ItemHandle& it : s.world->items())
      for (int k = 0; k < 3; ++k) xyz.push_back(trial.data()->qpos[it.qpos_adr + k]);
    items_xyz.push_back(xyz);
  }
  EXPECT_NEAR(done_s[0], done_s[1], 0.5);
  for (std::size_t k = 0; k < items_xyz[0].size(); ++k) EXPECT_NEAR(items_xyz[0][k], items_xyz[1][k], 0.01) << k;
}

TEST(TaskTrial, ConfigErrorsNameTheirPlace) {
  std::string yaml = KitchenTask("opportunistic", 5);
  yaml.replace(yaml.find("item: knife_A"), 13, "item: spoon_Z");
  const std::string msg = test::ConfigErrorOf([&] { test::ScenarioFromYaml(yaml); });
  EXPECT_NE(msg.find("scenario.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no item 'spoon_Z'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("knife_B"), std::string::npos) << msg;  // lists the known ones
  yaml = KitchenTask("{type: opportunistic, rating: cheapest}", 5);
  EXPECT_NE(test::ConfigErrorOf([&] { test::ScenarioFromYaml(yaml); }).find("unknown rating 'cheapest'"),
            std::string::npos);
  yaml = KitchenTask("opportunistic", 5);
  yaml.replace(yaml.find("from: A,"), 8, "from: {site: A, offset_m: [0.2]},");
  EXPECT_NE(test::ConfigErrorOf([&] { test::ScenarioFromYaml(yaml); }).find("expected [dx_m, dy_m]"),
            std::string::npos);
  yaml = KitchenTask("sometimes", 5);
  EXPECT_NE(test::ConfigErrorOf([&] {
              test::ScenarioFromYaml(yaml);
            }).find("unknown action selector 'sometimes'; known: opportunistic, fixed_order"),
            std::string::npos);
}

}  // namespace
}  // namespace hrisim
