// Pedestrians that react (docs/crowds.md): the social force and ORCA crowds in real trials
// (MuJoCo, the trial loop), their reactions to a robot, groups, the neighbour grid and the
// sanity checks against the thesis' data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include "batch/sweep.h"
#include "fixture.h"
#include "agents/crowd.h"
#include "agents/human_behaviours/registry.h"
#include "crowd/orca.h"
#include "crowd/social_force.h"
#include "crowd/spatial_grid.h"
#include "results/trials_csv.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

double Extra(const AgentResult& a, const std::string& name) {
  for (const auto& [k, v] : a.extra)
    if (k == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return std::nan("");
}

const AgentResult& ByName(const TrialResult& r, const std::string& name) {
  for (const AgentResult& a : r.agents)
    if (a.name == name) return a;
  throw std::runtime_error("no agent " + name);
}

TrialResult RunCrowd(const std::string& yaml, uint64_t seed = 1, bool record = false) {
  const Scenario s = test::ScenarioFromYaml(yaml);
  TrialOptions o;
  o.record_trajectory = record;
  TrialResult r = RunTrial(s, seed, o);
  EXPECT_NE(r.outcome, TrialOutcome::kError) << r.message;
  return r;
}

// Two people in the empty lab, 10 m apart, walking towards each other's start.
std::string HeadOn(const std::string& type, double lateral_m) {
  return fmt::format(R"(world: $WORLDS/lab.xml
timing: {{timeout_s: 30}}
agents:
  - {{name: a, kind: human, start: [1, {0}], behaviour: {{type: {1}, goal: [11, {0}], speed_sd_mps: 0}}}}
  - {{name: b, kind: human, start: [11, {2}], behaviour: {{type: {1}, goal: [1, {2}], speed_sd_mps: 0}}}}
)",
                     -3.5 + 0.5 * lateral_m, type, -3.5 - 0.5 * lateral_m);
}

// HeadOn's two people with `extra` added to both behaviours (e.g. "force_model: helbing_molnar1995").
std::string HeadOnWith(const std::string& type, double lateral_m, const std::string& extra) {
  std::string yaml = HeadOn(type, lateral_m);
  for (std::size_t at = 0; (at = yaml.find("speed_sd_mps: 0", at)) != std::string::npos; at += 10)
    yaml.replace(at, 15, "speed_sd_mps: 0, " + extra);
  return yaml;
}

TEST(SocialForce, BodyForcesAreHelbingFarkasVicseksEquations) {
  // Eq. 2 by hand: bodies 0.4 m apart (0.1 m overlap), j sliding past at 1 m/s:
  // normal (2000 e^{0.1/0.08} + 1.2e5 · 0.1) / 80, friction 2.4e5 · 0.1 · 1 / 80 along t = (0, 1).
  const BodyForceParams p;
  const Vec2 f = BodyForce(Vec2(0.4, 0), Vec2::Zero(), Vec2(0, 1), 0.5, p);
  EXPECT_NEAR(f.x(), (2000 * std::exp(0.1 / 0.08) + 1.2e5 * 0.1) / 80, 1e-9);
  EXPECT_NEAR(f.y(), 2.4e5 * 0.1 / 80, 1e-9);
  // Apart, only the exponential acts, along the line of centres.
  const Vec2 apart = BodyForce(Vec2(0, -0.7), Vec2(1, 0), Vec2(-1, 0), 0.5, p);
  EXPECT_NEAR(apart.x(), 0, 1e-12);
  EXPECT_NEAR(apart.y(), -2000 * std::exp(-0.2 / 0.08) / 80, 1e-9);
  // Eq. 3: a wall point 0.2 m from a body of radius 0.25 walking along it at 1 m/s.
  const Vec2 w = BodyWallForce(Vec2(0.2, 0), Vec2(0, 1), 0.25, p);
  EXPECT_NEAR(w.x(), (2000 * std::exp(0.05 / 0.08) + 1.2e5 * 0.05) / 80, 1e-9);
  EXPECT_NEAR(w.y(), -2.4e5 * 0.05 / 80, 1e-9);
}

TEST(SocialForce, FieldOfViewWeighsTheForcesDirectionAsHelbingMolnarEq7) {
  // α at the origin facing east; β 1 m ahead on its left at (0.3, 1.0), seen (73° off e, within
  // the 100° half field of view), walking west at 1.5 m/s: β's ellipse reaches out ahead of β,
  // so its push on α comes from behind α's left, −f 117° off e. Eq. 7 weighs it w(e, −f) = c.
  const SocialForceParams p;
  const double cos_fov = std::cos(0.5 * p.fov_deg * kPi / 180.0);
  const Vec2 e = Vec2::UnitX(), r = Vec2(0, 0) - Vec2(0.3, 1.0);
  const Vec2 f = PedestrianRepulsion(r, Vec2(-1.5, 0), 2.0, p.ped_strength_m2ps2, p.ped_range_m);
  EXPECT_GT(e.dot(-r), r.norm() * cos_fov);  // the source is in view
  EXPECT_LT(e.dot(-f), f.norm() * cos_fov);  // its force's direction is not
  EXPECT_EQ(ViewWeight(e, -f, cos_fov, p.out_of_view_weight), p.out_of_view_weight);
  // A standing source: −f points at it, so both readings agree.
  const Vec2 still = PedestrianRepulsion(r, Vec2::Zero(), 2.0, p.ped_strength_m2ps2, p.ped_range_m);
  EXPECT_NEAR((-still).normalized().dot((-r).normalized()), 1.0, 1e-12);
  EXPECT_EQ(ViewWeight(e, -still, cos_fov, p.out_of_view_weight), 1.0);
}

