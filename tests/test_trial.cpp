// Whole trials in every world: completion, determinism, end rules, CSV and render output.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <regex>
#include <thread>
#include <filesystem>
#include <fstream>

#include <fmt/core.h>
#include <lodepng.h>
#include <gtest/gtest.h>

#include "sim/trial.h"
#include "results/trials_csv.h"
#include "fixture.h"

namespace hrisim {
namespace {

std::string Scenario_(const std::string& name) { return test::SourceDir() + "/scenarios/go-to-goal/" + name + ".yaml"; }

class EveryWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryWorld, TrialRunsToCompletion) {
  const Scenario s = LoadScenario(Scenario_(GetParam()));
  TrialOptions o;
  o.record_trajectory = true;
  const TrialResult r = RunTrial(s, s.seed, o);
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  EXPECT_EQ(r.message, "");  // no MuJoCo warnings
  for (const AgentResult& a : r.agents) {
    if (a.outcome == AgentOutcome::kNoGoal) continue;
    EXPECT_EQ(a.outcome, AgentOutcome::kReached) << a.name;
    EXPECT_GT(a.time_to_goal_s, 0.0) << a.name;
    EXPECT_GT(a.path_length_m, 0.0) << a.name;
  }
  EXPECT_FALSE(r.trajectory.empty());
}

INSTANTIATE_TEST_SUITE_P(GoToGoal, EveryWorld,
                         ::testing::Values("crossing", "corridor", "curved-room", "kitchen", "lab"));

bool SameTrajectory(const TrialResult& a, const TrialResult& b) {
  if (a.trajectory.size() != b.trajectory.size()) return false;
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    const auto& pa = a.trajectory[i].poses;
    const auto& pb = b.trajectory[i].poses;
    if (pa.size() != pb.size() || std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Pose2)) != 0) return false;
  }
  return true;
}

TEST(Trial, SameSeedGivesBitIdenticalTrajectories) {
  const Scenario s = LoadScenario(Scenario_("lab"));  // has start-time jitter drawn from the seed
  TrialOptions o;
  o.record_trajectory = true;
  const TrialResult a = RunTrial(s, 7, o);
  const TrialResult b = RunTrial(s, 7, o);
  const TrialResult c = RunTrial(s, 8, o);
  ASSERT_EQ(a.outcome, TrialOutcome::kSuccess);
  EXPECT_TRUE(SameTrajectory(a, b));
  EXPECT_FALSE(SameTrajectory(a, c));  // the seed does reach the human's start jitter
  EXPECT_EQ(FormatTrialsCsv(s, {{"x", "default", {}, a}}), FormatTrialsCsv(s, {{"x", "default", {}, b}}));
}

TEST(Trial, DeterministicAcrossThreads) {
  const Scenario s = LoadScenario(Scenario_("crossing"));
  TrialOptions o;
  o.record_trajectory = true;
  const TrialResult here = RunTrial(s, 3, o);
  TrialResult there;
  std::thread worker([&] { there = RunTrial(s, 3, o); });
  worker.join();
  EXPECT_TRUE(SameTrajectory(here, there));
}

TEST(Trial, TimeoutEndsTheTrial) {
  const Scenario s = test::ScenarioFromYaml(R"(
world: $WORLDS/lab.xml
timing: {timeout_s: 3}
agents:
  - {name: robot, kind: robot, start: robot_north, goal: robot_south, controller: {type: go_to_goal}}
)");
  const TrialResult r = RunTrial(s, 1);
  EXPECT_EQ(r.outcome, TrialOutcome::kTimeout);
  EXPECT_NEAR(r.sim_time_s, 3.0, 0.003);
  EXPECT_EQ(r.agents[0].outcome, AgentOutcome::kNotReached);
  EXPECT_TRUE(std::isnan(r.agents[0].time_to_goal_s));
}

TEST(Trial, StoppedTimeCountsWaiting) {
  // The robot's goal is where it stands; a second goal is far: it turns in place first (stopped).
  const Scenario s = test::ScenarioFromYaml(R"(
world: $WORLDS/lab.xml
agents:
  - {name: robot, kind: robot, start: [6, -0.5, 0], goals: [[6, -3.5]], controller: {type: go_to_goal}}
)");
  const TrialResult r = RunTrial(s, 1);
  ASSERT_EQ(r.outcome, TrialOutcome::kSuccess);
  EXPECT_GT(r.agents[0].stopped_time_s, 0.5);  // turning 90 deg in place
  EXPECT_LT(r.agents[0].stopped_time_s, 5.0);
  EXPECT_NEAR(r.agents[0].path_length_m, 3.0, 0.1);
}

TEST(TrialsCsv, HasStableColumnsAndOneRowPerTrial) {
  const Scenario s = LoadScenario(Scenario_("crossing"));
  const TrialResult r = RunTrial(s, 1);
  TrialResult failed;
  failed.outcome = TrialOutcome::kError;
  failed.finished = true;
  failed.message = "boom, \"quoted\"";
  const std::string csv = FormatTrialsCsv(s, {{"t0", "default", {}, r}, {"t1", "default", {}, failed}});
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("trial_id,scenario,variant,seed,outcome,sim_time_s,robot.outcome,robot.time_to_goal_s,"
                         "robot.path_length_m,robot.stopped_time_s,robot.collisions,robot.min_distance_interferer_m,"
                         "robot.total_rotation_rad,robot.heading_reversals,robot.alpha_mean_deg",
                         0),
            0u)
      << header;
  for (const char* column : {",interferer.outcome,", ",robot.passed_first_interferer,", ",robot.reaccelerations,"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  EXPECT_EQ(header.substr(header.size() - 8), ",message");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  // An errored trial keeps every column (empty values) and its quoted message.
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_EQ(std::count(last.begin(), last.end(), ','), std::count(header.begin(), header.end(), ',') + 1) << last;
  EXPECT_NE(last.find("\"boom, \"\"quoted\"\"\""), std::string::npos) << last;
}

TEST(Cli, RunWritesTrialsCsv) {
  const std::string out = test::TempDir() + "/run";
  const std::string cmd =
      std::string(HRISIM_BINARY) + " run " + Scenario_("crossing") + " --seed 5 --out " + out + " >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out + "/trials.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header.rfind("trial_id,scenario,variant,seed,outcome", 0), 0u);
  EXPECT_NE(row.find(",5,success,"), std::string::npos) << row;
  EXPECT_FALSE(std::filesystem::exists(out + "/trials.csv.tmp"));
}

