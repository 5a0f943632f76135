// Cost models and the planner on E1's crossing geometry (thesis §2.5, §3.3.1, §3.3.3; docs/models.md#cost-models).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/social_planner.h"
#include "execution/conflict.h"
#include "planning/cost_models/cost_model.h"
#include "world/world.h"
#include "common/rng.h"
#include "planning/social_costs.h"
#include "planning/cost_models/builtin_params.h"
#include "planning/cost_models/registry.h"

namespace hrisim {
namespace {

void ThrowMujocoError(const char* msg) { throw std::runtime_error(std::string("MuJoCo: ") + msg); }
const bool kMujocoErrorHandlerInstalled = [] {
  if (mju_user_error == nullptr) mju_user_error = ThrowMujocoError;
  return true;
}();

// E1's open room: walls on x = −1 and 4.5, y = −0.5 and 5.0 (models/worlds/crossing_room.xml; §3.3.1), 1.5 m tall.
constexpr const char* kE1Xml = R"(<mujoco><worldbody>
    <geom type="plane" size="4 4 0.1"/>
    <geom type="box" pos="1.75 -0.5 0.75" size="2.8 0.05 0.75"/>
    <geom type="box" pos="1.75 5.0 0.75" size="2.8 0.05 0.75"/>
    <geom type="box" pos="-1 2.25 0.75" size="0.05 2.8 0.75"/>
    <geom type="box" pos="4.5 2.25 0.75" size="0.05 2.8 0.75"/>
  </worldbody></mujoco>)";

OccupancyGrid E1Grid() {
  // 15 cm, 0.26 m inflation
  const OccupancyGrid grid = RasterizeStatic(LoadMjcfString(kE1Xml, "E1 room").get(), GridConfig{});
  return grid;
}

constexpr double kCell = 0.15;
const Vec2 kRobotStart(0.6, 2.4);
const Vec2 kRobotGoal(3.5, 2.4);

HumanEstimate Human(Vec2 p, Vec2 v) {
  HumanEstimate h;
  h.position_m = p;
  h.velocity_mps = v;
  h.yaw_rad = std::atan2(v.y(), v.x());
  h.radius_m = 0.25;
  return h;
}
// The interferer of E1 walks (1.5, 4.0) → (1.5, 0.3) at 0.2 m/s; at the conflict it is at
// about (1.5, 3.0), 0.6 m above the robot's line.
const HumanEstimate kInterferer = Human({1.5, 3.0}, {0.0, -0.2});
// A head-on walker on the robot's line, coming towards it.
const HumanEstimate kHeadOn = Human({2.4, 2.4}, {-0.2, 0.0});

double MaxLateralDeviation(const PlanResult& r) {
  double dev = 0.0;
  for (const Vec2& p : r.path_m) dev = std::max(dev, std::abs(p.y() - kRobotStart.y()));
  return dev;
}

PlanResult PlanE1(const std::string& model, const HumanEstimate& human, SocialPlanner** keep = nullptr) {
  static const OccupancyGrid grid = E1Grid();
  static std::vector<std::unique_ptr<SocialPlanner>> planners;
  planners.push_back(std::make_unique<SocialPlanner>(MakeCostModel(model)));
  if (keep != nullptr) *keep = planners.back().get();
  const HumanEstimate humans[] = {human};
  return planners.back()->Plan(grid, humans, kRobotStart, kRobotGoal);
}

TEST(NavPlanner, RegistryListsTheModelsAndRejectsUnknownNames) {
  ASSERT_TRUE(kMujocoErrorHandlerInstalled);
  // The built-in ones first, in this order (a test may have added its own after them).
  const std::vector<std::string> names = CostModels().Names();
  ASSERT_GE(names.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 5),
            (std::vector<std::string>{"none", "static", "optimistic", "optimistic_predictive", "context"}));
  for (const std::string& name : names) EXPECT_EQ(MakeCostModel(name)->name(), name);
  EXPECT_TRUE(MakeCostModel("context")->directional());
  EXPECT_FALSE(MakeCostModel("static")->directional());
  EXPECT_EQ(MakeCostModel("context")->neighborhood(), Neighborhood::kForwardSixteen);
  EXPECT_EQ(MakeCostModel("static")->neighborhood(), Neighborhood::kSixteen);
  try {
    MakeCostModel("contxt");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 ("unknown cost model 'contxt'; known: none, static, optimistic, optimistic_predictive, context" +
                  std::string(names.size() > 5 ? ", " : "") +
                  [&] {
                    std::string more;
                    for (std::size_t i = 5; i < names.size(); ++i) more += (i > 5 ? ", " : "") + names[i];
                    return more;
                  }())
                     .c_str());
  }
}

