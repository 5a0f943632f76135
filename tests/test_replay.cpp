// Recorded people replayed in real trials (behaviour replay, docs/recordings.md#replay) and the
// human models scored against them (docs/human-validation.md), on small synthetic recordings with
// known answers and on a shipped scene.
#include <cmath>
#include <limits>
#include <map>
#include <regex>
#include <string>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "agents/human_behaviours/replay.h"
#include "analysis/human_validation.h"
#include "fixture.h"
#include "recordings/import.h"
#include "recordings/recording.h"
#include "recordings/scores.h"
#include "sim/scenario.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

// obsmat.txt rows (frame id pos_x pos_z pos_y v_x v_z v_y; 10 frames = 0.4 s) for a person
// walking a straight line at constant velocity from `from`, frames first..last.
std::string Walker(int id, int first_frame, int last_frame, Vec2 from, Vec2 v) {
  std::string rows;
  for (int f = first_frame; f <= last_frame; f += 10) {
    const Vec2 p = from + v * ((f - first_frame) * 0.04);
    rows += fmt::format("{} {} {} 0 {} {} 0 {}\n", f, id, p.x(), p.y(), v.x(), v.y());
  }
  return rows;
}

std::string Scene(const std::string& obsmat, const std::string& groups = "") {
  const std::string dir = test::TempDir() + "/synthetic";
  std::filesystem::create_directories(dir);
  test::WriteFile(dir, "obsmat.txt", obsmat);
  test::WriteFile(dir, "groups.txt", groups);
  return dir;
}

TEST(Replay, FollowsItsTrackAndIsAbsentOutsideIt) {
  // p1 walks 2–4 s of the recording, p2 is there 0–0.4 s only: they are never there together.
  const std::string dir = Scene(Walker(1, 50, 100, {-1, 0}, {1, 0}) + Walker(2, 0, 10, {2, 2}, {0, 0.5}));
  const Recording rec = LoadRecording(dir);
  const Scenario s = test::ScenarioFromYaml(fmt::format(R"(
world: $WORLDS/crossing_room.xml
timing: {{timeout_s: 6}}
agents:
  - name: p1
    kind: human
    start: [-1, 0, 0]
    behaviour: {{type: replay, recording: {0}, track: 1, t0_s: 0}}
  - name: p2
    kind: human
    start: [2, 2, 0]
    behaviour: {{type: replay, recording: {0}, track: 2, t0_s: 0}}
)",
                                                        dir));
  TrialOptions o;
  o.record_trajectory = true;
  const TrialResult r = RunTrial(s, 1, o);
  ASSERT_NE(r.outcome, TrialOutcome::kError) << r.message;
  const Track& t1 = *rec.Find(1);
  int at_samples = 0, absent = 0;
  for (const TrajectorySample& q : r.trajectory) {
    const Vec2 p = q.poses[0].position();
    if (q.t_s < t1.start_s() - 0.05 || q.t_s > t1.end_s() + 0.05) {
      EXPECT_LT((p - ParkingSpot(0)).norm(), 1e-9) << "t=" << q.t_s;
      ++absent;
      continue;
    }
    for (const TrackSample& k : t1.samples)
      if (std::fabs(q.t_s - k.t_s) < 1e-6) {
        EXPECT_LE((p - k.pos_m).norm(), 1e-3) << "t=" << q.t_s;
        ++at_samples;
      }
  }
  EXPECT_EQ(at_samples, static_cast<int>(t1.samples.size()));
  EXPECT_GT(absent, 30);
  // Appearing and leaving is no motion, and people who were never there together have no distance.
  EXPECT_NEAR(r.agents[0].path_length_m, 2.0, 0.01);
  EXPECT_TRUE(std::isinf(r.agents[0].min_distance_m[1]));
  EXPECT_EQ(r.agents[0].collisions, 0);
}

