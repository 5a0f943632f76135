// The anticipatory power law (Karamouzas, Skinner & Guy 2014; docs/crowds.md#power-law): the
// force against hand-computed values and a finite-difference gradient of E(τ), two people
// head-on in a real trial, identical results for any --jobs, and the fundamental diagram's
// measurement (scripts/fundamental-diagram.py) on free flow.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/core.h>

#include "crowd/power_law.h"
#include "fixture.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

double Energy(double tau_s, const PowerLawParams& p) {
  return p.k_m2 * std::pow(tau_s, -p.exponent) * std::exp(-tau_s / p.tau0_s);
}

TEST(PowerLaw, TwoAgentForceMatchesTheHandComputedValue) {
  // i at the origin walking +x at 1 m/s, j at (4, 0.3) walking −x at 1 m/s, radii 0.25 each.
  // w = (4, 0.3), v = (2, 0): a = 4, b = 8, c = 16.09 − 0.25 = 15.84, √(b² − ac) = 0.8,
  // τ = (8 − 0.8)/4 = 1.8 s; ∂τ/∂w = (v − (b v − a w)/0.8)/a = (0.5, 0.375);
  // k τ⁻² e^{−τ/τ₀}(2/τ + 1/τ₀) = 1.5 · 0.548812 / 3.24 · 1.444444 = 0.367004;
  // F = −0.367004 · (0.5, 0.375) = (−0.183502, −0.137626): back and away from j.
  const PowerLawParams p;
  const Vec2 w(4, 0.3), v(2, 0);
  EXPECT_NEAR(DiscTimeToCollision(w, v, 0.5), 1.8, 1e-12);
  const Vec2 f = PowerLawAgentForce(w, v, 0.5, p);
  EXPECT_NEAR(f.x(), -0.183502, 1e-6);
  EXPECT_NEAR(f.y(), -0.137626, 1e-6);
  // −∇_{x_i} E(τ) by central differences over i's position (w = x_j − x_i).
  const double h = 1e-6;
  auto e_at = [&](Vec2 dx) { return Energy(DiscTimeToCollision(w - dx, v, 0.5), p); };
  const Vec2 numeric(-(e_at({h, 0}) - e_at({-h, 0})) / (2 * h), -(e_at({0, h}) - e_at({0, -h})) / (2 * h));
  EXPECT_NEAR(f.x(), numeric.x(), 1e-6);
  EXPECT_NEAR(f.y(), numeric.y(), 1e-6);
  // Diverging or passing clear: no collision, no force.
  EXPECT_EQ(DiscTimeToCollision(w, -v, 0.5), kNoCollision);
  EXPECT_EQ(PowerLawAgentForce(Vec2(4, 2), v, 0.5, p), Vec2::Zero());
}

TEST(PowerLaw, WallForceIsTheTimeToCollisionWithTheOffsetFace) {
  // A wall along y = 0 (free side +y), a person of radius 0.25 at (5, 1) walking straight at
  // it at 1 m/s: τ = 0.75 s, F = k τ⁻² e^{−τ/τ₀}(2/τ + 1/τ₀) ŷ = 1.5 · 0.778801 / 0.5625 · 3 ŷ.
  const PowerLawParams p;
  const WallSegment wall{Vec2(0, 0), Vec2(10, 0), Vec2(0, 1)};
  const Vec2 f = PowerLawWallForce(Vec2(5, 1), Vec2(0, -1), wall, 0.25, 10.0, p);
  EXPECT_NEAR(f.x(), 0.0, 1e-12);
  EXPECT_NEAR(f.y(), 6.230406, 1e-6);
  // Walking along it or away from it: nothing.
  EXPECT_EQ(PowerLawWallForce(Vec2(5, 1), Vec2(1, 0), wall, 0.25, 10.0, p), Vec2::Zero());
  EXPECT_EQ(PowerLawWallForce(Vec2(5, 1), Vec2(0, 1), wall, 0.25, 10.0, p), Vec2::Zero());
  // Towards the wall's end disc beyond its end: the disc's τ (1.25 m to go, less the radius).
  const Vec2 g = PowerLawWallForce(Vec2(11.5, 0), Vec2(-1, 0), wall, 0.25, 10.0, p);
  EXPECT_GT(g.x(), 0.0);
  EXPECT_NEAR(g.y(), 0.0, 1e-12);
}