TEST(NavPlanner, E1GridMatchesTheRoom) {
  const OccupancyGrid grid = E1Grid();
  EXPECT_NEAR(grid.origin_m.x(), -1.05, 1e-9);
  EXPECT_NEAR(grid.origin_m.y(), -0.55, 1e-9);
  EXPECT_EQ(grid.width, 38);
  EXPECT_EQ(grid.height, 38);
  Cell c;
  ASSERT_TRUE(WorldToCell(grid, {-0.8, 2.4}, &c));  // centre −0.825: 0.125 m from the wall face
  EXPECT_TRUE(grid.occupied[grid.Index(c)]);
  ASSERT_TRUE(WorldToCell(grid, {-0.7, 2.4}, &c));  // centre −0.675: 0.275 m > 0.26 m
  EXPECT_FALSE(grid.occupied[grid.Index(c)]);
  ASSERT_TRUE(WorldToCell(grid, kRobotStart, &c));
  EXPECT_FALSE(grid.occupied[grid.Index(c)]);
}

TEST(NavPlanner, CostModelsBlockOrChargeTheHumansDisc) {
  const OccupancyGrid grid = E1Grid();
  const HumanEstimate humans[] = {kInterferer};
  Cell at_human, near_line;
  ASSERT_TRUE(WorldToCell(grid, kInterferer.position_m, &at_human));
  ASSERT_TRUE(WorldToCell(grid, {1.5, 2.4}, &near_line));
  const int i = grid.Index(at_human), j = grid.Index(near_line);
  CostLayer layer;
  MakeCostModel("none")->Evaluate(grid, humans, &layer);
  EXPECT_EQ(layer.blocked[i], 0);
  EXPECT_EQ(layer.Social(i, 0), 0.0f);
  MakeCostModel("static")->Evaluate(grid, humans, &layer);
  EXPECT_EQ(layer.blocked[i], 1);
  EXPECT_EQ(layer.blocked[j], 0) << "0.6 m away is outside the 0.51 m collision radius";
  EXPECT_GT(layer.Social(j, 0), 0.3f);
  MakeCostModel("optimistic")->Evaluate(grid, humans, &layer);
  EXPECT_EQ(layer.blocked[i], 0);
  EXPECT_EQ(layer.Social(i, 0), layer.scale) << "the maximum inside the disc";
  EXPECT_EQ(layer.scale, static_cast<float>(CostModelParams{}.social_scale));
  MakeCostModel("optimistic_predictive")->Evaluate(grid, humans, &layer);
  EXPECT_EQ(layer.blocked[i], 0);
  Cell ahead, behind;
  ASSERT_TRUE(WorldToCell(grid, {1.5, 2.2}, &ahead));
  ASSERT_TRUE(WorldToCell(grid, {1.5, 3.8}, &behind));
  EXPECT_GT(layer.Social(grid.Index(ahead), 0), 2 * layer.Social(grid.Index(behind), 0));
  MakeCostModel("context")->Evaluate(grid, humans, &layer);
  ASSERT_TRUE(layer.directional);
  EXPECT_EQ(layer.blocked[i], 0);
  // Crossing at 90° is compatible (φ = 0); entering the same cell against the walker is not.
  EXPECT_EQ(layer.Social(j, 0), 0.0f);   // heading +x
  EXPECT_GT(layer.Social(j, 4), 0.3f);   // heading +y, head-on to a walker going −y
  EXPECT_EQ(layer.Social(j, 12), 0.0f);  // heading −y, walking along with it
  EXPECT_GT(layer.MaxSocial(j), 0.3f);
}