TEST(SocialForce, TwoPedestriansHeadOnPassWithoutCollision) {
  // 10 cm apart laterally: exactly on one line the model's forces have no sideways component
  // (an unstable equilibrium that its fluctuation term, left out here, would break). The
  // default, Helbing, Farkas & Vicsek (2000), repels bodies from their gap: they pass without
  // touching, as in the reference integration of the paper (0.508 m,
  // tests/data/reference/helbing2000_headon.yaml). Helbing & Molnár (1995)'s pedestrians are
  // points: their centres pass about 0.3 m apart, as in svenkreiss/socialforce (0.309 m,
  // tests/data/reference/socialforce_headon.yaml), so discs of radius 0.25 overlap.
  const TrialResult r = RunCrowd(HeadOn("social_force", 0.1));
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess);
  const AgentResult& a = ByName(r, "a");
  EXPECT_GT(a.min_distance_m[1], 0.5) << "bodies of radius 0.25 touch below 0.5 m";
  EXPECT_EQ(Extra(a, "person_collisions"), 0);
  EXPECT_EQ(Extra(ByName(r, "b"), "person_collisions"), 0);
  EXPECT_LT(a.time_to_goal_s, 10.0 / 1.34 + 3.0);
  const TrialResult points = RunCrowd(HeadOnWith("social_force", 0.1, "force_model: helbing_molnar1995"));
  EXPECT_EQ(points.outcome, TrialOutcome::kSuccess);
  EXPECT_NEAR(ByName(points, "a").min_distance_m[1], 0.309, 0.2 * 0.309);
  std::printf("[ head-on social force: closest centres %.3f m (Helbing et al. 2000), %.3f m (Helbing & Molnár) ]\n",
              a.min_distance_m[1], ByName(points, "a").min_distance_m[1]);
}

TEST(SocialForce, HeadOnDeviationMatchesTheReferenceImplementations) {
  // Each parameterisation against a reference on the same set-up, integrated at hrisim's crowd
  // step: the largest lateral deviation of a while it walks to its goal, within 20 % (issue 26).
  // Helbing, Farkas & Vicsek (2000, the default) against a numpy integration of the paper's
  // equations (tests/data/reference/helbing2000_headon.yaml); Helbing & Molnár (1995) against
  // svenkreiss/socialforce (tests/data/reference/socialforce_headon.yaml). The body-surface
  // variant of the 1995 model swerves far more.
  const std::string refs = test::SourceDir() + "/tests/data/reference/";
  const double hfv_ref =
      YAML::LoadFile(refs + "helbing2000_headon.yaml")["headon_dt_0.02"]["lateral_deviation_m"].as<double>();
  const double hm_ref =
      YAML::LoadFile(refs + "socialforce_headon.yaml")["headon_dt_0.02"]["lateral_deviation_m"].as<double>();
  auto deviation = [](const std::string& yaml) {
    const TrialResult r = RunCrowd(yaml, 1, true);
    double d = 0;
    for (const TrajectorySample& s : r.trajectory)
      if (s.poses[0].x_m <= 11.0) d = std::max(d, std::abs(s.poses[0].y_m + 3.45));
    return d;
  };
  const double hfv = deviation(HeadOn("social_force", 0.1));
  const double hm = deviation(HeadOnWith("social_force", 0.1, "force_model: helbing_molnar1995"));
  const double surface = deviation(HeadOnWith("social_force", 0.1, "from_body_surface: true"));
  std::printf(
      "[ head-on lateral deviation: Helbing et al. 2000 %.3f m (reference %.3f), Helbing & Molnár %.3f m (reference "
      "%.3f), body surface %.3f m ]\n",
      hfv, hfv_ref, hm, hm_ref, surface);
  EXPECT_NEAR(hfv, hfv_ref, 0.2 * hfv_ref);
  EXPECT_NEAR(hm, hm_ref, 0.2 * hm_ref);
  EXPECT_GT(surface, 1.2 * hm_ref) << "the body-surface variant is the stronger one";
}

TEST(Orca, TwoPedestriansHeadOnPassWithoutCollision) {
  const TrialResult r = RunCrowd(HeadOn("orca", 0.1));
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess);
  EXPECT_GE(ByName(r, "a").min_distance_m[1], 0.5 - 1e-3);
}

