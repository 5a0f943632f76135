// Recorded pedestrians (docs/recordings.md): the shipped ETH, Hotel and Zara01 scenes load with
// the README's facts, interpolation goes through the samples, bad files are named file:line,
// every scene imports into a world that compiles, and the scoring maths on synthetic people with
// known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include <fmt/core.h>

#include "batch/sweep.h"
#include "fixture.h"
#include "recordings/import.h"
#include "recordings/recording.h"
#include "recordings/scores.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

std::string SceneDir(const std::string& scene) { return test::SourceDir() + "/models/recordings/" + scene; }

struct SceneFacts {
  const char* name;
  int people;  // models/recordings/README.md
  int frames_per_sample;
  double near_share;  // measured: people within 0.5 m of someone (docs/recordings.md)
};
constexpr SceneFacts kScenes[] = {{"eth", 360, 6, 0.106}, {"hotel", 390, 10, 0.121}, {"zara01", 148, 10, 0.155}};

TEST(RecordingLoad, EveryShippedSceneHasTheReadmesPeopleAndFrameStep) {
  for (const SceneFacts& f : kScenes) {
    SCOPED_TRACE(f.name);
    const Recording r = LoadRecording(SceneDir(f.name));
    EXPECT_EQ(r.name, f.name);
    EXPECT_EQ(static_cast<int>(r.tracks.size()), f.people);
    EXPECT_EQ(r.frames_per_sample, f.frames_per_sample);
    EXPECT_DOUBLE_EQ(r.sample_period_s, 0.4);
    EXPECT_FALSE(r.obstacles.empty());
    EXPECT_FALSE(r.groups.empty());
    EXPECT_FALSE(r.destinations.empty());
    for (const Track& t : r.tracks) {
      ASSERT_FALSE(t.samples.empty());
      for (std::size_t k = 1; k < t.samples.size(); ++k) ASSERT_GT(t.samples[k].t_s, t.samples[k - 1].t_s);
    }
    // The 0.4 s per annotation is what the recorded velocities say: inside a track they are the
    // central differences of the positions over one annotation each way.
    std::vector<double> err;
    for (const Track& t : r.tracks)
      for (std::size_t k = 1; k + 1 < t.samples.size(); ++k) {
        const TrackSample &a = t.samples[k - 1], &b = t.samples[k + 1];
        if (std::fabs(b.t_s - a.t_s - 0.8) > 1e-6) continue;
        err.push_back((t.samples[k].vel_mps - (b.pos_m - a.pos_m) / 0.8).norm());
      }
    ASSERT_GT(err.size(), 100u);
    std::sort(err.begin(), err.end());
    EXPECT_LT(err[err.size() / 2], 0.01) << "median |v − Δp/Δt| in m/s";
  }
  EXPECT_EQ(LoadRecording(SceneDir("hotel")).pillars.size(), 3u);
}

TEST(RecordingLoad, GroupsSharingAPersonAreOneGroup) {
  const Recording r = LoadRecording(SceneDir("eth"));
  const Track* a = r.Find(237);
  const Track* b = r.Find(242);  // 237–240 and 238, 241, 242 are two lines sharing 238
  ASSERT_TRUE(a && b);
  EXPECT_GE(a->group, 0);
  EXPECT_EQ(a->group, b->group);
  for (const std::vector<int>& g : r.groups) {
    EXPECT_GE(g.size(), 2u);
    for (int id : g) EXPECT_EQ(r.Find(id)->group, &g - r.groups.data());
  }
}

TEST(RecordingInterpolation, ReproducesTheRecordedPositionsAtSampleTimes) {
  for (const SceneFacts& f : kScenes) {
    const Recording r = LoadRecording(SceneDir(f.name));
    for (const Track& t : r.tracks)
      for (const TrackSample& s : t.samples)
        for (Interpolation i : {Interpolation::kHermite, Interpolation::kLinear}) {
          const TrackState st = TrackAt(t, s.t_s, i);
          ASSERT_TRUE(st.present);
          ASSERT_LE((st.pos_m - s.pos_m).norm(), 1e-3) << f.name << " person " << t.id << " at " << s.t_s;
        }
  }
}