TEST(NavPlanner, E1ContextPlansTheStraightLineStaticDetours) {
  const PlanResult context = PlanE1("context", kInterferer);
  ASSERT_TRUE(context.found()) << context.failure;
  EXPECT_LT(MaxLateralDeviation(context), kCell);
  EXPECT_NEAR(context.length_m, 2.9, 0.01);

  const PlanResult none = PlanE1("none", kInterferer);
  ASSERT_TRUE(none.found());
  EXPECT_NEAR(none.length_m, 2.9, 0.01);

  const PlanResult safe = PlanE1("static", kInterferer);
  ASSERT_TRUE(safe.found()) << safe.failure;
  EXPECT_GT(MaxLateralDeviation(safe), 2 * kCell) << "Static swerves away from the interferer (Fig 3.18)";
  EXPECT_GT(safe.length_m, 2.9 + 0.05);
  EXPECT_GT(safe.cost, context.cost);
}

TEST(NavPlanner, E1HeadOnMakesContextDeviateWithoutZigZag) {
  const PlanResult context = PlanE1("context", kHeadOn);
  ASSERT_TRUE(context.found()) << context.failure;
  EXPECT_GT(MaxLateralDeviation(context), 2 * kCell) << "a walker coming head-on is incompatible";
  // Forward restriction (Fig 2.10b): no heading change above 90° anywhere after the start.
  for (size_t i = 2; i < context.path_m.size(); ++i) {
    const Vec2 a = context.path_m[i - 1] - context.path_m[i - 2];
    const Vec2 b = context.path_m[i] - context.path_m[i - 1];
    if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
    EXPECT_GE(a.normalized().dot(b.normalized()), -1e-9) << "turn > 90° at waypoint " << i - 1;
  }
  // And it never heads back towards the start along the way.
  // (The last point is the exact goal, which replaces its cell's centre: up to half a cell back.)
  for (size_t i = 1; i < context.path_m.size(); ++i) {
    const double tolerance = i + 1 == context.path_m.size() ? 0.5 * kCell : 1e-9;
    EXPECT_GE(context.path_m[i].x() - context.path_m[i - 1].x(), -tolerance)
        << "reversal at " << i << " of " << context.path_m.size();
  }
  // The same walker seen as standing still is an obstacle to go around as well.
  HumanEstimate standing = kHeadOn;
  standing.velocity_mps = Vec2::Zero();
  const PlanResult stand = PlanE1("context", standing);
  ASSERT_TRUE(stand.found());
  EXPECT_GT(MaxLateralDeviation(stand), kCell);
}

// γ of the cheapest Static plan from `start` to E1's goal that passes `walker` on `side`: the
// cells of the walker's line on the other side are blocked.
PlanResult PlanE1Side(const HumanEstimate& walker, Vec2 start, PassingSide side) {
  static const OccupancyGrid grid = E1Grid();
  const HumanEstimate humans[] = {walker};
  CostLayer layer;
  MakeCostModel("static")->Evaluate(grid, humans, &layer);
  const Vec2 u = walker.velocity_mps.normalized();
  for (int i = 0; i < grid.num_cells(); ++i) {
    const Vec2 r = CellCenter(grid, grid.CellOf(i)) - walker.position_m;
    const bool on_line = std::abs(u.x() * r.y() - u.y() * r.x()) < 0.5 * kCell + 1e-9;
    const bool ahead = r.dot(u) > 0.0;
    if (on_line && ahead == (side == PassingSide::kBehind)) layer.blocked[i] = 1;
  }
  GridPlanner planner;
  return planner.Plan(grid, layer, start, kRobotGoal);
}