TEST(Orca, CircleSwapArrivesWithoutCollision) {
  // 12 people on a circle of radius 3.5 m walk to the antipodal points of their starts (van
  // den Berg et al. 2011's benchmark). As in CrowdNav's circle crossing, the starts are a
  // little off the exact circle (here ±0.1 rad, ±0.2 m, fixed): with them exactly symmetric
  // and a 5 s horizon longer than the walk, every pair meets on its cut-off circle and the
  // velocities shrink geometrically to a standstill (ORCA's symmetric equilibrium).
  std::string yaml = "world: $WORLDS/lab.xml\ntiming: {timeout_s: 60}\nagents:\n";
  const int n = 12;
  const Vec2 c(5.75, -3.5);
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n + 0.1 * std::sin(12.9898 * k);
    const double radius = 3.5 + 0.2 * std::cos(7.3 * k);
    const Vec2 p = c + radius * Heading(a), g = c - radius * Heading(a);
    yaml += fmt::format("  - {{name: p{}, kind: human, start: [{}, {}], behaviour: {{type: orca, goal: [{}, {}]}}}}\n",
                        k, p.x(), p.y(), g.x(), g.y());
  }
  const TrialResult r = RunCrowd(yaml);
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess);
  double closest = 1e9;
  int contacts = 0;
  for (const AgentResult& a : r.agents) {
    for (double d : a.min_distance_m)
      if (!std::isnan(d)) closest = std::min(closest, d);
    EXPECT_EQ(a.outcome, AgentOutcome::kReached) << a.name;
    contacts += static_cast<int>(Extra(a, "person_collisions"));
  }
  // ORCA's velocities lie on the velocity obstacles' boundaries, so neighbours pass at the
  // contact distance itself; what the model guarantees is no overlap beyond the residue of
  // imperfect reciprocity (RVO2 does the same: docs/crowds.md#orca). Contact onsets at that
  // residue are counted by person_collisions and printed, not asserted.
  EXPECT_GE(closest, 0.5 - 1e-3);
  std::printf("[ ORCA circle of %d: closest approach %.6f m, grazing contact onsets %d, last arrival %.1f s ]\n", n,
              closest, contacts / 2, r.sim_time_s);
}

// A robot driving the corridor's length among six pedestrians (three each way).
std::string CorridorWithRobot(bool with_robot, double strength) {
  std::string yaml = "world: $WORLDS/crowd_corridor.xml\ntiming: {timeout_s: 25}\nagents:\n";
  if (with_robot)
    yaml +=
        "  - {name: robot, kind: robot, start: robot_west, goal: robot_east, limits: {max_speed_mps: 0.6},\n"
        "     controller: {type: go_to_goal}}\n";
  for (int k = 0; k < 3; ++k) {
    yaml += fmt::format(
        "  - {{name: e{}, kind: human, start: [-1, {}], behaviour: {{type: social_force, goal: [21, {}], "
        "robot_strength_m2ps2: {}, start_jitter_s: 2}}}}\n",
        k, -1.0 + k, -1.0 + k, strength);
    yaml += fmt::format(
        "  - {{name: w{}, kind: human, start: [21, {}], behaviour: {{type: social_force, goal: [-1, {}], "
        "robot_strength_m2ps2: {}, start_jitter_s: 2}}}}\n",
        k, -0.8 + k, -0.8 + k, strength);
  }
  return yaml;
}

std::vector<std::vector<Pose2>> HumanPaths(const TrialResult& r, bool skip_first) {
  std::vector<std::vector<Pose2>> out;
  for (const TrajectorySample& s : r.trajectory)
    out.emplace_back(s.poses.begin() + (skip_first ? 1 : 0), s.poses.end());
  return out;
}

TEST(SocialForce, RobotWithStrengthZeroLeavesTrajectoriesIdentical) {
  const TrialResult alone = RunCrowd(CorridorWithRobot(false, 0.0), 3, true);
  const TrialResult invisible = RunCrowd(CorridorWithRobot(true, 0.0), 3, true);
  const TrialResult visible = RunCrowd(CorridorWithRobot(true, 2.1), 3, true);
  const auto a = HumanPaths(alone, false), b = HumanPaths(invisible, true), c = HumanPaths(visible, true);
  const std::size_t n = std::min({a.size(), b.size(), c.size()});
  ASSERT_GT(n, 100u);
  double max_diff_invisible = 0, max_diff_visible = 0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < a[k].size(); ++i) {
      max_diff_invisible = std::max(max_diff_invisible, (a[k][i].position() - b[k][i].position()).norm());
      max_diff_visible = std::max(max_diff_visible, (a[k][i].position() - c[k][i].position()).norm());
    }
  EXPECT_EQ(max_diff_invisible, 0.0);
  EXPECT_GT(max_diff_visible, 0.05) << "a visible robot must change someone's path";
}

// One person walking +x along y = −3.5 and a robot driving −x towards them, `offset_m` to the side.
// `extra` is added to the person's behaviour.
TrialResult Encounter(const std::string& reaction, double offset_m, uint64_t seed = 1, const std::string& extra = "") {
  return RunCrowd(fmt::format(R"(world: $WORLDS/lab.xml
timing: {{timeout_s: 30}}
agents:
  - {{name: robot, kind: robot, start: [11, {0}, 180], goal: [0, {0}], limits: {{max_speed_mps: 0.5}}, controller: {{type: go_to_goal}}}}
  - {{name: p, kind: human, start: [0.5, -3.5], behaviour: {{type: social_force, goal: [11.5, -3.5], speed_sd_mps: 0, reaction: {1}{2}}}}}
)",
                              -3.5 + offset_m, reaction, extra),
                  seed, true);
}