TEST(Replay, AShippedWindowReplaysEveryPersonAtItsSamples) {
  const Recording rec = LoadRecording(test::SourceDir() + "/models/recordings/zara01");
  ImportOptions io;
  io.models_dir = test::SourceDir() + "/models";
  io.recording_path = test::SourceDir() + "/models/recordings/zara01";
  io.t0_s = 30.0;
  io.t1_s = 42.0;
  io.controller = "go_to_goal";
  const ImportedScene scene = ImportRecording(rec, io);
  const std::string out = test::TempDir();
  test::WriteFile(out, "world.xml", scene.world_xml);
  Scenario s = LoadScenario(test::WriteFile(out, "scenario.yaml", scene.scenario_yaml));
  s.timing.timeout_s = 12.0;
  TrialOptions o;
  o.record_trajectory = true;
  const TrialResult r = RunTrial(s, 1, o);
  ASSERT_NE(r.outcome, TrialOutcome::kError) << r.message;
  double worst = 0;
  int checked = 0;
  for (std::size_t i = 1; i < s.agents.size(); ++i) {
    const Track& t = *rec.Find(std::stoi(s.agents[i].name.substr(1)));
    for (const TrajectorySample& q : r.trajectory) {
      const double tr = q.t_s + 30.0;
      for (const TrackSample& k : t.samples)
        if (std::fabs(tr - k.t_s) < 1e-6) worst = std::max(worst, (q.poses[i].position() - k.pos_m).norm()), ++checked;
      if (tr < t.start_s() - 1e-3 || tr > t.end_s() + 1e-3) {
        EXPECT_LT((q.poses[i].position() - ParkingSpot(static_cast<int>(i))).norm(), 1e-9);
      }
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_LE(worst, 1e-3);
}

TEST(Replay, BadInputNamesTheScenarioPlace) {
  const std::string dir = Scene(Walker(1, 0, 40, {0, 0}, {1, 0}));
  try {
    test::ScenarioFromYaml(fmt::format(R"(
world: $WORLDS/crossing_room.xml
agents:
  - name: p1
    kind: human
    start: [0, 0, 0]
    behaviour: {{type: replay, recording: {}, track: 7}}
)",
                                       dir));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(std::regex_match(std::string(e.what()),
                                 std::regex(R"(.*scenario.yaml:7:\d+: the recording .* has no track 7.*)")))
        << e.what();
  }
}

TEST(Replay, HandsThePersonToAReactiveModelOnceAtTheStatedDistance) {
  // The person walks +x at 1 m/s for 10 s; the robot drives the other way 1 m aside.
  const std::string dir = Scene(Walker(1, 0, 250, {-5, 0}, {1, 0}));
  const Recording rec = LoadRecording(dir);
  ImportOptions io;
  io.models_dir = test::SourceDir() + "/models";
  io.recording_path = dir;
  io.controller = "go_to_goal";
  io.robot_start_m = Vec2(4, 1);
  io.robot_goal_m = Vec2(-4, 1);
  const ImportedScene scene = ImportRecording(rec, io);
  std::string yaml = scene.scenario_yaml;
  const std::size_t at = yaml.find("track: 1, t0_s: ");
  ASSERT_NE(at, std::string::npos) << yaml;
  yaml.replace(at, yaml.find('}', at) - at,
               "track: 1, t0_s: 0, react_within_m: 2.5, react_as: {type: social_force, speed_sd_mps: 0}");
  const std::string out = test::TempDir();
  test::WriteFile(out, "world.xml", scene.world_xml);
  Scenario s = LoadScenario(test::WriteFile(out, "scenario.yaml", yaml));
  s.timing.timeout_s = 14.0;
  TrialOptions o;
  o.record_trajectory = true;
  const TrialResult r = RunTrial(s, 1, o);
  ASSERT_NE(r.outcome, TrialOutcome::kError) << r.message;
  std::map<std::string, double> m(r.agents[1].extra.begin(), r.agents[1].extra.end());
  EXPECT_EQ(m.at("reacted"), 1.0);
  // At the first control tick (20 Hz) within 2.5 m: closing at ≤ 1.5 m/s, ≤ 0.075 m inside.
  EXPECT_LE(m.at("react_distance_m"), 2.5);
  EXPECT_GT(m.at("react_distance_m"), 2.5 - 0.075);
  EXPECT_GT(m.at("reacted_s"), 0.0);
  const double t_switch = m.at("react_t_s");
  // On its track until the switch; continuous through it; a reactive walker after it.
  const Track& t = *rec.Find(1);
  double before = 0, jump = 0, after = 0;
  Vec2 last = Vec2::Zero();
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    const TrajectorySample& q = r.trajectory[k];
    const Vec2 p = q.poses[1].position();
    if (k > 0 && std::fabs(q.t_s - t_switch) < 0.3) jump = std::max(jump, (p - last).norm());
    last = p;
    const double off = (p - TrackAt(t, q.t_s).pos_m).norm();
    if (q.t_s <= t_switch) before = std::max(before, off);
    if (q.t_s > t_switch && q.t_s < t.end_s()) after = std::max(after, off);
  }
  EXPECT_LT(before, 1e-3);
  EXPECT_LT(jump, 0.2);    // 0.1 s between samples at ≤ 1.3 × 1 m/s
  EXPECT_GT(after, 0.01);  // the social force pushes it off the recorded line
}

