// Crowds at scale (docs/crowds.md#large-crowds, issue 29): ORCA against RVO2's own positions,
// the grid's k-nearest search against a full sort, the `crowds` generator's determinism, and a
// 2,000-person trial that compiles, steps and writes its results.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include "agents/crowd.h"
#include "common/config.h"
#include "common/rng.h"
#include "crowd/spatial_grid.h"
#include "fixture.h"
#include "results/trials_csv.h"
#include "sim/crowd_generator.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

TEST(Orca, CircleSwapHoldsToRvo2sOwnPositions) {
  // tests/data/reference/rvo2_circle_swap.yaml: RVO2 in double on this set-up, 300 steps.
  const YAML::Node ref = YAML::LoadFile(test::SourceDir() + "/tests/data/reference/rvo2_circle_swap.yaml");
  const int steps = ref["steps"].as<int>();
  const YAML::Node positions = ref["positions_m"];
  const int n = static_cast<int>(positions.size());
  ASSERT_EQ(n, 16);
  Crowd crowd;
  for (int k = 0; k < n; ++k) {
    CrowdMemberConfig c;
    c.model = CrowdModel::kOrca;
    c.orca.perturbation_mps = 0;  // RVO2's harness sets the exact preferred velocity
    c.speed_sd_mps = 0;           // v0 = 1.34 m/s
    const double a = 2 * kPi * k / n + 0.1 * std::sin(12.9898 * k);
    const double r = 4.0 + 0.2 * std::cos(7.3 * k);
    const Vec2 h(std::cos(a), std::sin(a));
    const Vec2 p = Vec2::Zero() + r * h;
    c.start = {p.x(), p.y(), 0};
    c.goals_m = {Vec2::Zero() - r * h};
    crowd.Join(c);
  }
  for (int k = 0; k < n; ++k) {
    Rng rng(MixSeed(1, k));
    crowd.Reset(k, rng);
  }
  double worst_m = 0;
  for (int k = 0; k < n; ++k) {
    const Pose2 at = crowd.PoseAt(k, steps * 0.02);
    const Vec2 want(positions[k][0].as<double>(), positions[k][1].as<double>());
    worst_m = std::max(worst_m, (at.position() - want).norm());
    EXPECT_NEAR(at.x_m, want.x(), 1e-9) << "agent " << k;
    EXPECT_NEAR(at.y_m, want.y(), 1e-9) << "agent " << k;
  }
  std::printf("[ ORCA circle swap of %d after %d steps: largest distance from RVO2's positions %.3g m ]\n", n, steps,
              worst_m);
}

TEST(SpatialGrid, NearestIsTheFullSortsFirstK) {
  // Points on a coarse lattice with repeats, so many distances tie: ties go to the lower index.
  std::mt19937 gen(5);
  std::uniform_int_distribution<int> u(-20, 20);
  std::vector<Vec2> pts(800);
  for (Vec2& p : pts) p = {0.5 * u(gen), 0.5 * u(gen)};
  for (double cell_m : {0.7, 3.0, 10.0}) {
    SpatialGrid g;
    g.Rebuild(pts, cell_m);
    std::vector<std::pair<double, int>> got;
    for (int q = 0; q < 200; ++q) {
      const int self = q % 3 == 0 ? -1 : q;
      const Vec2 c = self >= 0 ? pts[self] : Vec2(0.25 * u(gen), 0.25 * u(gen));
      const double radius_m = 0.5 + q % 7;
      const int k = q % 13;
      g.Nearest(c, radius_m, k, self, &got);
      std::vector<std::pair<double, int>> all;
      for (std::size_t j = 0; j < pts.size(); ++j)
        if (static_cast<int>(j) != self && (pts[j] - c).squaredNorm() <= radius_m * radius_m)
          all.emplace_back((pts[j] - c).squaredNorm(), static_cast<int>(j));
      std::sort(all.begin(), all.end());
      if (static_cast<int>(all.size()) > k) all.resize(k);
      EXPECT_EQ(got, all) << "cell " << cell_m << " query " << q;
    }
  }
}