TEST(Reactions, EachShowsItsEffect) {
  const TrialResult regular = Encounter("regular", 0.6);
  const TrialResult scared = Encounter("scared", 0.6);
  const TrialResult surprised = Encounter("surprised", 0.6);
  const TrialResult impassive = Encounter("impassive", 0.6);
  const TrialResult curious = Encounter("curious", 3.0);
  const TrialResult regular_far = Encounter("regular", 3.0);
  const TrialResult threatening = Encounter("threatening", 3.0);
  auto dist = [](const TrialResult& r) { return ByName(r, "p").min_distance_m[0]; };
  auto time = [](const TrialResult& r) { return ByName(r, "p").time_to_goal_s; };
  std::printf(
      "[ min distance to the robot: regular %.2f, scared %.2f, surprised %.2f, impassive %.2f; passing 3 m "
      "away: regular %.2f, curious %.2f, threatening %.2f ]\n",
      dist(regular), dist(scared), dist(surprised), dist(impassive), dist(regular_far), dist(curious),
      dist(threatening));
  std::printf("[ time to goal: regular %.2f, scared %.2f, surprised %.2f, impassive %.2f, curious %.2f ]\n",
              time(regular), time(scared), time(surprised), time(impassive), time(curious));
  EXPECT_GT(dist(scared), dist(regular) + 0.1);     // keeps away
  EXPECT_GT(time(scared), time(regular) + 1.0);     // and slows down
  EXPECT_GT(time(surprised), time(regular) + 2.0);  // stops and looks
  EXPECT_GT(Extra(ByName(surprised, "p"), "reaction_s"), 1.0);
  EXPECT_LT(dist(curious), dist(regular_far) - 0.8);      // comes closer
  EXPECT_LT(dist(threatening), dist(regular_far) - 1.5);  // steps into its path
  // Helbing et al. (2000)'s repulsion does not depend on the other's velocity, so a robot taken as
  // a static obstacle (a wall at its surface) acts the same as a person until they touch; under
  // Helbing & Molnár (1995) the elliptical potential sees a moving robot differently.
  EXPECT_NEAR(dist(impassive), dist(regular), 1e-9);
  const std::string hm = ", force_model: helbing_molnar1995";
  EXPECT_NE(dist(Encounter("impassive", 0.6, 1, hm)), dist(Encounter("regular", 0.6, 1, hm)));
  EXPECT_EQ(Extra(ByName(regular, "p"), "reaction_s"), 0.0);
}

TEST(SocialForce, WalksAtItsPreferredSpeed) {
  // Alone: the mean walking speed is the preferred speed (the driving term's fixed point).
  const TrialResult r = RunCrowd(R"(world: $WORLDS/lab.xml
agents:
  - {name: p, kind: human, start: [0.5, -3.5], behaviour: {type: social_force, goal: [11.5, -3.5]}}
)",
                                 7);
  const AgentResult& p = ByName(r, "p");
  EXPECT_NEAR(Extra(p, "mean_walking_speed_mps"), Extra(p, "preferred_speed_mps"),
              0.08 * Extra(p, "preferred_speed_mps"));
  // Over trials, preferred speeds average ≈ 1.3 m/s (1.34 ± 0.26, Helbing & Molnár 1995).
  double sum = 0;
  const int n = 40;
  for (int s = 0; s < n; ++s) {
    const Scenario sc = test::ScenarioFromYaml(R"(world: $WORLDS/lab.xml
timing: {timeout_s: 0.01}
agents:
  - {name: p, kind: human, start: [0.5, -3.5], behaviour: {type: social_force, goal: [11.5, -3.5]}}
)");
    sum += Extra(ByName(RunTrial(sc, s + 1), "p"), "preferred_speed_mps");
  }
  EXPECT_NEAR(sum / n, 1.3, 0.1);
}

TEST(SocialForce, PassesBehindACrossingPersonAtTheThesisDistance) {
  // §3.3.2: a person crossing an interferer's path at 90° who passes behind them keeps an
  // average minimum distance of almost 0.5 m (as low as 0.4 m), centre to centre. The
  // interferer ignores the subject (a script, as instructed in the experiment) and arrives first.
  double sum = 0;
  const int n = 10;
  for (int s = 0; s < n; ++s) {
    const TrialResult r = RunCrowd(R"(world: $WORLDS/lab.xml
timing: {timeout_s: 20}
agents:
  - {name: interferer, kind: human, start: [6, 0.5], behaviour: {type: script, start_jitter_s: 0.6, steps: [{move_to: [6, -8], speed_mps: 1.3}]}}
  - {name: subject, kind: human, start: [1.5, -3.5], behaviour: {type: social_force, goal: [10.5, -3.5], speed_sd_mps: 0.1}}
)",
                                   s + 1);
    sum += ByName(r, "subject").min_distance_m[0];
  }
  const double mean = sum / n;
  std::printf("[ passing behind at 90°: mean minimum distance %.2f m (thesis ≈ 0.5 m) ]\n", mean);
  EXPECT_GT(mean, 0.4);
  EXPECT_LT(mean, 1.0);
}