// Fig 3.18: the first plans pass in front of E1's interferer, and keep passing in front while the
// robot drives alongside it; only when the front detour has grown long (the interferer near the
// end of its walk) does a path behind it win. Behind a person is where HANP's visibility cost is
// highest, out to 2 m; in front only the safety bell (≈ 1 m) costs.
TEST(NavPlanner, E1StaticPlansInFrontFirstAndBehindOnlyLate) {
  const Vec2 walking(0.0, -0.2);
  const PlanResult first = PlanE1("static", Human({1.5, 3.8}, walking));
  ASSERT_TRUE(first.found()) << first.failure;
  {
    const HumanEstimate humans[] = {Human({1.5, 3.8}, walking)};
    EXPECT_EQ(PlanPassingSide(first.path_m, humans), PassingSide::kFront);
  }
  // Beside the interferer, 0.6 m to its west: still in front.
  const HumanEstimate beside = Human({1.5, 1.85}, walking);
  const PlanResult front = PlanE1Side(beside, {0.9, 1.85}, PassingSide::kFront);
  const PlanResult behind = PlanE1Side(beside, {0.9, 1.85}, PassingSide::kBehind);
  ASSERT_TRUE(front.found() && behind.found());
  EXPECT_LT(front.cost, behind.cost) << "front " << front.cost << " behind " << behind.cost;
  // Near the end of its walk (y = 0.5, the wall at −0.5) the way in front is long: behind wins.
  const HumanEstimate late = Human({1.5, 0.6}, walking);
  const PlanResult late_front = PlanE1Side(late, {0.9, 0.9}, PassingSide::kFront);
  const PlanResult late_behind = PlanE1Side(late, {0.9, 0.9}, PassingSide::kBehind);
  ASSERT_TRUE(late_behind.found());
  if (late_front.found()) {
    EXPECT_GT(late_front.cost, late_behind.cost);
  }
}

TEST(NavPlanner, SafePlanningFailsWhenTheHumanStandsOnTheGoal) {
  const PlanResult r = PlanE1("static", Human(kRobotGoal + Vec2(0.1, 0.0), Vec2::Zero()));
  EXPECT_FALSE(r.found());
  EXPECT_NE(r.failure.find("collision disc"), std::string::npos) << r.failure;
  const PlanResult optimistic = PlanE1("optimistic", Human(kRobotGoal + Vec2(0.1, 0.0), Vec2::Zero()));
  EXPECT_TRUE(optimistic.found()) << "optimistic planning goes to the goal and waits there (§3.2.4.1)";
}

// A 24 m room with a 1.5 m inner wall (occluding) and a crowd in it: some people beside the
// wall (hidden zones), most in the open. The cost models skip work for people with no occluder
// near (the open range, no line-of-sight tests); their layers must equal the plain definition
// (every person over the full range, every hidden-zone test) bit for bit, and so must the plans.
constexpr const char* kWalledRoomXml = R"(<mujoco><worldbody>
    <geom type="plane" size="13 13 0.1"/>
    <geom type="box" pos="0 -12 0.75" size="12 0.05 0.75"/>
    <geom type="box" pos="0 12 0.75" size="12 0.05 0.75"/>
    <geom type="box" pos="-12 0 0.75" size="0.05 12 0.75"/>
    <geom type="box" pos="12 0 0.75" size="0.05 12 0.75"/>
    <geom type="box" pos="1 1 0.75" size="0.05 3 0.75"/>
  </worldbody></mujoco>)";

std::vector<HumanEstimate> RoomCrowd(int n) {
  Rng rng(7);
  std::vector<HumanEstimate> out;
  for (int k = 0; k < n; ++k) {
    const Vec2 p(rng.Uniform(-11.5, 11.5), rng.Uniform(-11.5, 11.5));
    const Vec2 v = k % 4 == 0 ? Vec2::Zero() : Vec2(rng.Uniform(-1.2, 1.2), rng.Uniform(-1.2, 1.2));
    HumanEstimate h = Human(p, v);
    if (k % 4 == 0) h.yaw_rad = rng.Uniform(-kPi, kPi);
    out.push_back(h);
  }
  return out;
}