// A scored model in its recorded group (as score-humans scores it, RECORDING#GROUP) walks with its
// replayed mate (Moussaïd et al. 2010's coherence, docs/crowds.md#groups); without the group it
// takes the mate for a stranger and keeps its distance.
TEST(Replay, AModelWalksWithItsReplayedGroupMate) {
  // The mate (track 2) walks +x at 1 m/s 1.4 m beside the scored person's start, for 10 s.
  const std::string dir = Scene(Walker(1, 0, 250, {-5, 0}, {1, 0}) + Walker(2, 0, 250, {-5, 1.4}, {1, 0}), "1 2\n");
  const Recording rec = LoadRecording(dir);
  ImportOptions io;
  io.models_dir = test::SourceDir() + "/models";
  io.recording_path = dir;
  const std::string out = test::TempDir();
  test::WriteFile(out, "world.xml", ImportRecording(rec, io).world_xml);
  // Mean distance to the mate over the walk.
  auto mean_gap = [&](const std::string& model, const std::string& group) {
    const std::string yaml = fmt::format(R"(
world: world.xml
models_dir: {0}
timing: {{timeout_s: 12}}
agents:
  - name: subject
    kind: human
    start: [-5, 0, 0]
    behaviour: {{type: {1}, goal: [5, 0], preferred_speed_mps: 1, speed_sd_mps: 0, initial_velocity_mps: [1, 0]{2}}}
  - name: mate
    kind: human
    start: [-5, 1.4, 0]
    behaviour: {{type: replay, recording: {3}, track: 2, t0_s: 0}}
)",
                                         io.models_dir, model, group, dir);
    const Scenario s = LoadScenario(test::WriteFile(out, "scenario.yaml", yaml));
    TrialOptions o;
    o.record_trajectory = true;
    const TrialResult r = RunTrial(s, 1, o);
    EXPECT_NE(r.outcome, TrialOutcome::kError) << r.message;
    double sum = 0;
    int n = 0;
    for (const TrajectorySample& q : r.trajectory)
      if (q.t_s > 1.0 && q.t_s < 9.0) sum += (q.poses[0].position() - q.poses[1].position()).norm(), ++n;
    return n ? sum / n : 0.0;
  };
  const std::string group = fmt::format(R"(, group: "{}")", ReplayGroupName(dir, rec.Find(2)->group));
  for (const std::string model : {"social_force", "power_law"}) {
    SCOPED_TRACE(model);
    const double stranger = mean_gap(model, "");
    const double mate = mean_gap(model, group);
    // Coherence pulls it within (N − 1)/2 = 0.5 m of the pair's centre: a gap near 1 m.
    EXPECT_LT(mate, stranger - 0.2) << "mate " << mate << " m, stranger " << stranger << " m";
    EXPECT_GT(mate, 0.5);  // the bodies stay apart
  }
}

HumanValidationOptions Options(const std::vector<std::string>& models, int jobs = 1) {
  HumanValidationOptions o;
  o.models = models;
  o.jobs = jobs;
  o.work_dir = test::TempDir();
  o.models_dir = test::SourceDir() + "/models";
  return o;
}

const PersonScore& Only(const SceneScores& s, const std::string& model) {
  for (const ModelScores& m : s.models)
    if (m.model == model) return m.people.at(0);
  throw std::runtime_error("no model " + model);
}