TEST(SocialForce, GroupWalksTogether) {
  const TrialResult r = RunCrowd(R"(world: $WORLDS/lab.xml
timing: {timeout_s: 30}
agents:
  - {name: a, kind: human, start: [0.5, -3.0], behaviour: {type: social_force, goal: [11.5, -3.5], group: friends}}
  - {name: b, kind: human, start: [0.5, -4.0], behaviour: {type: social_force, goal: [11.5, -3.5], group: friends}}
  - {name: alone, kind: human, start: [0.5, -6.0], behaviour: {type: social_force, goal: [11.5, -6.0]}}
  - {name: alone2, kind: human, start: [0.5, -7.0], behaviour: {type: social_force, goal: [11.5, -7.0]}}
)",
                                 5, true);
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess);
  double max_apart = 0, max_apart_alone = 0;
  for (const TrajectorySample& s : r.trajectory)
    if (s.t_s > 1.0 && s.speeds_mps[0] > 0.5) {
      max_apart = std::max(max_apart, (s.poses[0].position() - s.poses[1].position()).norm());
      max_apart_alone = std::max(max_apart_alone, std::abs(s.poses[2].x_m - s.poses[3].x_m));
    }
  // The pair differ in preferred speed as the two alone do, but walk side by side.
  EXPECT_LT(max_apart, 1.6);
  const double gap = std::abs(ByName(r, "a").time_to_goal_s - ByName(r, "b").time_to_goal_s);
  EXPECT_LT(gap, 1.0);
  std::printf("[ group: largest distance %.2f m, arrivals %.2f s apart; two alone up to %.2f m apart along x ]\n",
              max_apart, gap, max_apart_alone);
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Crowd, CorridorTrialsAreIdenticalForAnyNumberOfJobs) {
  // The crowd corridor's three configurations, 20 s each, two trials: 1 worker against 2.
  const std::string dir = test::TempDir();
  for (int jobs : {1, 2}) {
    const std::string cmd = fmt::format(
        "{} run {}/scenarios/crowd-corridor.yaml --trials 2 --jobs {} --set timing.timeout_s=20 "
        "-q --out {}/j{} > {}/log{}.txt 2>&1",
        HRISIM_BINARY, test::SourceDir(), jobs, dir, jobs, dir, jobs);
    ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadAll(fmt::format("{}/log{}.txt", dir, jobs));
  }
  const std::string a = ReadAll(dir + "/j1/trials.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, ReadAll(dir + "/j2/trials.csv"));
}

TEST(Crowd, ManyPeopleGetAggregateColumnsInsteadOfPairs) {
  SweepOverrides overrides;
  overrides.sets = {"timing.timeout_s=35"};
  const Sweep sweep = LoadSweep(test::SourceDir() + "/scenarios/crowd-corridor.yaml", overrides);
  const Scenario& s = FindConfiguration(sweep, "none").scenario;
  std::vector<std::string> names;
  for (const MetricValue& m : FlattenMetrics(s, TrialResult{})) names.push_back(m.name);
  auto has = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  for (const char* n : {"robot.min_distance_to_humans_m", "robot.share_intimate", "robot.share_personal",
                        "robot.share_social", "robot.person_on_robot_personal_violations", "crowd.people",
                        "crowd.mean_speed_mps", "crowd.mean_extra_time_s", "crowd.collisions", "crowd.legs"})
    EXPECT_TRUE(has(n)) << n;
  EXPECT_FALSE(has("robot.min_distance_e00_m"));
  EXPECT_FALSE(has("e00.outcome"));
  EXPECT_LT(names.size(), 80u);
  // A run: the aggregates are filled in and agree with the per-person results.
  const TrialResult r = RunTrial(s, 1);
  double closest = 1e9;
  for (std::size_t j = 1; j < r.agents.size(); ++j) closest = std::min(closest, r.agents[0].min_distance_m[j]);
  for (const MetricValue& m : FlattenMetrics(s, r)) {
    if (m.name == "robot.min_distance_to_humans_m") {
      EXPECT_EQ(m.value, closest);
    }
    if (m.name == "crowd.people") {
      EXPECT_EQ(m.value, 30);
    }
    if (m.name == "crowd.mean_speed_mps") {
      EXPECT_GT(m.value, 0.5);
    }
    if (m.name == "crowd.legs") {
      EXPECT_GT(m.value, 5);
    }
  }
}

TEST(Crowd, BadParametersNameTheirPlace) {
  auto error = [](const std::string& behaviour) {
    return test::ConfigErrorOf([&] {
      test::ScenarioFromYaml("world: $WORLDS/lab.xml\nagents:\n  - {name: p, kind: human, start: [1, -3], behaviour: " +
                             behaviour + "}\n");
    });
  };
  EXPECT_NE(error("{type: social_force, goal: [5, -3], reaction: angry}").find("unknown reaction 'angry'"),
            std::string::npos);
  EXPECT_NE(error("{type: social_force, goal: [5, -3], reaction: angry}").find("scenario.yaml:3:"), std::string::npos);
  EXPECT_NE(error("{type: orca, goal: [5, -3], group: g}").find("groups need the social_force model"),
            std::string::npos);
  EXPECT_NE(error("{type: social_force}").find("needs a 'goal' or 'goals'"), std::string::npos);
  EXPECT_NE(error("{type: social_force, goal: [5, -3], wait_s: [3, 1]}").find("max below min"), std::string::npos);
  EXPECT_NE(error("{type: orca, goal: [5, -3], relaxation_s: 0.5}").find("unknown key 'relaxation_s'"),
            std::string::npos);
}

TEST(SpatialGrid, FindsExactlyThePointsWithinTheRadius) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<Vec2> pts(500);
  for (Vec2& p : pts) p = {u(gen), u(gen)};
  SpatialGrid g;
  g.Rebuild(pts, 2.0);
  std::vector<int> near;
  for (int q = 0; q < 50; ++q) {
    const Vec2 c(u(gen), u(gen));
    g.Query(c, 2.0, &near);
    std::sort(near.begin(), near.end());
    std::vector<int> brute;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if ((pts[i] - c).norm() <= 2.0) brute.push_back(static_cast<int>(i));
    EXPECT_EQ(near, brute);
  }
}

