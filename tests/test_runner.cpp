// The batch runner through the hrisim binary: determinism over --jobs and shards, merge,
// resume, errored trials, interrupted runs, time series and renders, bad input.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <regex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <lodepng.h>

#include "results/csv_table.h"
#include "fixture.h"

extern char** environ;

namespace hrisim {
namespace {

namespace fs = std::filesystem;

const std::string kSweep = test::SourceDir() + "/tests/data/sweep-crossing.yaml";  // 4 configurations
const std::string kCrossing = test::SourceDir() + "/scenarios/go-to-goal/crossing.yaml";

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct CliResult {
  int status = -1;
  std::string output;  // stdout and stderr
};

CliResult Hrisim(const std::string& args) {
  const std::string log = test::TempDir() + "/output.txt";
  const int st = std::system((std::string(HRISIM_BINARY) + " " + args + " >" + log + " 2>&1").c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, Read(log)};
}

// Runs hrisim and asserts its exit status; returns the output directory.
std::string RunInto(const std::string& dir, const std::string& args, int expected_status = 0) {
  const CliResult r = Hrisim(args + " --out " + dir);
  EXPECT_EQ(r.status, expected_status) << args << "\n" << r.output;
  return dir;
}

std::size_t DataRows(const std::string& csv) { return ParseCsv(csv, "trials.csv").rows.size(); }

TEST(Runner, TrialsCsvIsByteIdenticalForAnyNumberOfJobs) {
  const std::string dir = test::TempDir();
  RunInto(dir + "/j1", "run " + kSweep + " --trials 2 --jobs 1 -q");
  const CliResult r = Hrisim("run " + kSweep + " --trials 2 --jobs 2 --out " + dir + "/j2");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string a = Read(dir + "/j1/trials.csv");
  EXPECT_EQ(DataRows(a), 8u);
  EXPECT_EQ(a, Read(dir + "/j2/trials.csv"));
  EXPECT_EQ(Read(dir + "/j1/summary.csv"), Read(dir + "/j2/summary.csv"));
  // Rows in the deterministic order, the sweep parameter as a column.
  const CsvTable t = ParseCsv(a, "trials.csv");
  EXPECT_EQ(t.header[3], "agents.interferer.behaviour.steps.0.speed_mps");
  EXPECT_EQ(t.rows[0].fields[0], "slow/0/0");
  EXPECT_EQ(t.rows[3].fields[0], "slow/1/1");
  EXPECT_EQ(t.rows[7].fields[0], "fast/1/1");
  EXPECT_EQ(t.rows[7].fields[3], "0.5");
  // Not a terminal: plain progress lines on stderr.
  EXPECT_NE(r.output.find("hrisim: 8/8 trials"), std::string::npos) << r.output;
  const std::string manifest = Read(dir + "/j2/manifest.yaml");
  for (const char* key : {"hrisim_version:", "git_revision:", "mujoco_version: \"2.2.2\"", "host:", "start_utc:",
                          "end_utc:", "complete: true", "configuration_hash:", "jobs: 2", "max_speed_mps: 0.45"})
    EXPECT_NE(manifest.find(key), std::string::npos) << key << "\n" << manifest;
}

// Runs `run SWEEP ARGS` with 1 and with 2 jobs into dir/j1 and dir/j2, expects the same
// trials.csv with `rows` rows, and returns it.
std::string SameForOneAndTwoJobs(const std::string& dir, const std::string& run, std::size_t rows) {
  RunInto(dir + "/j1", run + " --jobs 1 -q");
  RunInto(dir + "/j2", run + " --jobs 2 -q");
  const std::string a = Read(dir + "/j1/trials.csv");
  EXPECT_EQ(DataRows(a), rows);
  EXPECT_EQ(a, Read(dir + "/j2/trials.csv"));
  return a;
}

// Sleeping items keep their state per trial (world/sleep.h): the kitchen's trials are the same
// for any number of jobs, and the switch turns them off from the command line.
TEST(Runner, SleepingItemsAreTheSameForAnyNumberOfJobs) {
  const std::string sweep = test::SourceDir() + "/tests/data/sweep-kitchen.yaml";
  const std::string dir = test::TempDir();
  const CsvTable t = ParseCsv(SameForOneAndTwoJobs(dir, "run " + sweep, 4), "trials.csv");
  for (const CsvRecord& row : t.rows) EXPECT_EQ(row.fields[ColumnIndex(t, "outcome")], "success") << row.fields[0];
  RunInto(dir + "/off", "run " + sweep + " --jobs 2 -q --set timing.sleeping_items=false");
  const CsvTable off = ParseCsv(Read(dir + "/off/trials.csv"), "trials.csv");
  ASSERT_EQ(off.rows.size(), 4u);
  for (const CsvRecord& row : off.rows) EXPECT_EQ(row.fields[ColumnIndex(off, "outcome")], "success") << row.fields[0];
}

// E2a's two wheeled robots on implicitfast with the box midphase (strategy C squeezes past
// along the walls): the same trials for any number of jobs, and the integrator is a --set away.
TEST(Runner, ImplicitFastTrialsAreTheSameForAnyNumberOfJobs) {
  const std::string sweep = test::SourceDir() + "/scenarios/e2a-corridor.yaml";
  const std::string dir = test::TempDir();
  SameForOneAndTwoJobs(dir, "run " + sweep + " --trials 2", 6);
  RunInto(dir + "/implicit", "run " + sweep + " --trials 2 --jobs 2 -q --set timing.integrator=implicit");
  EXPECT_EQ(DataRows(Read(dir + "/implicit/trials.csv")), 6u);
  EXPECT_NE(Read(dir + "/implicit/manifest.yaml").find("integrator: implicit}"), std::string::npos);
}

TEST(Runner, ShardsMergeIntoTheSingleRunsFiles) {
  const std::string dir = test::TempDir();
  RunInto(dir + "/all", "run " + kSweep + " --trials 2 -j2 -q");
  std::string shards;
  for (int i = 0; i < 3; ++i) {
    RunInto(dir + "/s" + std::to_string(i), "run " + kSweep + " --trials 2 -j1 -q --shard " + std::to_string(i) + "/3");
    shards += " " + dir + "/s" + std::to_string(i);
  }
  EXPECT_EQ(DataRows(Read(dir + "/s1/trials.csv")), 3u);  // indices 1, 4, 7
  const CliResult merged = Hrisim("merge" + shards + " --out " + dir + "/merged");
  ASSERT_EQ(merged.status, 0) << merged.output;
  EXPECT_EQ(Read(dir + "/merged/trials.csv"), Read(dir + "/all/trials.csv"));
  EXPECT_EQ(Read(dir + "/merged/summary.csv"), Read(dir + "/all/summary.csv"));

  // A missing shard, a shard twice, a run of another configuration: exit 2, nothing written.
  const CliResult missing = Hrisim("merge " + dir + "/s0 " + dir + "/s2 --out " + dir + "/bad");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("3 of 8 trials are missing (first: slow/0/1)"), std::string::npos) << missing.output;
  const CliResult twice = Hrisim("merge" + shards + " " + dir + "/s1 --out " + dir + "/bad");
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.output.find("is in both"), std::string::npos) << twice.output;
  RunInto(dir + "/other", "run " + kSweep + " --trials 1 -q --shard 0/3");
  const CliResult other = Hrisim("merge " + dir + "/other" + shards + " --out " + dir + "/bad");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.output.find("configuration hash"), std::string::npos) << other.output;
  EXPECT_FALSE(fs::exists(dir + "/bad"));
}

