// Planners from outside hrisim (docs/external-planners.md): the `external` controller driving a
// real Python process over the JSON-lines protocol, and the `plugin` controller loading the C
// example plugin that CMake builds with the tests. Every failure of a planner ends its trial as
// `error` with the trial, the step and what was wrong, the sweep goes on, no process is left.
#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "agents/robot_controllers/foreign_controller.h"
#include "batch/runner.h"
#include "batch/sweep.h"
#include "common/io.h"
#include "results/csv_table.h"
#include "results/timeseries.h"
#include "fixture.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

using test::SourceDir;

std::string Example() { return SourceDir() + "/examples/planners/straight_to_goal.py"; }
std::string Misbehaving() { return SourceDir() + "/tests/planners/misbehaving.py"; }

// E1's crossing (scenarios/e1-crossing.yaml) at a faster robot, with `controller` for the robot.
std::string CrossingYaml(const std::string& controller, const std::string& extra = "") {
  return R"(name: external-crossing
world: $WORLDS/crossing_room.xml
seed: 7
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 30}
agents:
  - name: robot
    kind: robot
    model: b21
    start: robot_start
    goal: robot_goal
    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5}
    controller: )" +
         controller + R"(
  - name: interferer
    kind: human
    start: human_start
    behaviour: {type: script, start_jitter_s: 1.0, steps: [{move_to: human_goal, speed_mps: 0.4}]}
)" + extra;
}

std::string ExternalController(const std::string& script, const std::string& args = "", const std::string& more = "") {
  return "{type: external, command: [python3, " + script + (args.empty() ? "" : ", " + args) + "]" + more + "}";
}

// Children of this process that are zombies (exited, not reaped).
int ZombieChildren() {
  int zombies = 0;
  DIR* proc = opendir("/proc");
  if (!proc) return 0;
  while (dirent* e = readdir(proc)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::ifstream stat(std::string("/proc/") + e->d_name + "/stat");
    std::string line;
    std::getline(stat, line);
    const std::size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    int ppid = 0;
    rest >> state >> ppid;
    if (ppid == ::getpid() && state == 'Z') ++zombies;
  }
  closedir(proc);
  return zombies;
}

const AgentResult& Robot(const TrialResult& r) { return r.agents.at(0); }