TEST(RecordingInterpolation, PresenceVelocityAndHeading) {
  Track t;
  t.id = 1;
  t.samples = {{10.0, {0, 0}, {1, 0}}, {10.4, {0.4, 0}, {1, 0}}, {10.8, {0.8, 0}, {0, 0}}};
  EXPECT_FALSE(TrackAt(t, 9.99).present);
  EXPECT_FALSE(TrackAt(t, 10.81).present);
  EXPECT_EQ(TrackAt(t, 11.0).pos_m, Vec2(0.8, 0));
  EXPECT_TRUE(TrackAt(t, 10.0).present);
  EXPECT_TRUE(TrackAt(t, 10.8).present);
  // Hermite with v = 1 m/s at both ends of a 0.4 m interval is the straight constant walk.
  const TrackState mid = TrackAt(t, 10.2);
  EXPECT_NEAR(mid.pos_m.x(), 0.2, 1e-12);
  EXPECT_NEAR(mid.vel_mps.x(), 1.0, 1e-12);
  EXPECT_NEAR(TrackAt(t, 10.2, Interpolation::kLinear).vel_mps.x(), 1.0, 1e-12);
  // Standing at the last sample: the heading of the walk before it, not atan2(0, 0).
  t.samples[2].pos_m = {0.8, 0};
  t.samples[1].vel_mps = {0, 1};
  EXPECT_NEAR(TrackAt(t, 10.8).heading_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(TrackAt(t, 10.0).heading_rad, 0.0, 1e-12);
}

TEST(RecordingWindow, KeepsThePeoplePresentAndTheirGroups) {
  const Recording r = LoadRecording(SceneDir("zara01"));
  const Recording w = SelectWindow(r, 20.0, 40.0);
  ASSERT_FALSE(w.tracks.empty());
  EXPECT_LT(w.tracks.size(), r.tracks.size());
  for (const Track& t : w.tracks) {
    EXPECT_GE(t.start_s(), 20.0 - 1e-9);
    EXPECT_LE(t.end_s(), 40.0 + 1e-9);
    if (t.group >= 0) {
      EXPECT_GE(w.groups[t.group].size(), 2u);
    }
  }
  EXPECT_NE(test::ConfigErrorOf([&] { SelectWindow(r, 5, 4); }).find("before the start"), std::string::npos);
}

std::string BadScene(const std::string& obsmat, const std::string& groups = "", const std::string& map = "") {
  const std::string dir = test::TempDir();
  test::WriteFile(dir, "obsmat.txt", obsmat);
  if (!groups.empty()) test::WriteFile(dir, "groups.txt", groups);
  if (!map.empty()) test::WriteFile(dir, "map.xml", map);
  return dir;
}

std::string LoadError(const std::string& dir) {
  return test::ConfigErrorOf([&] { LoadRecording(dir); });
}

// The whole message matches (the Drake way: the message, not only that it failed).
#define EXPECT_ERROR(message, pattern)                            \
  do {                                                            \
    const std::string m_ = (message);                             \
    EXPECT_TRUE(std::regex_match(m_, std::regex(pattern))) << m_; \
  } while (0)

constexpr const char* kTwoRows =
    "1 1 0 0 0 1 0 0\n"
    "11 1 0.4 0 0 1 0 0\n";

TEST(RecordingErrors, NameFileLineAndWhatWasExpected) {
  EXPECT_ERROR(LoadError(BadScene(std::string(kTwoRows) + "21 1 0.8 0 0 1 0\n")),
               (".*obsmat.txt:3: expected 8 numbers \\(frame id pos_x pos_z pos_y v_x v_z v_y\\), "
                "got 7 fields"));
  EXPECT_ERROR(LoadError(BadScene("1 1 0 0 0 1 0 0\n11 1 abc 0 0 1 0 0\n")),
               (".*obsmat.txt:2: expected pos_x \\(a number\\), got 'abc'"));
  EXPECT_ERROR(LoadError(BadScene("1.5 1 0 0 0 1 0 0\n")),
               (".*obsmat.txt:1: expected a frame number \\(an integer\\), got '1.5'"));
  EXPECT_ERROR(LoadError(BadScene(std::string(kTwoRows) + "11 1 0.4 0 0 1 0 0\n")),
               (".*obsmat.txt:3: person 1 at frame 11 again \\(first at line 2\\)"));
  EXPECT_ERROR(LoadError(BadScene(kTwoRows, "1\n\n1 7\n")), (".*groups.txt:3: person 7 has no track in obsmat.txt"));
  EXPECT_ERROR(LoadError(BadScene(kTwoRows, "", "<Lines>\n  <Line x1=\"0\" y1=\"1\"\n x2=\"2\" />\n</Lines>\n")),
               (".*map.xml:2: expected attribute y2=\"NUMBER\" in <Line.*"));
  EXPECT_ERROR(LoadError(BadScene(kTwoRows, "", "<Circle x=\"0\" y=\"1\" radius=\"-1\"/>")),
               (".*map.xml:1: expected a positive radius, got -1"));
  EXPECT_ERROR(LoadError(test::TempDir()), (".*obsmat.txt: cannot read recording.*"));
  // Another scene's frame step is derived from the data; a shipped scene's is checked.
  EXPECT_EQ(LoadRecording(BadScene(kTwoRows)).frames_per_sample, 10);
  const std::string eth = test::TempDir() + "/eth";
  std::filesystem::create_directories(eth);
  test::WriteFile(eth, "obsmat.txt", kTwoRows);
  EXPECT_ERROR(LoadError(eth), (".*scene 'eth' steps its frame numbers by 6 per annotation, "
                                "but the data by 10"));
}

TEST(RecordingImport, EveryShippedSceneImportsIntoAWorldThatCompiles) {
  for (const SceneFacts& f : kScenes) {
    SCOPED_TRACE(f.name);
    const Recording r = LoadRecording(SceneDir(f.name));
    const std::string out = test::TempDir();
    ImportOptions o;
    o.models_dir = test::SourceDir() + "/models";
    o.recording_path = SceneDir(f.name);
    o.people = ImportedPeople::kScript;
    const ImportedScene s = ImportRecording(r, o);
    EXPECT_EQ(s.people, f.people);
    test::WriteFile(out, "world.xml", s.world_xml);
    const std::string file = test::WriteFile(out, "scenario.yaml", s.scenario_yaml);
    const Sweep sweep = LoadSweep(file);
    const Scenario& sc = sweep.configurations.front().scenario;
    EXPECT_EQ(static_cast<int>(sc.agents.size()), f.people + 1);
    EXPECT_TRUE(sc.world->HasSite("robot_start"));
    // Every wall line is a box of the documented size.
    const mjModel* m = sc.world->model();
    int walls = 0;
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_type[g] == mjGEOM_BOX && std::string(mj_id2name(m, mjOBJ_GEOM, g)).rfind("wall_", 0) == 0) {
        ++walls;
        EXPECT_NEAR(m->geom_size[3 * g + 1], 0.05, 1e-9);
        EXPECT_NEAR(m->geom_size[3 * g + 2], 0.5, 1e-9);
      }
    EXPECT_EQ(walls, static_cast<int>(r.obstacles.size()));
    // The replay form names each person's track.
    o.people = ImportedPeople::kReplay;
    const ImportedScene replay = ImportRecording(r, o);
    EXPECT_NE(replay.scenario_yaml.find(
                  fmt::format("{{type: replay, recording: {}, track: {}", o.recording_path, r.tracks.front().id)),
              std::string::npos);
  }
}