TEST(Runner, ResumeRunsOnlyTheMissingTrialsAndReproducesTheFile) {
  const std::string dir = test::TempDir();
  RunInto(dir + "/full", "run " + kSweep + " --trials 2 -j2 -q");
  const std::string full = Read(dir + "/full/trials.csv");
  fs::copy(dir + "/full", dir + "/part", fs::copy_options::recursive);
  // Keep the header and rows 1, 2 and 6 of 8.
  const CsvTable t = ParseCsv(full, "full");
  std::string kept = full.substr(0, full.find('\n') + 1);
  for (std::size_t i : {1, 2, 6}) kept += t.rows[i].text;
  std::ofstream(dir + "/part/trials.csv", std::ios::binary) << kept;

  RunInto(dir + "/part", "run " + kSweep + " --trials 2 -j2 -q --resume");
  EXPECT_EQ(Read(dir + "/part/trials.csv"), full);
  EXPECT_EQ(Read(dir + "/part/summary.csv"), Read(dir + "/full/summary.csv"));
  const std::string manifest = Read(dir + "/part/manifest.yaml");
  EXPECT_NE(manifest.find("trials_resumed: 3\n"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("trials_run: 5\n"), std::string::npos) << manifest;

  // Another configuration: refused, naming both hashes, and the directory is left alone.
  const CliResult changed =
      Hrisim("run " + kSweep + " --trials 2 -q --resume --set timing.timeout_s=5 --out " + dir + "/part");
  EXPECT_EQ(changed.status, 2);
  EXPECT_TRUE(std::regex_search(changed.output,
                                std::regex("configuration hash [0-9a-f]{16} of this run differs from [0-9a-f]{16}")))
      << changed.output;
  EXPECT_EQ(Read(dir + "/part/trials.csv"), full);
}

TEST(Runner, AnErroringTrialIsRecordedAndTheSweepGoesOn) {
  // Point 1's planner process crashes at its second control step: the trial ends in `error`.
  const std::string dir = test::TempDir();
  const std::string planner = test::SourceDir() + "/tests/planners/misbehaving.py";
  const std::string file = test::WriteFile(dir, "sweep.yaml",
                                           "world: " + test::SourceDir() +
                                               "/models/worlds/crossing_room.xml\n"
                                               "trials: 2\n"
                                               "sweep:\n"
                                               "  agents.robot.controller.command: [[python3, " +
                                               planner + ", good], [python3, " + planner +
                                               ", crash]]\n"
                                               "agents:\n"
                                               "  - {name: robot, kind: robot, start: robot_start, goal: robot_goal, "
                                               "controller: {type: external, command: [python3, " +
                                               planner + "]}}\n");
  RunInto(dir + "/out", "run " + file + " -q -j2", 1);
  const CsvTable t = ParseCsv(Read(dir + "/out/trials.csv"), "trials.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.header[3], "agents.robot.controller.command");
  EXPECT_EQ(t.rows[0].fields[5], "success");
  EXPECT_EQ(t.rows[1].fields[5], "success");
  for (std::size_t i : {2, 3}) {
    EXPECT_NE(t.rows[i].fields[3].find("crash"), std::string::npos) << t.rows[i].text;
    EXPECT_EQ(t.rows[i].fields[5], "error");
    EXPECT_NE(t.rows[i].fields.back().find("exited with status 3"), std::string::npos) << t.rows[i].text;
  }
  const std::string summary = Read(dir + "/out/summary.csv");
  EXPECT_NE(summary.find("crash]\",2,0,0,0,0,2,"), std::string::npos) << summary;
  EXPECT_NE(Read(dir + "/out/manifest.yaml").find("errors: 2\n"), std::string::npos);
}

// Starts hrisim without a shell so the test can signal and reap it.
pid_t Spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Waits until trials.csv in `dir` has at least `rows` rows (or the process ended).
void WaitForRows(const std::string& dir, std::size_t rows, pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    const std::string text = Read(dir + "/trials.csv");
    if (!text.empty() && DataRows(text) >= rows) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

TEST(Runner, AnInterruptedRunKeepsEveryWrittenTrialReadable) {
  const std::string dir = test::TempDir();
  const std::vector<std::string> run = {HRISIM_BINARY,        "run", kSweep, "--trials", "15", "--set",
                                        "timing.timeout_s=4", "-j2", "-q"};
  auto with_out = [&](const std::string& out) {
    std::vector<std::string> a = run;
    a.insert(a.end(), {"--out", out});
    return a;
  };

  // SIGKILL: whatever was last written is a header and complete rows.
  const pid_t killed = Spawn(with_out(dir + "/killed"));
  WaitForRows(dir + "/killed", 2, killed);
  kill(killed, SIGKILL);
  waitpid(killed, nullptr, 0);
  const CsvTable t = ParseCsv(Read(dir + "/killed/trials.csv"), "trials.csv");  // strict: throws on a torn row
  EXPECT_GE(t.rows.size(), 2u);
  EXPECT_EQ(t.header.front(), "trial_id");

  // SIGINT: every finished trial is written, exit 130, and --resume completes the run.
  const pid_t interrupted = Spawn(with_out(dir + "/int"));
  WaitForRows(dir + "/int", 2, interrupted);
  kill(interrupted, SIGINT);
  int status = 0;
  waitpid(interrupted, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const std::size_t rows = DataRows(Read(dir + "/int/trials.csv"));
  if (rows < 60) {
    EXPECT_EQ(WEXITSTATUS(status), 130);
    EXPECT_NE(Read(dir + "/int/manifest.yaml").find("complete: false"), std::string::npos);
  }
  std::vector<std::string> resume = with_out(dir + "/int");
  std::string args;
  for (std::size_t i = 1; i < resume.size(); ++i) args += " " + resume[i];
  ASSERT_EQ(Hrisim(args.substr(1) + " --resume").status, 0);
  RunInto(dir + "/whole", "run " + kSweep + " --trials 15 --set timing.timeout_s=4 -j2 -q");
  EXPECT_EQ(Read(dir + "/int/trials.csv"), Read(dir + "/whole/trials.csv"));
}

TEST(Runner, WritesTimeSeriesAndRendersOnRequestWithoutChangingTrialsCsv) {
  const std::string dir = test::TempDir();
  RunInto(dir + "/plain", "run " + kCrossing + " --trials 2 -q");
  RunInto(dir + "/extra", "run " + kCrossing + " --trials 2 -q -j2 --timeseries --render");
  EXPECT_EQ(Read(dir + "/plain/trials.csv"), Read(dir + "/extra/trials.csv"));
  const std::string ts = Read(dir + "/extra/timeseries/default_0_1.csv");
  EXPECT_EQ(ts.substr(0, ts.find('\n')),
            "t_s,robot.x_m,robot.y_m,robot.yaw_rad,robot.speed_mps,robot.plan_id,robot.state,robot.phase,robot.plan,"
            "interferer.x_m,interferer.y_m,interferer.yaw_rad,interferer.speed_mps,interferer.plan_id,interferer.state,"
            "interferer.phase,interferer.plan");
  EXPECT_TRUE(fs::exists(dir + "/extra/index.html"));  // --timeseries writes the results browser
  EXPECT_FALSE(fs::exists(dir + "/plain/index.html"));
  EXPECT_GT(DataRows(ts), 150u);  // 18.5 s at 0.1 s
  std::vector<unsigned char> rgb;
  unsigned w = 0, h = 0;
  ASSERT_EQ(lodepng::decode(rgb, w, h, dir + "/extra/renders/default_0_0.png", LCT_RGB, 8), 0u);
  EXPECT_EQ(w, 640u);
  EXPECT_EQ(h, 480u);
  EXPECT_TRUE(fs::exists(dir + "/extra/renders/default_0_1.png"));
}

TEST(Runner, BadInputExitsWith2AndWritesNothing) {
  const std::string dir = test::TempDir();
  for (const char* args :
       {"--shard 4/4", "--shard 1-4", "--jobs 0", "--trials 0", "--set agents.robt.goal=robot_start", "--resume"}) {
    const CliResult r = Hrisim("run " + kSweep + " " + args + " --out " + dir + "/out");
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir + "/out")) << args;
  }
  const CliResult r = Hrisim("run " + kSweep + " --set agents.robt.goal=robot_start --out " + dir + "/out");
  EXPECT_NE(r.output.find("--set 'agents.robt.goal': no element named 'robt' in 'agents'"), std::string::npos)
      << r.output;
}

TEST(Validate, ChecksEveryConfigurationWithTheRunsMessages) {
  const CliResult ok = Hrisim("validate " + kSweep);
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("4 configurations × 3 trials = 12 trials"), std::string::npos) << ok.output;
  EXPECT_NE(ok.output.find("fast/1  agents.interferer.behaviour.steps.0.speed_mps=0.5"), std::string::npos)
      << ok.output;
  const CliResult bad = Hrisim("validate " + kSweep + " --set timing.timeout_s=-2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("timeout_s must be positive"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("[variant 'slow'; sweep point 0"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace hrisim