TEST(Cli, RenderWritesAPngOfTheRequestedSize) {
  const std::string png = test::TempDir() + "/frame.png";
  const std::string cmd = std::string(HRISIM_BINARY) + " render " + Scenario_("kitchen") + " --out " + png +
                          " --at 3 --width 320 --height 200 --camera perspective >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::vector<unsigned char> rgb;
  unsigned w = 0, h = 0;
  ASSERT_EQ(lodepng::decode(rgb, w, h, png, LCT_RGB, 8), 0u);
  EXPECT_EQ(w, 320u);
  EXPECT_EQ(h, 200u);
  bool varied = false;
  for (std::size_t i = 3; i < rgb.size() && !varied; ++i) varied = rgb[i] != rgb[i % 3];
  EXPECT_TRUE(varied) << "single-colour image";
}

// --crop shrinks the height to the walls' aspect; transparent writes RGBA with empty pixels clear;
// the overlays and a footprint figure over two trials render (docs/renders.md).
TEST(Cli, RenderCropsToTheSceneWithATransparentBackground) {
  const std::string png = test::TempDir() + "/figure.png";
  const std::string cmd = std::string(HRISIM_BINARY) + " render " + Scenario_("kitchen") + " --out " + png +
                          " --at 3 --width 320 --height 320 --crop --background transparent --overlay scale,legend,time"
                          " --style footprints --interval 1 --trials 2 >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::vector<unsigned char> rgba;
  unsigned w = 0, h = 0;
  ASSERT_EQ(lodepng::decode(rgba, w, h, png, LCT_RGBA, 8), 0u);
  EXPECT_EQ(w, 320u);
  EXPECT_LT(h, 320u) << "the kitchen is wider than high";
  std::size_t clear = 0, opaque = 0;
  for (std::size_t i = 3; i < rgba.size(); i += 4) (rgba[i] == 0 ? clear : opaque) += 1;
  EXPECT_GT(clear, 0u) << "nothing transparent";
  EXPECT_GT(opaque, w * h / 20) << "walls, robots and overlays missing";
}

TEST(Cli, RenderRejectsAnUnknownCamera) {
  const std::string cmd =
      std::string(HRISIM_BINARY) + " render " + Scenario_("kitchen") + " --out /tmp/x.png --camera fisheye 2>/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace
}  // namespace hrisim

namespace hrisim {
namespace {

TEST(Cli, RenderWritesAFrameSequence) {
  const std::string dir = test::TempDir();
  const std::string cmd = std::string(HRISIM_BINARY) + " render " + test::SourceDir() +
                          "/scenarios/go-to-goal/lab.yaml --frames-fps 4 --at 1 --width 64 --height 48 --out " + dir +
                          " >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (int k = 0; k <= 4; ++k) EXPECT_TRUE(std::filesystem::exists(fmt::format("{}/frame_{:05d}.png", dir, k))) << k;
  EXPECT_FALSE(std::filesystem::exists(dir + "/frame_00005.png"));
}

// ffprobe's count of the frames it decodes from FILE; -1 when it cannot read it.
int CountedFrames(const std::string& file) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of csv=p=0 '" +
      file + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  int n = -1;
  if (std::fscanf(p, "%d", &n) != 1) n = -1;
  pclose(p);
  return n;
}

// --frames-fps creates its folder; --video encodes the frames as an MP4 or a GIF with every
// frame in it (issue 28).
TEST(Cli, RenderVideoHasEveryFrameAsMp4AndGif) {
  if (std::system("command -v ffprobe >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "ffprobe is not installed (scripts/install-deps.sh installs ffmpeg, which has it)";
  for (const std::string ext : {"mp4", "gif"}) {
    const std::string dir = test::TempDir() + "/not/yet/there";
    const std::string video = test::TempDir() + "/trial." + ext;
    const std::string cmd = std::string(HRISIM_BINARY) + " render " + test::SourceDir() +
                            "/scenarios/go-to-goal/lab.yaml --frames-fps 5 --at 1.4 --width 64 --height 48 --out " +
                            dir + " --video " + video + " >/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << ext;
    EXPECT_TRUE(std::filesystem::exists(dir + "/frame_00007.png")) << ext;  // t = 0, 0.2, ..., 1.4
    EXPECT_EQ(CountedFrames(video), 8) << ext;
    // Again into the same folder, shorter: the video has this run's frames, not the last run's.
    const std::string again = std::regex_replace(cmd, std::regex("--at 1.4"), "--at 0.4");
    ASSERT_EQ(std::system(again.c_str()), 0) << ext;
    EXPECT_EQ(CountedFrames(video), 3) << ext;
  }
}

}  // namespace
}  // namespace hrisim