TEST(RecordingImport, AWindowRunsAndItsPeopleFollowTheirTracks) {
  const Recording r = LoadRecording(SceneDir("zara01"));
  ImportOptions o;
  o.models_dir = test::SourceDir() + "/models";
  o.t0_s = 30.0;
  o.t1_s = 45.0;
  o.controller = "go_to_goal";
  o.people = ImportedPeople::kScript;
  const ImportedScene s = ImportRecording(r, o);
  const std::string out = test::TempDir();
  test::WriteFile(out, "world.xml", s.world_xml);
  const Scenario sc = LoadScenario(test::WriteFile(out, "scenario.yaml", s.scenario_yaml));
  TrialOptions to;
  to.record_trajectory = true;
  const TrialResult result = RunTrial(sc, 1, to);
  ASSERT_NE(result.outcome, TrialOutcome::kError) << result.message;
  const Recording w = SelectWindow(r, 30.0, 45.0);
  EXPECT_GE(result.sim_time_s, w.end_s() - 30.0 - 0.01);  // until the last scripted person is through
  // Each scripted person is at its recorded position at the recorded times (a trajectory sample
  // every 0.1 s, so the annotation times 0.4 s apart fall on samples).
  int checked = 0;
  for (std::size_t i = 0; i < sc.agents.size(); ++i) {
    const std::string& name = sc.agents[i].name;
    if (name == "robot") continue;
    const Track* t = w.Find(std::stoi(name.substr(1)));
    ASSERT_TRUE(t) << name;
    for (const TrajectorySample& p : result.trajectory)
      for (const TrackSample& q : t->samples)
        if (std::fabs(p.t_s + 30.0 - q.t_s) < 1e-6) {
          EXPECT_LT((p.poses[i].position() - q.pos_m).norm(), 0.01) << name << " at " << q.t_s;
          ++checked;
        }
  }
  EXPECT_GT(checked, 100);
}