TEST(HumanValidation, APersonWalkingAloneOnAStraightLineScoresAboutZero) {
  // 10 s at 1.2 m/s along x, nobody else.
  const std::string dir = Scene(Walker(1, 0, 250, {-6, 0.5}, {1.2, 0}));
  const Recording rec = LoadRecording(dir);
  const SceneScores s = ScoreScene(rec, dir, Options({}));
  ASSERT_EQ(s.people, 1);
  EXPECT_LT(Only(s, "straight_line").ade_m, 1e-9);
  EXPECT_LT(Only(s, "constant_velocity").ade_m, 1e-9);
  // The models start at the recorded velocity and walk the line at the recorded speed; they
  // differ only by stopping at the goal where the recorded person walks through it: braking
  // from 1.2 m/s within ≈ 0.5–1 s (the social force's τ = 0.5 s, walking's 1.5 m/s², ORCA's
  // goal approach), a lag ≤ 0.6 m over the last second of 10 s, so ADE ≤ 0.06 m.
  for (const std::string m : {"walking", "social_force", "social_force_surface", "social_force_centre", "orca"}) {
    SCOPED_TRACE(m);
    const PersonScore& p = Only(s, m);
    EXPECT_EQ(p.outcome, "success");
    // ORCA too: with CrowdNav's obstacle horizon of 5 s the scene's corner posts capped its
    // speed towards them at (d − r)/5 s, so it slowed from metres before its goal (ADE 0.062 m);
    // with 0.15 s (docs/crowds.md#orca) it walks the line like the others.
    EXPECT_LT(p.ade_m, 0.06);
    EXPECT_LT(p.fde_m, 0.6);
    EXPECT_FALSE(p.stuck);
    // PathLengthRatio stops both paths 0.5 m short of the end: the recorded line's length.
    EXPECT_NEAR(p.path_ratio, 1.0, 0.01);
    EXPECT_TRUE(std::isinf(p.proximity.min_any_m));  // alone
  }
}

TEST(HumanValidation, TwoPeopleOnACollisionCourseCollideUnderConstantVelocity) {
  // Head-on along y = 0, each swerving 0.4 m aside from 2 s on (past each other 0.8 m apart).
  // Walked on at its first velocity, each passes 0.4 m from the other as recorded: a collision.
  std::string rows;
  for (int k = 0; k <= 25; ++k) {
    const double t = k * 0.4, side = t < 2 ? 0.0 : std::min(0.4, (t - 2) * 0.4);
    const double vy = t < 2 || t > 3 ? 0.0 : 0.4;
    rows += fmt::format("{} 1 {} 0 {} 1 0 {}\n", k * 10, -5 + t, side, vy);
    rows += fmt::format("{} 2 {} 0 {} -1 0 {}\n", k * 10, 5.4 - t, -side, -vy);  // they meet at a sample
  }
  const std::string dir = Scene(rows);
  const SceneScores s = ScoreScene(LoadRecording(dir), dir, Options({"constant_velocity", "straight_line"}));
  const ModelSummary recorded = SummarizeRecorded(s);
  EXPECT_DOUBLE_EQ(recorded.collision_share, 0.0) << PeopleCsv({s});
  EXPECT_DOUBLE_EQ(Summarize(s, s.models[0]).collision_share, 1.0) << PeopleCsv({s});
  EXPECT_DOUBLE_EQ(Summarize(s, s.models[0]).collision_share_strangers, 1.0);
}

TEST(HumanValidation, ResultsDoNotDependOnJobs) {
  std::string rows = Walker(1, 0, 250, {-5, 0}, {1, 0}) + Walker(2, 0, 250, {5, 0.2}, {-1, 0}) +
                     Walker(3, 20, 250, {0, -4}, {0, 0.9}) + Walker(4, 20, 250, {0.6, -4}, {0, 0.9});
  const std::string dir = Scene(rows, "3 4\n");
  const Recording rec = LoadRecording(dir);
  const std::vector<std::string> models = {"straight_line", "social_force_surface", "orca", "walking"};
  const SceneScores one = ScoreScene(rec, dir, Options(models, 1));
  const SceneScores two = ScoreScene(rec, dir, Options(models, 2));
  EXPECT_EQ(one.people, 4);
  EXPECT_EQ(PeopleCsv({one}), PeopleCsv({two}));
  EXPECT_EQ(ScoresCsv({one}), ScoresCsv({two}));
  // The group mates (3, 4 walk side by side 0.6 m apart) are scored apart from strangers.
  const ModelSummary recorded = SummarizeRecorded(one);
  EXPECT_DOUBLE_EQ(recorded.collision_share_mates, 0.0);
  EXPECT_NEAR(one.recorded[2].proximity.min_group_mate_m, 0.6, 1e-9);
}

}  // namespace
}  // namespace hrisim