// Two crowds in a 40 × 40 m hall: the people's names, starts and goals as generated.
std::vector<std::string> Generated(uint64_t crowd_seed) {
  const std::string yaml = fmt::format(R"(world: hall.xml
seed: 4
crowds:
  - {{name: east, count: 300, area: [[-18, -18], [-2, 18]], goals: [[[15, -18], [19, 18]], [-10, 0]],
     seed: {}, behaviour: {{type: orca, cycle: true}}}}
  - {{name: west, count: 200, area: [[2, -18], [18, 18]], goals: [[[-19, -18], [-15, 18]]],
     behaviour: {{type: social_force}}}}
)",
                                       crowd_seed);
  const ConfigNode root = ExpandCrowds(ParseYamlString(yaml, "crowds.yaml"), 4);
  std::vector<std::string> out;
  for (const YAML::Node& a : root.node["agents"]) out.push_back(YAML::Dump(a));
  return out;
}

TEST(CrowdGenerator, SamePeoplePerSeedOthersForAnotherSeed) {
  const std::vector<std::string> a = Generated(7), b = Generated(7), c = Generated(8);
  ASSERT_EQ(a.size(), 500u);
  EXPECT_EQ(a, b);
  // Another seed for `east` moves its people; `west` keeps the scenario's seed and its people.
  int east_moved = 0, west_moved = 0;
  for (std::size_t i = 0; i < a.size(); ++i) (i < 300 ? east_moved : west_moved) += a[i] != c[i];
  EXPECT_EQ(east_moved, 300);
  EXPECT_EQ(west_moved, 0);
  const YAML::Node first = YAML::Load(a[0]);
  EXPECT_EQ(first["name"].as<std::string>(), "east_0");
  EXPECT_EQ(first["behaviour"]["type"].as<std::string>(), "orca");
  EXPECT_EQ(first["behaviour"]["goals"].size(), 2u);
  const double gx = first["behaviour"]["goals"][0][0].as<double>();
  EXPECT_GE(gx, 15.0);
  EXPECT_LE(gx, 19.0);
  EXPECT_EQ(first["behaviour"]["goals"][1][0].as<double>(), -10.0);
}

TEST(CrowdGenerator, StartsKeepTheirSpacingAndAFullAreaIsRefused) {
  const std::string yaml = R"(world: hall.xml
crowds:
  - {name: c, count: 400, area: [[0, 0], [20, 20]], goals: [[30, 0]], spacing_m: 0.7, behaviour: {type: orca}}
)";
  const ConfigNode root = ExpandCrowds(ParseYamlString(yaml, "crowds.yaml"), 1);
  std::vector<Vec2> starts;
  for (const YAML::Node& a : root.node["agents"])
    starts.emplace_back(a["start"][0].as<double>(), a["start"][1].as<double>());
  ASSERT_EQ(starts.size(), 400u);
  double closest_m = 1e9;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    EXPECT_TRUE(starts[i].x() >= 0 && starts[i].x() <= 20 && starts[i].y() >= 0 && starts[i].y() <= 20);
    for (std::size_t j = i + 1; j < starts.size(); ++j) closest_m = std::min(closest_m, (starts[i] - starts[j]).norm());
  }
  EXPECT_GE(closest_m, 0.7);
  const std::string full = R"(world: hall.xml
crowds:
  - {name: c, count: 400, area: [[0, 0], [5, 5]], goals: [[30, 0]], behaviour: {type: orca}}
)";
  EXPECT_NE(test::ConfigErrorOf([&] {
              ExpandCrowds(ParseYamlString(full, "crowds.yaml"), 1);
            }).find("crowds.yaml:3:5: cannot place 400 people 0.6 m apart in a 5 × 5 m area"),
            std::string::npos);
}

TEST(YamlLimits, ManyPlainNodesAreReadAndAliasesAreCountedApart) {
  // 40,000 two-key maps: 120,001 nodes and no alias, as a 10,000-person file written out has.
  std::string many = "people:\n";
  for (int i = 0; i < 40000; ++i) many += fmt::format("  - {{a: {}, b: 2}}\n", i);
  EXPECT_EQ(ParseYamlString(many, "many.yaml")["people"].size(), 40000u);
  // An alias chain doubling 20 times stands for a million nodes.
  std::string chain = "a0: &a0 [x, x]\n";
  for (int k = 1; k <= 20; ++k) chain += fmt::format("a{}: &a{} [*a{}, *a{}]\n", k, k, k - 1, k - 1);
  EXPECT_NE(test::ConfigErrorOf([&] {
              ParseYamlString(chain, "chain.yaml");
            }).find("more than 100000 YAML nodes from aliases (an alias chain?)"),
            std::string::npos);
}

// An open hall, 60 × 60 m, sized for a few people as hrisim's worlds are (the trial sizes
// MuJoCo's buffers for the people itself).
constexpr const char* kHall = R"(<mujoco model="hall">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="implicit"/>
  <size njmax="300" nconmax="150" nstack="300000"/>
  <worldbody>
    <geom name="floor" type="plane" size="30 30 0.1"/>
  </worldbody>