TEST(Orca, SolverKeepsThePreferredVelocityWhenFreeAndAvoidsOtherwise) {
  // Nobody near: the preferred velocity.
  EXPECT_TRUE(SolveOrca({}, 0, 1.5, Vec2(1.3, 0)).isApprox(Vec2(1.3, 0)));
  // Someone 2 m ahead coming at 1.3 m/s: the new velocity leaves the collision course.
  const Vec2 v(1.3, 0);
  const OrcaLine l = OrcaAgentLine(v, Vec2(2, 0), v - Vec2(-1.3, 0), 0.5, 5.0, 0.02, 0.5);
  const Vec2 out = SolveOrca({l}, 0, 1.7, v);
  EXPECT_GT(std::abs(out.y()), 0.05);
}

TEST(Crowd, PersonsPlacedInWallsOrOnEachOtherAreRefused) {
  auto error = [](const std::string& agents) {
    return test::ConfigErrorOf([&] { test::ScenarioFromYaml("world: $WORLDS/lab.xml\nagents:\n" + agents); });
  };
  // The lab's west wall's inner face is x = −1.5: a person of radius 0.25 at x = −1.4 is in it.
  const std::string in_wall =
      error("  - {name: p, kind: human, start: [-1.4, -3], behaviour: {type: social_force, goal: [5, -3]}}\n");
  EXPECT_NE(in_wall.find("scenario.yaml:3:35: the start (-1.40, -3.00) of person 'p' is 0.100 m from static geometry"),
            std::string::npos)
      << in_wall;
  const std::string goal_in_wall =
      error("  - {name: p, kind: human, start: [1, -3], behaviour: {type: orca, goal: [12.9, -3]}}\n");
  EXPECT_NE(goal_in_wall.find("the point (12.90, -3.00) of person 'p' is 0.100 m from static geometry"),
            std::string::npos)
      << goal_in_wall;
  EXPECT_NE(goal_in_wall.find("scenario.yaml:3:"), std::string::npos) << goal_in_wall;
  const std::string waypoint_in_wall = error(
      "  - {name: p, kind: human, start: [1, -3], behaviour: {type: social_force, goals: [[5, -3], [5, -8.4]]}}\n");
  EXPECT_NE(waypoint_in_wall.find("the point (5.00, -8.40) of person 'p'"), std::string::npos) << waypoint_in_wall;
  const std::string overlap = error(
      "  - {name: p, kind: human, start: [1, -3], behaviour: {type: social_force, goal: [5, -3]}}\n"
      "  - {name: q, kind: human, start: [1.3, -3], behaviour: {type: social_force, goal: [5, -2]}}\n");
  EXPECT_NE(overlap.find("scenario.yaml:4:35: the start (1.30, -3.00) of person 'q' overlaps person 'p'"),
            std::string::npos)
      << overlap;
  // Just clear of the wall and of each other: accepted.
  EXPECT_NO_THROW(test::ScenarioFromYaml(
      "world: $WORLDS/lab.xml\nagents:\n"
      "  - {name: p, kind: human, start: [-1.2, -3], behaviour: {type: social_force, goal: [5, -3]}}\n"
      "  - {name: q, kind: human, start: [-0.7, -3], behaviour: {type: social_force, goal: [5, -2]}}\n"));
}