TEST(RecordingImport, TheCommandWritesAScenarioThatValidates) {
  const std::string out = test::TempDir() + "/zara";
  const std::string log = out + ".log";
  const std::string cmd = fmt::format("{} import-recording {} --out {} --window 0 30 >{} 2>&1", HRISIM_BINARY,
                                      SceneDir("zara01"), out, log);
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("scenario.yaml: ok"), std::string::npos) << text.str();
  // Again without --overwrite: bad input, nothing replaced.
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
}

// Scores.

Track Walker(int id, Vec2 from, Vec2 vel, double t0, int samples, int group = -1) {
  Track t;
  t.id = id;
  t.group = group;
  for (int k = 0; k < samples; ++k) t.samples.push_back({t0 + 0.4 * k, from + vel * (0.4 * k), vel});
  return t;
}

TEST(RecordingScores, StraightLineBaselineScoresZeroOnAStraightWalker) {
  const Track rec = Walker(1, {0, 0}, {1.2, 0.5}, 3.0, 26);  // 10 s at 1.3 m/s
  const Track line = StraightLineBaseline(rec);
  EXPECT_NEAR(AverageDisplacementError(line, rec), 0.0, 1e-9);
  EXPECT_NEAR(FinalDisplacementError(line, rec), 0.0, 1e-9);
  EXPECT_NEAR(PathLengthRatio(line, rec), 1.0, 1e-9);  // both paths end within 0.5 m of the goal
  EXPECT_NEAR(ArrivalTimeError(line, rec), -0.5 / 1.3, 1e-9);
  EXPECT_NEAR(ArrivalTimeError(line, rec, 1e-9), 0.0, 1e-6);
  EXPECT_NEAR(AverageDisplacementError(ConstantVelocityBaseline(rec), rec), 0.0, 1e-9);
  // A detour: the straight line is shorter, ADE > 0 and it arrives early.
  Track bent = rec;
  for (TrackSample& s : bent.samples) s.pos_m.y() += std::sin(kPi * (s.t_s - 3.0) / 10.0);
  const Track line2 = StraightLineBaseline(bent);
  EXPECT_GT(AverageDisplacementError(line2, bent), 0.1);
  EXPECT_NEAR(FinalDisplacementError(line2, bent), 0.0, 1e-9);
  EXPECT_LT(ArrivalTimeError(line2, bent, 1e-9), -0.1);
  EXPECT_NEAR(StraightLineBaseline(bent).samples.back().pos_m.x(), bent.samples.back().pos_m.x(), 1e-12);
}

TEST(RecordingScores, ConstantVelocityOnACollisionCourseCollides) {
  // Two people who, as recorded, swerve and pass 1 m apart; walking on at their first velocity
  // they meet head on.
  // They meet at t = 4.8 s, a recorded sample.
  Track a = Walker(1, {0, 0}, {1, 0}, 0, 25), b = Walker(2, {9.6, 0}, {-1, 0}, 0, 25);
  for (TrackSample& s : a.samples) s.pos_m.y() = 0.5 * std::sin(kPi * s.t_s / 9.6);
  for (TrackSample& s : b.samples) s.pos_m.y() = -0.5 * std::sin(kPi * s.t_s / 9.6);
  const std::vector<Proximity> recorded = PersonProximity({a, b});
  EXPECT_NEAR(recorded[0].min_any_m, 1.0, 1e-9);
  EXPECT_EQ(CollisionShare(recorded), 0.0);
  const std::vector<Proximity> cv = PersonProximity({ConstantVelocityBaseline(a), ConstantVelocityBaseline(b)});
  EXPECT_NEAR(cv[0].min_any_m, 0.0, 1e-9);
  EXPECT_EQ(CollisionShare(cv), 1.0);
  EXPECT_EQ(CollisionShare(cv, kScoringRadius_m, Others::kGroupMates), 0.0);
  EXPECT_EQ(CollisionShare(cv, kScoringRadius_m, Others::kStrangers), 1.0);
}