double Metric(const AgentResult& a, const std::string& name) {
  for (const auto& [k, v] : a.extra)
    if (k == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return std::nan("");
}

TEST(ExternalPlanner, ThePythonExampleDrivesAnE1TrialToTheGoal) {
  const Scenario s = test::ScenarioFromYaml(CrossingYaml(ExternalController(Example())));
  const TrialResult r = RunTrial(s, 7);
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  EXPECT_EQ(Robot(r).outcome, AgentOutcome::kReached);
  // Every control step until the goal went through the process: 3.5 m at ≤ 0.5 m/s at 20 Hz.
  EXPECT_GT(Metric(Robot(r), "planner_steps"), 140);
  EXPECT_EQ(Metric(Robot(r), "velocity_replies"), Metric(Robot(r), "planner_steps"));
  // It slowed down for the interferer crossing in front: slower than at full speed all the way.
  EXPECT_GT(Robot(r).time_to_goal_s, 3.5 / 0.5 + 0.5);
  EXPECT_EQ(ZombieChildren(), 0);
}

// The C example is the Python example's twin (same rule, same defaults), and both see the same
// numbers (JSON doubles round-trip exactly): the trials are identical to the bit.
TEST(PluginPlanner, TheCExampleBuiltByCMakeDrivesTheSameTrialAsThePythonExample) {
  const Scenario c =
      test::ScenarioFromYaml(CrossingYaml(std::string("{type: plugin, library: ") + HRISIM_EXAMPLE_PLUGIN + "}"));
  const Scenario py = test::ScenarioFromYaml(CrossingYaml(ExternalController(Example())));
  const TrialResult rc = RunTrial(c, 7), rp = RunTrial(py, 7);
  EXPECT_EQ(rc.outcome, TrialOutcome::kSuccess) << rc.message;
  EXPECT_EQ(rc.steps, rp.steps);
  EXPECT_EQ(Robot(rc).time_to_goal_s, Robot(rp).time_to_goal_s);
  EXPECT_EQ(Robot(rc).path_length_m, Robot(rp).path_length_m);
  EXPECT_EQ(Robot(rc).min_distance_m[1], Robot(rp).min_distance_m[1]);
}

// With slowing down switched off (ahead_rad < 0: nobody is ahead) the Python example is the
// built-in go_to_goal, over the protocol: the same trial to the bit.
TEST(ExternalPlanner, ThePythonExampleWithoutSlowingDownIsGoToGoal) {
  const Scenario py =
      test::ScenarioFromYaml(CrossingYaml(ExternalController(Example(), "", ", config: {ahead_rad: -1}")));
  const Scenario built_in = test::ScenarioFromYaml(CrossingYaml("{type: go_to_goal}"));
  const TrialResult rp = RunTrial(py, 7), rb = RunTrial(built_in, 7);
  EXPECT_EQ(rp.outcome, TrialOutcome::kSuccess) << rp.message;
  EXPECT_EQ(rp.steps, rb.steps);
  EXPECT_EQ(Robot(rp).time_to_goal_s, Robot(rb).time_to_goal_s);
  EXPECT_EQ(Robot(rp).path_length_m, Robot(rb).path_length_m);
  EXPECT_EQ(Robot(rp).motion.total_rotation_rad, Robot(rb).motion.total_rotation_rad);
}

// The intent channel (docs/external-planners.md#intent): the Python example and its C twin
// declare the same intent (their straight line, each person's constant-velocity track, why),
// the time series keeps it where it changed, and it never drives: the trial is the one without.
TEST(ExternalPlanner, AnIntentIsKeptInTheTimeSeriesAndNeverDrives) {
  TrialOptions record;
  record.record_trajectory = true;
  const Scenario plain = test::ScenarioFromYaml(CrossingYaml(ExternalController(Example())));
  const Scenario py =
      test::ScenarioFromYaml(CrossingYaml(ExternalController(Example(), "", ", config: {intent: true}")));
  const Scenario c = test::ScenarioFromYaml(
      CrossingYaml(std::string("{type: plugin, library: ") + HRISIM_EXAMPLE_PLUGIN + ", config: {intent: true}}"));
  const TrialResult r0 = RunTrial(plain, 7, record), rp = RunTrial(py, 7, record), rc = RunTrial(c, 7, record);
  ASSERT_EQ(rp.outcome, TrialOutcome::kSuccess) << rp.message;
  ASSERT_EQ(rc.outcome, TrialOutcome::kSuccess) << rc.message;
  EXPECT_EQ(rp.steps, r0.steps);
  EXPECT_EQ(Robot(rp).time_to_goal_s, Robot(r0).time_to_goal_s);
  EXPECT_EQ(Robot(rp).path_length_m, Robot(r0).path_length_m);

  const std::string csv_py = FormatTimeseriesCsv(py, rp);
  EXPECT_EQ(csv_py, FormatTimeseriesCsv(c, rc));  // the twins' intents, to the centimetre
  const CsvTable t = ParseCsv(csv_py, "timeseries.csv");
  const int path = ColumnIndex(t, "robot.intent_path"), tracks = ColumnIndex(t, "robot.intent_predictions"),
            text = ColumnIndex(t, "robot.intent_text");
  ASSERT_GE(path, 0);
  ASSERT_GE(tracks, 0);
  ASSERT_GE(text, 0);
  EXPECT_EQ(ColumnIndex(t, "interferer.intent_path"), -1);  // only who declares one has the columns
  EXPECT_EQ(ColumnIndex(ParseCsv(FormatTimeseriesCsv(plain, r0), "plain.csv"), "robot.intent_path"), -1);
  int changed = 0, slowing = 0;
  for (const CsvRecord& row : t.rows) {
    if (row.fields[text].empty()) {  // unchanged: all three cells empty
      EXPECT_TRUE(row.fields[path].empty() && row.fields[tracks].empty());
      continue;
    }
    ++changed;
    if (row.fields[text] == "slowing for interferer") ++slowing;
    // The straight line from where it is to the goal: two points; one person: one track of
    // four points (now, 1, 2 and 3 s ahead).
    std::istringstream p(row.fields[path]), q(row.fields[tracks]);
    EXPECT_EQ(std::distance(std::istream_iterator<double>(p), std::istream_iterator<double>()), 4) << row.text;
    EXPECT_EQ(std::distance(std::istream_iterator<double>(q), std::istream_iterator<double>()), 8) << row.text;
  }
  EXPECT_GT(changed, 10);                               // it changes as the robot moves
  EXPECT_GT(slowing, 0);                                // and says why it slows down
  EXPECT_LT(changed, static_cast<int>(t.rows.size()));  // not after it reached its goal
}

// Bad intents end the trial as an error naming what was wrong; a long or raw text is cleaned.
TEST(ExternalPlanner, AnIntentsPointsAreCheckedAndItsTextCleaned) {
  auto reply = [](const std::string& intent) {
    ForeignReply r = ParseStepReplyLine(R"({"type":"command","v_mps":0,"omega_radps":0,"intent":)" + intent + "}");
    CheckForeignReply(&r, Vec2(0, 0));
    return r;
  };
  EXPECT_FALSE(reply("null").has_intent);  // null: the last intent stays
  EXPECT_TRUE(reply("{}").has_intent);     // {}: clears it
  EXPECT_EQ(reply(R"({"path":[[1,2],[3,4]]})").intent.path_m.size(), 2u);
  EXPECT_EQ(reply(R"({"predictions":[[[1,2]],[[3,4],[5,6]]]})").intent.predictions_m.at(1).size(), 2u);
  auto fails = [&](const std::string& intent, const std::string& says) {
    try {
      reply(intent);
      ADD_FAILURE() << intent << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  fails("[1]", "'intent' must be an object");
  fails(R"({"path":[[1]]})", "must be [x, y]");
  fails(R"({"predictions":[[1,2]]})", "must be [x, y]");
  fails(R"({"path":[[1e300,0]]})", "more than 10000 m from the robot");
  fails(R"({"text":5})", "'intent.text' must be a string");
  std::string many = R"({"path":[)";
  for (std::size_t k = 0; k <= kMaxIntentPoints; ++k) many += std::string(k ? "," : "") + "[0,0]";
  fails(many + "]}", "at most 10000");
  // One line of valid UTF-8, at most 200 bytes, cut at a character: 150 'é' are 300 bytes.
  std::string accents;
  for (int k = 0; k < 150; ++k) accents += "\u00e9";
  const std::string text = reply(R"({"text":"a\nb\u001b[31m)" + accents + R"("})").intent.text;
  EXPECT_EQ(text.substr(0, 8), "a b [31m");
  EXPECT_EQ(text.size(), kMaxIntentTextBytes);  // 8 bytes, then 96 whole 2-byte characters
}

// ABI version 2 added the intent fields at the end of hrisim_command: a plugin built for
// version 1 still loads and drives, and what it leaves in has_intent is not read; a version
// hrisim does not know is refused at load, naming the versions it loads.
TEST(PluginPlanner, AVersion1PluginStillLoadsAndAnUnknownVersionIsRefused) {
  TrialOptions record;
  record.record_trajectory = true;
  const Scenario v1 =
      test::ScenarioFromYaml(CrossingYaml(std::string("{type: plugin, library: ") + HRISIM_ABI1_PLUGIN + "}"));
  const TrialResult r = RunTrial(v1, 7, record);
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  EXPECT_EQ(FormatTimeseriesCsv(v1, r).find("intent"), std::string::npos);
  const std::string refused = test::ConfigErrorOf(
      [] { test::ScenarioFromYaml(CrossingYaml(std::string("{type: plugin, library: ") + HRISIM_ABI3_PLUGIN + "}")); });
  EXPECT_NE(refused.find("built for ABI version 3, hrisim loads versions 1 to 2"), std::string::npos) << refused;
}

TEST(ExternalPlanner, APathReplyIsFollowedByHrisimsLocalPlanner) {
  const Scenario s = test::ScenarioFromYaml(CrossingYaml(ExternalController(Misbehaving(), "path, 0")));
  const TrialResult r = RunTrial(s, 7);
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  EXPECT_EQ(Metric(Robot(r), "path_changes"), 1);  // the same straight path every step: adopted once
  EXPECT_EQ(Metric(Robot(r), "velocity_replies"), 0);
  ASSERT_EQ(r.final_plans[0].size(), 2u);
}

struct FailureCase {
  std::string mode;
  std::string args;       // the controller's extra keys
  std::string expect;     // in the message
  std::string expect_at;  // where: "control step 2", "at the trial's start", ...
};

class ExternalFailure : public ::testing::TestWithParam<FailureCase> {};

TEST_P(ExternalFailure, EndsTheTrialAsErrorNamingTheTrialTheStepAndTheCause) {
  const FailureCase& f = GetParam();
  const Scenario s = test::ScenarioFromYaml(CrossingYaml(ExternalController(Misbehaving(), f.mode, f.args)));
  const TrialResult r = RunTrial(s, 7);
  EXPECT_EQ(r.outcome, TrialOutcome::kError);
  EXPECT_NE(r.message.find("trial external-crossing seed 7, step "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("agent robot"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(f.expect_at), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(f.expect), std::string::npos) << r.message;
  EXPECT_EQ(ZombieChildren(), 0);
  // The next trial starts a fresh process and fails the same way (the first one is gone).
  EXPECT_EQ(RunTrial(s, 7).message, r.message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ExternalFailure,
    ::testing::Values(
        FailureCase{"malformed", "", "is not JSON", "control step 2"},
        FailureCase{"missing", "", "missing 'omega_radps'", "control step 2"},
        FailureCase{"nan", "", "NaN and Infinity are not JSON numbers", "control step 2"},
        FailureCase{"inf", "", "holds a number that is not a finite double", "control step 2"},
        FailureCase{"wrong_type", "", "'v_mps' must be a number, got \"fast\"", "control step 2"},
        FailureCase{"version", "", "the planner speaks protocol version 2, hrisim speaks version 1",
                    "at the trial's start"},
        FailureCase{"slow", ", step_timeout_s: 0.2", "no answer to step 2 within step_timeout_s = 0.2 s",
                    "control step 2"},
        FailureCase{"silent", ", start_timeout_s: 0.3", "no answer to the hello within start_timeout_s = 0.3 s",
                    "at the trial's start"},
        FailureCase{"crash", "",
                    "exited with status 3; its stderr ends: planner exploded: division by zero in the policy",
                    "control step 2"},
        FailureCase{"exit_at_reset", "", "its stderr ends: cannot load my policy weights", "at the trial's start"},
        FailureCase{"error", "", "the planner reported an error in answer to step 2: my policy has no answer here",
                    "control step 2"}),
    [](const ::testing::TestParamInfo<FailureCase>& info) { return info.param.mode; });

TEST(ExternalPlanner, AProcessThatNeverStartsIsTheTrialsError) {
  const Scenario s = test::ScenarioFromYaml(CrossingYaml("{type: external, command: [/nonexistent/planner, --fast]}"));
  const TrialResult r = RunTrial(s, 7);
  EXPECT_EQ(r.outcome, TrialOutcome::kError);
  EXPECT_NE(r.message.find("trial external-crossing seed 7, step 0"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("cannot start '/nonexistent/planner'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("No such file or directory"), std::string::npos) << r.message;
  // A script the interpreter cannot open: it starts, then ends before the hello.
  const Scenario missing = test::ScenarioFromYaml(CrossingYaml(ExternalController("no_such_planner.py")));
  const TrialResult m = RunTrial(missing, 7);
  EXPECT_EQ(m.outcome, TrialOutcome::kError);
  EXPECT_NE(m.message.find("exited with status 2"), std::string::npos) << m.message;
  EXPECT_NE(m.message.find("no_such_planner.py"), std::string::npos) << m.message;
  EXPECT_EQ(ZombieChildren(), 0);
}

TEST(ExternalPlanner, AChattyStderrDoesNotBlockThePlanner) {
  // 10 kB of stderr per step fills a pipe in seven steps unless hrisim keeps draining it.
  const Scenario s = test::ScenarioFromYaml(CrossingYaml(ExternalController(Misbehaving(), "log")));
  const TrialResult r = RunTrial(s, 7);
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
}

TEST(ExternalPlanner, BadParametersAreRefusedAtLoadWithTheirPlace) {
  auto load = [](const std::string& controller) {
    return test::ConfigErrorOf([&] { test::ScenarioFromYaml(CrossingYaml(controller)); });
  };
  EXPECT_NE(load("{type: external}").find("command"), std::string::npos);
  EXPECT_NE(load("{type: external, command: []}").find("non-empty list"), std::string::npos);
  EXPECT_NE(load("{type: external, command: [python3], step_timeout_s: 0}").find("positive"), std::string::npos);
  EXPECT_NE(load("{type: external, command: [python3], config: [1, 2]}").find("config must be a map"),
            std::string::npos);
  EXPECT_NE(load("{type: external, command: [python3], speed: 1}").find("speed"), std::string::npos);
  EXPECT_NE(load("{type: plugin, library: /nonexistent/libx.so}").find("not found"), std::string::npos);
  EXPECT_NE(load("{type: plugin}").find("library"), std::string::npos);
  const std::string not_a_plugin = load("{type: plugin, library: /lib/x86_64-linux-gnu/libm.so.6}");
  EXPECT_NE(not_a_plugin.find("does not export hrisim_planner_get_api"), std::string::npos) << not_a_plugin;
  EXPECT_NE(not_a_plugin.find("scenario.yaml:"), std::string::npos) << not_a_plugin;
}

// A sweep in which some variants' planners fail: those trials are errors, the others run, and
// once the workers are gone no planner process is left.
std::string SweepYaml(const std::string& extra) {
  return CrossingYaml(ExternalController(Example(), "", ", perception_noise_m: 0.02"), extra);
}

std::string RunToDir(const std::string& yaml, int jobs) {
  const std::string dir = test::TempDir();
  std::string text = yaml;
  const std::string token = "$WORLDS";
  for (std::size_t p = text.find(token); p != std::string::npos; p = text.find(token))
    text.replace(p, token.size(), SourceDir() + "/models/worlds");
  const std::string file = test::WriteFile(dir, "sweep.yaml", text);
  RunnerOptions o;
  o.out_dir = dir + "/out";
  o.jobs = jobs;
  o.progress = false;
  RunSweep(LoadSweep(file), o);
  return ReadFile(o.out_dir + "/trials.csv", "trials.csv");
}

TEST(ExternalPlanner, TheSameTrialsForOneAndTwoWorkers) {
  // Perception noise and the interferer's start jitter make every trial different; one process
  // per worker, reset per trial, so who ran which trial does not show in the results.
  const std::string yaml = SweepYaml("trials: 6\n");
  const std::string one = RunToDir(yaml, 1);
  const std::string two = RunToDir(yaml, 2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 7);
  EXPECT_EQ(one.find(",error,"), std::string::npos) << one;
  EXPECT_EQ(ZombieChildren(), 0);
}

TEST(ExternalPlanner, FailingTrialsAreErrorsAndTheSweepGoesOn) {
  const std::string yaml = SweepYaml(R"(trials: 2
variants:
  good: {}
  crash: {agents.robot.controller.command: [python3, )" +
                                     Misbehaving() + R"(, crash]}
  malformed: {agents.robot.controller.command: [python3, )" +
                                     Misbehaving() + R"(, malformed]}
)");
  const std::string csv = RunToDir(yaml, 2);
  const CsvTable table = ParseCsv(csv, "trials.csv");
  ASSERT_EQ(table.rows.size(), 6u);
  const std::size_t outcome = std::find(table.header.begin(), table.header.end(), "outcome") - table.header.begin();
  const std::size_t message = std::find(table.header.begin(), table.header.end(), "message") - table.header.begin();
  for (const CsvRecord& row : table.rows) {
    const std::string& id = row.fields[0];
    if (id.rfind("good/", 0) == 0) {
      EXPECT_EQ(row.fields[outcome], "success") << id;
    } else {
      EXPECT_EQ(row.fields[outcome], "error") << id;
      EXPECT_NE(row.fields[message].find("control step 2"), std::string::npos) << row.fields[message];
    }
  }
  EXPECT_EQ(ZombieChildren(), 0);
}

// scenarios/compare-your-planner.yaml, one trial per variant: hanp (Static, ContextCost), the
// Python example and the C plugin in one trials.csv, each row with its controller's columns.
TEST(ExternalPlanner, TheComparisonScenarioRunsEveryVariantInOneSweep) {
  // A copy elsewhere, its relative paths made absolute, loading the plugin the tests built.
  std::string text = ReadFile(SourceDir() + "/scenarios/compare-your-planner.yaml", "scenario");
  const std::string library = "../build/examples/planners/libstraight_to_goal.so";
  ASSERT_NE(text.find(library), std::string::npos);
  text.replace(text.find(library), library.size(), HRISIM_EXAMPLE_PLUGIN);
  for (std::size_t p = text.find(" ../"); p != std::string::npos; p = text.find(" ../"))
    text.replace(p + 1, 3, SourceDir() + "/");
  SweepOverrides o;
  o.trials = 1;
  const Sweep sweep = LoadSweep(test::WriteFile(test::TempDir(), "compare.yaml", text), o);
  RunnerOptions r;
  r.out_dir = test::TempDir() + "/out";
  r.jobs = 2;
  r.progress = false;
  RunSweep(sweep, r);
  const CsvTable t = ParseCsv(ReadFile(r.out_dir + "/trials.csv", "trials.csv"), "trials.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  const int outcome = ColumnIndex(t, "outcome"), variant = ColumnIndex(t, "variant");
  const int plans = ColumnIndex(t, "robot.plans"), steps = ColumnIndex(t, "robot.planner_steps");
  const int time = ColumnIndex(t, "robot.time_to_goal_s");
  ASSERT_GE(plans, 0);
  ASSERT_GE(steps, 0);
  std::map<std::string, const CsvRecord*> by_variant;
  for (const CsvRecord& row : t.rows) {
    by_variant[row.fields[variant]] = &row;
    EXPECT_EQ(row.fields[outcome], "success") << row.text;
    const bool hanp = row.fields[variant] == "static" || row.fields[variant] == "context";
    EXPECT_EQ(row.fields[plans].empty(), !hanp) << row.text;
    EXPECT_EQ(row.fields[steps].empty(), hanp) << row.text;
  }
  ASSERT_EQ(by_variant.size(), 4u);
  for (const auto& [name, row] : by_variant) EXPECT_FALSE(row->fields[time].empty()) << name;
}

// Every message of a trial, both ways, recorded by a relay between hrisim and the example, is
// valid against docs/protocol/hrisim-planner-v1.schema.json (python3-jsonschema), and the
// validator refuses broken copies of them.
TEST(ExternalPlanner, EveryMessageOfATrialIsValidAgainstTheSchema) {
  const std::string dir = test::TempDir();
  const std::string log = dir + "/messages.jsonl";
  const std::string relay = "python3, " + SourceDir() + "/tests/planners/relay.py, " + log + ", python3, ";
  // Two seconds of each (a timeout ends them): the messages, not the trials, are under test.
  auto short_trial = [](std::string yaml) {
    yaml.replace(yaml.find("timeout_s: 30"), 13, "timeout_s: 2");
    return test::ScenarioFromYaml(yaml);
  };
  const TrialResult r = RunTrial(short_trial(CrossingYaml("{type: external, command: [" + relay + Example() +
                                                          "], config: {slow_gap_m: 1.2, intent: true}}")),
                                 7);
  ASSERT_EQ(r.outcome, TrialOutcome::kTimeout) << r.message;
  const TrialResult path =
      RunTrial(short_trial(CrossingYaml("{type: external, command: [" + relay + Misbehaving() + ", path, 0]}")), 7);
  ASSERT_EQ(path.outcome, TrialOutcome::kTimeout) << path.message;
  // Debian's interpreter, which has python3-jsonschema (scripts/install-deps.sh).
  const std::string cmd = "/usr/bin/python3 " + SourceDir() + "/tests/planners/validate_protocol.py " + SourceDir() +
                          "/docs/protocol/hrisim-planner-v1.schema.json " + log + " > " + dir + "/out.txt 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string out = ReadFile(dir + "/out.txt", "validator output");
  EXPECT_EQ(rc, 0) << out;
  // Each kind of message was seen and validated.
  for (const char* kind : {"to_planner hello", "to_planner reset", "to_planner step", "to_planner end",
                           "from_planner hello", "from_planner ready", "from_planner command", "from_planner path"})
    EXPECT_NE(out.find(kind), std::string::npos) << kind << "\n" << out;
  EXPECT_NE(ReadFile(log, "messages").find("\"intent\": {\"path\""),
            std::string::npos);  // the example's intents, validated
}

}  // namespace
}  // namespace hrisim