</mujoco>
)";

// A crowd's trial with its cheap paths (pair distances of the robots only, distant people out
// of MuJoCo's collision pass) against the same trial with every pair and every person: the same
// collisions, overlaps, robot distances and motion; only two people's pair is no longer kept.
TEST(CrowdScale, CheapCrowdPathsReportWhatTheFullPassesReport) {
  const std::string dir = test::TempDir();
  test::WriteFile(dir, "hall.xml", kHall);
  auto load = [&](const std::string& timing) {
    return LoadScenario(test::WriteFile(dir, "crowd.yaml",
                                        fmt::format(R"(world: hall.xml
models_dir: {}/models
timing: {{timeout_s: 25{}}}
agents:
  - {{name: robot, kind: robot, start: [-15, 0, 0], goal: [15, 0], controller: {{type: go_to_goal}}}}
  - {{name: walker, kind: human, start: [15, 0], behaviour: {{type: script, steps: [{{move_to: [-15, 0], speed_mps: 1}}]}}}}
crowds:
  - {{name: e, count: 40, area: [[-12, -6], [-2, 6]], goals: [[[10, -6], [14, 6]]], behaviour: {{type: orca}}}}
  - {{name: w, count: 40, area: [[2, -6], [12, 6]], goals: [[[-14, -6], [-10, 6]]],
     behaviour: {{type: social_force}}}}
)",
                                                    test::SourceDir(), timing)));
  };
  const Scenario cheap = load(""), full = load(", pair_distances: all, cull_distant_people: false");
  const TrialResult a = RunTrial(cheap, 3), b = RunTrial(full, 3);
  ASSERT_NE(a.outcome, TrialOutcome::kError) << a.message;
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.agents.size(), 82u);
  double touches = 0;
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    EXPECT_EQ(a.agents[i].collisions, b.agents[i].collisions) << a.agents[i].name;
    EXPECT_EQ(a.agents[i].radius_overlaps, b.agents[i].radius_overlaps) << a.agents[i].name;
    EXPECT_EQ(a.agents[i].path_length_m, b.agents[i].path_length_m) << a.agents[i].name;
    if (i > 0) {
      EXPECT_EQ(a.agents[0].min_distance_m[i], b.agents[0].min_distance_m[i]) << a.agents[i].name;
    }
    touches += a.agents[i].collisions + a.agents[i].radius_overlaps;
  }
  EXPECT_EQ(a.agents[0].min_distance_to_humans_m, b.agents[0].min_distance_to_humans_m);
  EXPECT_GT(a.agents[0].collisions, 0) << "the walker meets the robot head-on: contacts to compare";
  EXPECT_GT(touches, a.agents[0].collisions) << "people overlap each other too";
  EXPECT_TRUE(std::isnan(a.agents[2].min_distance_m[3]));  // two people: not kept
  EXPECT_TRUE(std::isfinite(b.agents[2].min_distance_m[3]));
}

TEST(CrowdScale, TwoThousandPeopleCompileStepAndWriteTheirResults) {
  const std::string dir = test::TempDir();
  test::WriteFile(dir, "hall.xml", kHall);
  const std::string path = test::WriteFile(dir, "crowd.yaml",
                                           fmt::format(R"(world: hall.xml
models_dir: {}/models
timing: {{timeout_s: 0.2}}
crowds:
  - {{name: e, count: 1000, area: [[-28, -28], [-1, 28]], goals: [[[20, -28], [28, 28]]], behaviour: {{type: orca}}}}
  - {{name: w, count: 1000, area: [[1, -28], [28, 28]], goals: [[[-28, -28], [-20, 28]]],
     behaviour: {{type: social_force}}}}
)",
                                                       test::SourceDir()));
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario s = LoadScenario(path);
  ASSERT_EQ(s.agents.size(), 2000u);
  const TrialResult r = RunTrial(s, 1);
  EXPECT_NE(r.outcome, TrialOutcome::kError) << r.message;
  EXPECT_NEAR(r.sim_time_s, 0.2, 0.01);
  const std::string csv = FormatTrialsCsv(s, {TrialRow{"t1", "default", {}, r}});
  EXPECT_NE(csv.find("crowd.people"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
  std::printf("[ 2,000 people: loaded and ran 0.2 s in %.1f s ]\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace
}  // namespace hrisim