TEST(RecordingScores, GroupMatesAndStrangersApart) {
  // Two mates side by side 0.6 m apart, a stranger passing 3 m away, one alone much later.
  const std::vector<Track> people = {Walker(1, {0, 0}, {1, 0}, 0, 10, 0), Walker(2, {0, 0.6}, {1, 0}, 0, 10, 0),
                                     Walker(3, {8, 3}, {-1, 0}, 0, 10), Walker(4, {0, 0}, {1, 0}, 100, 5)};
  const std::vector<Proximity> p = PersonProximity(people);
  EXPECT_NEAR(p[0].min_group_mate_m, 0.6, 1e-9);
  EXPECT_NEAR(p[0].min_stranger_m, std::hypot(8.0 - 2 * 3.6, 3.0), 1e-9);  // at t = 3.6 s, x 3.6 and 4.4
  EXPECT_TRUE(std::isinf(p[2].min_group_mate_m));
  EXPECT_TRUE(std::isinf(p[3].min_any_m));
  EXPECT_NEAR(CollisionShare(p, 0.35), 0.5, 1e-12);  // the two mates, within 0.7 m
  EXPECT_EQ(MinDistances(p).size(), 3u);
  const GroupSeparation g = SeparationByGroup(p);
  EXPECT_EQ(g.people_with_mates, 2);
  EXPECT_EQ(g.people_with_strangers, 3);
  EXPECT_NEAR(g.group_mate_median_m, 0.6, 1e-9);
}

TEST(RecordingScores, KolmogorovSmirnovOfKnownSamples) {
  EXPECT_DOUBLE_EQ(KolmogorovSmirnov({1, 2, 3, 4}, {3, 4, 5, 6}), 0.5);
  EXPECT_DOUBLE_EQ(KolmogorovSmirnov({1, 2, 3}, {3, 2, 1}), 0.0);
  EXPECT_DOUBLE_EQ(KolmogorovSmirnov({1, 2}, {5, 6, 7}), 1.0);
  // Ties across the samples: at x = 1, F_a = 1 and F_b = 1/3 (scipy.stats.ks_2samp gives 2/3).
  EXPECT_DOUBLE_EQ(KolmogorovSmirnov({1, 1}, {1, 2, 3}), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(KolmogorovSmirnov({0.5, 1.5, 2.5, 3.5, 4.5}, {1, 2, 3}), 0.4);
  EXPECT_TRUE(std::isnan(KolmogorovSmirnov({}, {1})));
}

// The measured facts of docs/recordings.md, printed, and the shares of people within 0.5 m of
// someone as measured there (issue 25 quotes 11–23 %).
TEST(RecordingFacts, SharesAndDurationsPerScene) {
  for (const SceneFacts& f : kScenes) {
    const Recording r = LoadRecording(SceneDir(f.name));
    int long_tracks = 0, grouped = 0;
    for (const Track& t : r.tracks) long_tracks += t.duration_s() >= 8.0, grouped += t.group >= 0;
    const std::vector<Proximity> p = PersonProximity(r.tracks);
    const double share = CollisionShare(p);
    const GroupSeparation g = SeparationByGroup(p);
    std::printf(
        "%s: %zu people (%d in %zu groups), %.1f s (%.1f to %.1f), %d with >= 8 s of track; within 0.5 m of "
        "someone: %.1f %% (of a group mate %.1f %%, of a stranger %.1f %%); median closest mate %.2f m, stranger "
        "%.2f m\n",
        f.name, r.tracks.size(), grouped, r.groups.size(), r.end_s() - r.start_s(), r.start_s(), r.end_s(), long_tracks,
        100 * share, 100 * CollisionShare(p, kScoringRadius_m, Others::kGroupMates),
        100 * CollisionShare(p, kScoringRadius_m, Others::kStrangers), g.group_mate_median_m, g.stranger_median_m);
    EXPECT_NEAR(share, f.near_share, 0.0015) << f.name;
    EXPECT_LT(g.group_mate_median_m, g.stranger_median_m) << f.name;
  }
}

}  // namespace
}  // namespace hrisim