TEST(Orca, AgentSlidingAlongAWallNeverPenetratesIt) {
  // RVO2's obstacle lines: a person aiming at a point beyond the lab's south wall, at a shallow
  // angle, slides along the wall's face (y = −8.5) and never comes closer than its radius.
  const Scenario s = test::ScenarioFromYaml(R"(world: $WORLDS/lab.xml
timing: {timeout_s: 12}
agents:
  - {name: a, kind: human, start: [0, -7.5], behaviour: {type: orca, goal: [12, -8.2], speed_sd_mps: 0,
     preferred_speed_mps: 1.8}}
)");
  TrialOptions o;
  o.record_trajectory = true;
  const TrialResult r = RunTrial(s, 1, o);
  double closest = 1e9, last_x = 0;
  for (const TrajectorySample& t : r.trajectory) {
    closest = std::min(closest, t.poses[0].y_m + 8.5);
    last_x = t.poses[0].x_m;
  }
  std::printf("[ ORCA along a wall: closest centre to the face %.4f m (radius 0.25) ]\n", closest);
  EXPECT_GE(closest, 0.25 - 1e-6);
  EXPECT_LT(closest, 0.35) << "it does slide along the wall (its target is 0.3 m from the face)";
  EXPECT_GT(last_x, 10.0) << "and gets along it";
  // The same from the solver's side: straight at the wall at 2 m/s, 0.3 m away.
  const OrcaObstacles wall({{Vec2(0, -1), Vec2(0, 1), Vec2(-0.1, 1), Vec2(-0.1, -1)}});  // face x = 0, free x > 0
  std::vector<std::pair<double, int>> near;
  wall.Near(Vec2(0.3, 0), 20, &near);
  ASSERT_FALSE(near.empty());
  std::vector<OrcaLine> lines;
  AppendOrcaObstacleLines(wall, near, Vec2(0.3, 0), Vec2(-2, 0), 0.25, 5.0, &lines);
  const Vec2 v = SolveOrca(lines, static_cast<int>(lines.size()), 2.0, Vec2(-2, 0.5));
  EXPECT_GE(0.3 + 5.0 * v.x(), 0.25 - 1e-9) << "within τ_obst the body stays out";
}

// scenarios/crowd-crossing.yaml (its robot, ContextCost) with every person an ORCA pedestrian
// of the given extra keys, timeout_s instead of the file's 120 s.
std::string OrcaCrowdCrossing(const std::string& orca_keys, int timeout_s) {
  std::ifstream in(test::SourceDir() + "/scenarios/crowd-crossing.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string yaml = ss.str();
  const std::string orca = "type: orca" + orca_keys;
  for (std::size_t at = 0; (at = yaml.find("type: social_force", at)) != std::string::npos; at += orca.size())
    yaml.replace(at, 18, orca);
  yaml = yaml.substr(0, yaml.find("variants:"));
  const std::string world = "world: ../models/worlds/lab.xml";
  yaml.replace(yaml.find(world), world.size(), "world: $WORLDS/lab.xml");
  yaml.replace(yaml.find("timeout_s: 120"), 14, fmt::format("timeout_s: {}", timeout_s));
  yaml.erase(yaml.find("trials: 10\n"), 11);
  return yaml;
}

TEST(Orca, NobodyInsideAWallAtAnyStepOfTheCrowdCrossing) {
  // At every recorded step every centre is at least its radius from the lab's walls (inner
  // faces x = −1.5, 13, y = −8.5, 1.5).
  const Scenario s = test::ScenarioFromYaml(OrcaCrowdCrossing("", 60));
  TrialOptions o;
  o.record_trajectory = true;
  const TrialResult r = RunTrial(s, 15, o);
  ASSERT_NE(r.outcome, TrialOutcome::kError) << r.message;
  double closest = 1e9;
  int collisions = 0;
  for (const TrajectorySample& t : r.trajectory)
    for (std::size_t k = 1; k < t.poses.size(); ++k)
      closest =
          std::min({closest, t.poses[k].x_m + 1.5, 13 - t.poses[k].x_m, t.poses[k].y_m + 8.5, 1.5 - t.poses[k].y_m});
  for (const AgentResult& a : r.agents)
    if (a.name != "robot") collisions += static_cast<int>(Extra(a, "person_collisions"));
  std::printf("[ ORCA crowd crossing: closest centre to a wall %.4f m, person collisions %d ]\n", closest,
              collisions / 2);
  EXPECT_GE(closest, 0.25 - 1e-6);
}

TEST(Orca, ALoneWalkerPassingAPillarKeepsItsLineAndSpeed) {
  // A walker at 1.44 m/s (the Hotel walkers ORCA lost, median 1.44 m/s) passing a pillar of
  // radius 0.15 m (a 16-gon as an RVO2 obstacle) 0.5, 0.8 and 1.4 m beside its centre, nobody
  // else. With the obstacle horizon 5 s every pillar within τ_obst v_max + r ≈ 9.6 m gives
  // lines, and where the walker's tangent to a silhouette vertex turns parallel to the next
  // edge, that edge's right leg stops being "foreign" while its left one is: its velocity
  // obstacle, approximated by the neighbouring edge, spans 135° and holds the walker's velocity,
  // and the right leg's hard line sends it around the pillar's far side (docs/crowds.md#orca).
  // RVO2 itself deviates the same 0.50, 1.20, 1.80 m. With the default 0.15 s it walks its line.
  const std::string dir = test::TempDir();
  test::WriteFile(dir, "world.xml", R"(<mujoco model="pillar"><worldbody>
  <geom name="floor" type="plane" pos="5 0 0" size="12 8 0.1"/>
  <geom name="pillar" type="cylinder" pos="5 0 0.5" size="0.15 0.5"/>
</worldbody></mujoco>)");
  auto walk = [&](double y, const std::string& keys) {
    const std::string yaml = fmt::format(R"(world: world.xml
models_dir: {}
timing: {{timeout_s: 30}}
agents:
  - {{name: p, kind: human, start: [0, {}, 0], behaviour: {{type: orca, goal: [10, {}], preferred_speed_mps: 1.44, speed_sd_mps: 0, initial_velocity_mps: [1.44, 0]{}}}}}
)",
                                         test::SourceDir() + "/models", y, y, keys);
    const TrialResult r = RunTrial(LoadScenario(test::WriteFile(dir, "scenario.yaml", yaml)), 1, TrialOptions{});
    EXPECT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
    return r.agents.at(0);
  };
  for (const double y : {0.5, 0.8, 1.4}) {
    SCOPED_TRACE(y);
    const AgentResult a = walk(y, "");
    const AgentResult before = walk(y, ", time_horizon_obst_s: 5");
    std::printf("[ pillar %.1f m aside: lateral deviation %.4f m, %.2f s (τ_obst 5 s: %.3f m, %.2f s) ]\n", y,
                a.motion.max_lateral_deviation_m, a.time_to_goal_s, before.motion.max_lateral_deviation_m,
                before.time_to_goal_s);
    EXPECT_LT(a.motion.max_lateral_deviation_m, 0.01);
    // 9.7 m to the arrival radius at 1.44 m/s, then the goal's own approach.
    EXPECT_LT(a.time_to_goal_s, 9.7 / 1.44 + 0.3);
    EXPECT_GT(before.motion.max_lateral_deviation_m, 0.4)
        << "the cause: a long obstacle horizon at a many-edged pillar";
  }
}