// The layer by the definition: every free cell against every person within the full range.
CostLayer ReferenceLayer(const std::string& model, const OccupancyGrid& grid,
                         const std::vector<HumanEstimate>& humans) {
  const CostModelParams params;
  CostLayer out;
  const bool context = model == "context";
  out.Reset(grid, context, static_cast<float>(params.social_scale));
  const double range_m = StaticCostRange(params.static_costs);
  for (const HumanEstimate& h : humans) {
    for (int i = 0; i < grid.num_cells(); ++i) {
      if (grid.occupied[i]) continue;
      const Vec2 p = CellCenter(grid, grid.CellOf(i));
      const double d2 = (p - h.position_m).squaredNorm();
      if (d2 > range_m * range_m) continue;
      if (!context) {
        out.social[i] = std::max(
            out.social[i], static_cast<float>(params.social_scale * StaticSocialCost(h, p, grid, params.static_costs)));
        continue;
      }
      const double s = h.moving() ? ContextDistanceFactor(h, p, params.context) : 1.0;
      if (s <= 0.0) continue;
      const float zeta =
          static_cast<float>(s * params.social_scale * StaticSocialCost(h, p, grid, params.static_costs));
      for (int d = 0; d < kNumDirections; ++d) {
        const float a =
            h.moving() ? static_cast<float>(ContextAngleFactor(h, DirectionVector(d), params.context)) : 1.0f;
        float& v = out.social[i * kNumDirections + d];
        v = std::max(v, zeta * a);
      }
    }
  }
  return out;
}

TEST(NavPlanner, CheapCostLayersEqualTheirDefinitionAndPlanTheSame) {
  const OccupancyGrid grid = RasterizeStatic(LoadMjcfString(kWalledRoomXml, "walled room").get(), GridConfig{});
  const std::vector<HumanEstimate> humans = RoomCrowd(120);
  const double hidden_m = StaticCostParams{}.hidden.range_m;
  const auto near = std::count_if(humans.begin(), humans.end(),
                                  [&](const HumanEstimate& h) { return OccludingNear(grid, h.position_m, hidden_m); });
  ASSERT_GT(near, 5) << "people beside the walls: the hidden-zone path runs";
  ASSERT_LT(near, 100) << "people in the open: the cheap path runs";
  EXPECT_LT(UnoccludedStaticCostRange(StaticCostParams{}), StaticCostRange(StaticCostParams{}));
  for (const std::string model : {"static", "context"}) {
    SCOPED_TRACE(model);
    const CostLayer reference = ReferenceLayer(model, grid, humans);
    SocialPlanner planner(MakeCostModel(model));
    const PlanResult plan = planner.Plan(grid, humans, {-11.3, -11.3}, {11.3, 11.3});
    const CostLayer& layer = planner.cost_layer();
    ASSERT_EQ(layer.social.size(), reference.social.size());
    EXPECT_EQ(std::memcmp(layer.social.data(), reference.social.data(), layer.social.size() * sizeof(float)), 0);
    EXPECT_GT(*std::max_element(layer.social.begin(), layer.social.end()), 0.0f);
    // The plan on the definition's layer: the same cells, the same cost.
    auto search = MakeAstar(MakeCostModel(model)->neighborhood());
    const PlanResult want = search->Plan(grid, reference, {-11.3, -11.3}, {11.3, 11.3});
    ASSERT_TRUE(want.found());
    ASSERT_TRUE(plan.found());
    EXPECT_EQ(plan.cost, want.cost);
    EXPECT_TRUE(plan.cells == want.cells);
  }
}

}  // namespace
}  // namespace hrisim