double Extra(const AgentResult& a, const std::string& name) {
  for (const auto& [k, v] : a.extra)
    if (k == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return std::nan("");
}

TEST(PowerLaw, TwoPedestriansHeadOnPassWithoutCollision) {
  // As the social force and ORCA head-on tests: 10 m apart in the empty lab, 10 cm off one line.
  const Scenario s = test::ScenarioFromYaml(R"(world: $WORLDS/lab.xml
timing: {timeout_s: 30}
agents:
  - {name: a, kind: human, start: [1, -3.45], behaviour: {type: power_law, goal: [11, -3.45], speed_sd_mps: 0}}
  - {name: b, kind: human, start: [11, -3.55], behaviour: {type: power_law, goal: [1, -3.55], speed_sd_mps: 0}}
)");
  const TrialResult r = RunTrial(s, 1, TrialOptions{});
  ASSERT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  const AgentResult& a = r.agents[0];
  EXPECT_GT(a.min_distance_m[1], 0.5) << "bodies of radius 0.25 touch below 0.5 m";
  EXPECT_EQ(Extra(a, "person_collisions"), 0);
  EXPECT_LT(a.time_to_goal_s, 10.0 / 1.34 + 2.0);
  std::printf("[ head-on power law: min distance %.3f m, times %.2f / %.2f s ]\n", a.min_distance_m[1],
              a.time_to_goal_s, r.agents[1].time_to_goal_s);
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(PowerLaw, CorridorTrialsAreIdenticalForAnyNumberOfJobs) {
  // Twelve power-law people shuttling through the crowd corridor, three trials, 1 worker
  // against 2.
  const std::string dir = test::TempDir();
  std::string yaml = fmt::format(
      "world: {}/models/worlds/crowd_corridor.xml\nseed: 5\ntrials: 3\n"
      "timing: {{timeout_s: 15}}\nagents:\n",
      test::SourceDir());
  for (int k = 0; k < 12; ++k)
    yaml += fmt::format(
        "  - {{name: p{:02d}, kind: human, start: [{}, {}], behaviour: {{type: power_law, goals: [{}, {}], "
        "cycle: true, goal_jitter_m: [1.2, 1.5], start_jitter_s: 3}}}}\n",
        k, k < 6 ? -2.5 : 22.5, -1.5 + 0.6 * (k % 6), k < 6 ? "east_area" : "west_area",
        k < 6 ? "west_area" : "east_area");
  { std::ofstream(dir + "/pl.yaml") << yaml; }
  for (int jobs : {1, 2}) {
    const std::string cmd = fmt::format("{} run {}/pl.yaml --jobs {} --timeseries -q --out {}/j{} > {}/log{}.txt 2>&1",
                                        HRISIM_BINARY, dir, jobs, dir, jobs, dir, jobs);
    ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadAll(fmt::format("{}/log{}.txt", dir, jobs));
  }
  // Twelve people get the crowd's aggregate columns; the time series hold every position.
  const std::string a = ReadAll(dir + "/j1/trials.csv");
  EXPECT_NE(a.find("crowd.mean_speed_mps"), std::string::npos);
  EXPECT_EQ(a, ReadAll(dir + "/j2/trials.csv"));
  int files = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir + "/j1/timeseries")) {
    const std::string name = f.path().filename().string();
    const std::string series = ReadAll(f.path().string());
    EXPECT_GT(series.size(), 10000u) << name;
    EXPECT_EQ(series, ReadAll(dir + "/j2/timeseries/" + name)) << name;
    ++files;
  }
  EXPECT_EQ(files, 3);
}

TEST(FundamentalDiagram, FreeFlowMeasuresThePreferredSpeed) {
  // scripts/fundamental-diagram.py's measurement on its smallest case: a one-way flow at
  // 0.25 persons/m² of power-law people all preferring 1.34 m/s hardly interacts, so the mean
  // speed in the measurement area must be that speed.
  const std::string dir = test::TempDir();
  const std::string cmd =
      fmt::format("python3 {}/scripts/fundamental-diagram.py --hrisim {} --out {} --self-test > {}/log.txt 2>&1",
                  test::SourceDir(), HRISIM_BINARY, dir, dir);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadAll(dir + "/log.txt");
  std::ifstream in(dir + "/self_test.txt");
  double density = 0, speed = 0;
  in >> density >> speed;
  EXPECT_NEAR(density, 0.25, 0.08);
  EXPECT_NEAR(speed, 1.34, 0.03);
}

}  // namespace
}  // namespace hrisim