TEST(Orca, PeopleKeepTheirClearanceFromTheRobotSeenThroughPerception) {
  // The ORCA crowd crossing with its robot (the trial of the crowd crossing's ContextCost
  // variant that touched most, 26 contact onsets in 120 s): at the bare radii
  // (robot_clearance_m 0) people pass the robot at exactly 0.51 m as perceived, and the robot,
  // extrapolated from the 20 Hz perception, is millimetres elsewhere: they touch it. With the
  // default clearance nobody does (docs/crowds.md#orca, "The robot's contacts").
  const uint64_t seed = 13873210725338554365ull;
  auto run = [&](const std::string& keys) {
    const TrialResult r = RunCrowd(OrcaCrowdCrossing(keys, 60), seed);
    const AgentResult& robot = ByName(r, "robot");
    return std::make_pair(robot.collisions, robot.min_distance_to_humans_m);
  };
  const auto [bare_contacts, bare_closest] = run(", robot_clearance_m: 0");
  const auto [contacts, closest] = run("");
  std::printf(
      "[ robot contact onsets: %d at the bare radii (closest %.4f m), %d with the clearance (closest %.4f m) ]\n",
      bare_contacts, bare_closest, contacts, closest);
  EXPECT_GT(bare_contacts, 0) << "the cause: a pass at exactly the two radii touches the perceived robot";
  EXPECT_EQ(contacts, 0);
  EXPECT_GE(closest, 0.51);
}

TEST(Reactions, HuNavSimsValuesAreTheDefaultsAndListed) {
  // robotics-upo/hunav_sim's behaviour trees and AgentManager (docs/crowds.md#reactions-to-robots-hunavsim).
  EXPECT_EQ(ReactionDefaults(Reaction::kScared).detection_range_m, 3.0);
  EXPECT_EQ(ReactionDefaults(Reaction::kScared).speed_mps, 0.6);
  EXPECT_FALSE(ReactionDefaults(Reaction::kScared).once);
  EXPECT_EQ(ReactionDefaults(Reaction::kCurious).detection_range_m, 10.0);
  EXPECT_EQ(ReactionDefaults(Reaction::kSurprised).duration_s, 30.0);
  EXPECT_EQ(ReactionDefaults(Reaction::kThreatening).speed_mps, 2.0);
  EXPECT_NEAR(ReactionDefaults(Reaction::kSurprised).fov_deg, 2 * (90 + 0.17 * 180 / kPi), 1e-9);
  for (const char* model : {"social_force", "orca"}) {
    std::string listed;
    for (const ParamInfo& p : HumanBehaviours().Find(model).params) listed += p.name + " = " + p.default_value + "\n";
    EXPECT_NE(listed.find("(reaction scared) = seen within 3 m in 199.5° for 40 s (repeating), 0.6 m/s"),
              std::string::npos)
        << listed;
    EXPECT_NE(listed.find("(reaction curious) = seen within 10 m"), std::string::npos) << listed;
  }
  // A robot behind a person (outside HuNavSim's field of view) does not surprise it.
  const TrialResult behind = RunCrowd(R"(world: $WORLDS/lab.xml
timing: {timeout_s: 20}
agents:
  - {name: robot, kind: robot, start: [0, -3.5, 0], goal: [4, -3.5], limits: {max_speed_mps: 0.3}, controller: {type: go_to_goal}}
  - {name: p, kind: human, start: [2, -3.5], behaviour: {type: social_force, goal: [11.5, -3.5], speed_sd_mps: 0, reaction: surprised}}
)");
  EXPECT_EQ(Extra(ByName(behind, "p"), "reaction_s"), 0.0);
}

}  // namespace
}  // namespace hrisim
