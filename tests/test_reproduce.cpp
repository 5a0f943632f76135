// hrisim reproduce and its report: the README's "Add a cost model" walkthrough step by step
// (a model registered, used from a scenario variant, run in a sweep and compared with check),
// a tiny end-to-end `reproduce --ci`, and the report script on synthetic results with columns
// missing, and its statistics against SciPy's where SciPy is installed.
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "analysis/check.h"
#include "results/csv_table.h"
#include "analysis/reproduce.h"
#include "batch/runner.h"
#include "batch/sweep.h"
#include "fixture.h"
#include "plugins/plugins.h"
#include "planning/cost_models/cost_model.h"
#include "planning/cost_models/registry.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int Shell(const std::string& command, std::string* output) {
  const std::string log = test::TempDir() + "/out.txt";
  const int st = std::system((command + " >" + log + " 2>&1").c_str());
  *output = Read(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Table rows of a report that say "holds" without the tolerance it held within (the report's
// rule: "holds" only through magnitude or rate_magnitude, which state it next to the verdict).
std::string BareHolds(const std::string& report) {
  std::string bad;
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("|", 0) != 0) continue;
    for (std::size_t p = line.find("holds"); p != std::string::npos; p = line.find("holds", p + 1)) {
      const std::string after = line.substr(p + 5, 16);
      if (after.rfind(" (tolerance", 0) != 0 && after.rfind(" (95 % interval", 0) != 0) bad += line + "\n";
    }
  }
  return bad;
}

bool PythonHas(const std::string& modules) {
  std::string out;
  return Shell("/usr/bin/python3 -c 'import " + modules + "'", &out) == 0;
}

// ---- README "Add a cost model", step 1: the model is tests/plugins/wide_berth.cpp (a safety
// bubble with its own width_m parameter).

// E1's crossing, short: the robot against the interferer, the thesis' Static and the new model.
constexpr const char* kCrossing = R"(
name: e1-crossing
world: $WORLDS/crossing_room.xml
seed: 1
trials: 2
timing: {timeout_s: 60, deadlock_window_s: 30}
agents:
  - name: robot
    kind: robot
    start: robot_start
    goal: robot_goal
    limits: {max_speed_mps: 0.2, max_accel_mps2: 0.5}
    controller: {type: hanp, cost_model: static, cell_size_m: 0.15, replan_rate_hz: 1, latency_s: 0.3,
                 velocity_mode: {type: projection, horizon_s: 5}}
  - name: interferer
    kind: human
    start: human_start
    behaviour: {type: script, start_jitter_s: 1.0, steps: [{move_to: human_goal, speed_mps: 0.2}]}
variants:
  static: {agents.robot.controller.cost_model: static}
  wide_berth: {agents.robot.controller.cost_model: wide_berth}   # step 3: a variant using it
)";

TEST(AddCostModel, RegisteredModelRunsInASweepAndIsCompared) {
  // Step 2: register it (a program linking hrisim_core; in-tree models add a line to the table
  // in src/planning/cost_models/cost_model.cpp instead): tests/plugins/register.cpp.
  test::RegisterTestPlugins();
  const std::vector<std::string> names = CostModels().Names();
  EXPECT_NE(std::find(names.begin(), names.end(), "wide_berth"), names.end());
  EXPECT_EQ(MakeCostModel("wide_berth")->name(), "wide_berth");
  try {
    CostModels().Add(test::WideBerthCostModel());
    ADD_FAILURE() << "registering a taken name must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "cost model 'wide_berth' is already registered");
  }
  try {
    MakeCostModel("wide_bert");
    ADD_FAILURE() << "an unknown name must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: none, static, optimistic, optimistic_predictive, context"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("wide_berth"), std::string::npos) << e.what();
  }

  // Step 4: run the sweep into DIR/<scenario>/ as `hrisim reproduce` and `hrisim run` do.
  std::string yaml = kCrossing;
  const std::string token = "$WORLDS";
  for (std::size_t p = yaml.find(token); p != std::string::npos; p = yaml.find(token))
    yaml.replace(p, token.size(), test::SourceDir() + "/models/worlds");
  const std::string dir = test::TempDir();
  const std::string file = test::WriteFile(dir, "e1-crossing.yaml", yaml);
  const Sweep sweep = LoadSweep(file);
  ASSERT_EQ(sweep.configurations.size(), 2u);
  RunnerOptions ro;
  ro.out_dir = dir + "/results/e1-crossing";
  ro.jobs = 2;
  ro.progress = false;
  const RunnerReport r = RunSweep(sweep, ro);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.errors, 0u);
  const CsvTable t = ParseCsv(Read(ro.out_dir + "/trials.csv"), "trials.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  const int outcome = ColumnIndex(t, "outcome");
  for (const CsvRecord& row : t.rows) EXPECT_EQ(row.fields[outcome], "success") << row.text;

  // Step 5: compare it with a baseline, as in CI.
  const Baseline b = ParseBaseline(ParseYamlString(R"(scenarios:
  e1-crossing:
    - {rate: wide_berth.outcome = success, at_least: 1}
    - {order: wide_berth.robot.min_distance_interferer_m > static.robot.min_distance_interferer_m}
)",
                                                   "baseline.yaml"));
  const auto results = EvaluateBaseline(b, dir + "/results");
  for (const CheckResult& c : results) EXPECT_TRUE(c.pass) << c.check->Text() << ": " << c.measured;

  // ... and in the report, next to the thesis' model.
  if (!PythonHas("matplotlib, numpy")) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib or numpy";
  std::string log;
  ASSERT_EQ(Shell("/usr/bin/python3 " + test::SourceDir() + "/scripts/plots/report.py " + dir + "/results", &log), 0)
      << log;
  const std::string report = Read(dir + "/results/REPORT.md");
  EXPECT_NE(report.find("| metric | static | wide_berth |"), std::string::npos) << report;
  EXPECT_NE(report.find("| min distance to interferer [m] | F(1, 2) = "), std::string::npos) << report;
  EXPECT_NE(report.find("static vs wide_berth"), std::string::npos) << report;
  EXPECT_NE(report.find("![fig3_23_crossing.png](plots/fig3_23_crossing.png)"), std::string::npos) << report;
}

TEST(Reproduce, AMalformedExperimentTableNamesItsPlace) {
  const std::string dir = test::TempDir();
  test::WriteFile(dir, "experiments.yaml",
                  "experiments:\n  - {id: e1-crossing, title: E1, thesis: x, trials: {full: 100, quick: 0, ci: 1}}\n");
  const std::string msg = test::ConfigErrorOf([&] { LoadExperiments(ExperimentsFile(dir)); });
  EXPECT_NE(msg.find("experiments.yaml:2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("trials must be >= 1"), std::string::npos) << msg;
}

TEST(Reproduce, UnknownExperimentIsABadOption) {
  ReproduceOptions o;
  o.scenarios_dir = test::SourceDir() + "/scenarios";
  o.only = {"e9-nothing"};
  EXPECT_EQ(test::ConfigErrorOf([&] { RunReproduction(o); }),
            "--only: unknown experiment 'e9-nothing'; known: e1-crossing, e2a-corridor, e2b-curved-room, "
            "e3-kitchen, e4-opportunism, e5-lab-crossing, encounter-suite-corridor, encounter-suite-crossings, "
            "encounter-suite-two-people, encounter-suite-group, encounter-suite-people");
}

TEST(Reproduce, ModesKeepTheThesisCountsForFull) {
  const std::vector<ExperimentPlan> plans = LoadExperiments(ExperimentsFile(test::SourceDir() + "/scenarios"));
  ASSERT_EQ(plans.size(), 11u);  // E1–E5, then the encounter suite's five
  EXPECT_EQ(plans[0].title, "E1 crossing");
  for (const ExperimentPlan& p : plans) {
    EXPECT_LE(p.ci.trials, p.quick.trials) << p.id;
    EXPECT_LE(p.quick.trials, p.full.trials) << p.id;
  }
  EXPECT_EQ(plans[0].full.trials, 100);  // E1: 100 per cost model
  EXPECT_EQ(plans[2].full.trials, 300);  // E2b: 300 per strategy
  EXPECT_EQ(plans[4].full.trials, 50);   // E4: 50 per cell
  EXPECT_EQ(plans[5].full.trials, 80);   // E5: ≥ 80 per model
  // Fig 3.18 is the Static robot's sequence of plans in E1 (§3.3.1), and only E1's.
  ASSERT_TRUE(plans[0].plan_sequence.has_value());
  EXPECT_EQ(plans[0].plan_sequence->variant, "static");
  EXPECT_EQ(plans[0].plan_sequence->agent, "robot");
  for (std::size_t i = 1; i < plans.size(); ++i) EXPECT_FALSE(plans[i].plan_sequence.has_value()) << plans[i].id;
}

// A tiny `reproduce --ci`: E1 only, 4 trials per variant of which the first 3 are recorded as
// time series in the same run; then the plots and REPORT.md.
TEST(Reproduce, CiOnE1WritesResultsTimeSeriesAndReport) {
  const bool plots = PythonHas("matplotlib, numpy");
  const std::string out = test::TempDir() + "/results";
  std::string log;
  const int status = Shell(std::string(HRISIM_BINARY) + " reproduce --ci --only e1-crossing --trials 4 -j2 -q --out " +
                               out + " --scenarios " + test::SourceDir() + "/scenarios" + (plots ? "" : " --no-plots"),
                           &log);
  ASSERT_EQ(status, 0) << log;
  const CsvTable t = ParseCsv(Read(out + "/e1-crossing/trials.csv"), "trials.csv");
  EXPECT_EQ(t.rows.size(), 8u);
  std::size_t series = 0;
  for (const auto& e : fs::directory_iterator(out + "/e1-crossing/timeseries")) series += e.is_regular_file();
  EXPECT_EQ(series, 6u);
  EXPECT_TRUE(fs::exists(out + "/e1-crossing/timeseries/static_0_2.csv"));
  EXPECT_FALSE(fs::exists(out + "/e1-crossing/timeseries/static_0_3.csv"));
  EXPECT_FALSE(fs::exists(out + "/e1-crossing/.timeseries-run"));
  const std::string json = Read(out + "/reproduction.json");
  EXPECT_NE(json.find("\"mode\": \"ci\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"id\": \"e1-crossing\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"timeseries_trials\": 3"), std::string::npos) << json;
  // The results browser beside them (docs/results-browser.md): every trial, the recorded ones replayable.
  EXPECT_TRUE(fs::exists(out + "/index.html"));
  const std::string index = Read(out + "/view/index.js");
  EXPECT_NE(index.find("\"id\":\"e1-crossing\""), std::string::npos);
  EXPECT_NE(index.find("\"series\":[\"context_0_0\",\"context_0_1\",\"context_0_2\",\"static_0_0\""),
            std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/view/series/e1-crossing/static_0_2.js"));
  EXPECT_EQ(index.find("\"report_md\":null"), plots ? std::string::npos : index.find("\"report_md\""));
  // The benchmark: 8 trials run now, their simulated seconds and the real-time factor.
  EXPECT_NE(json.find("\"ran\": 8,"), std::string::npos) << json;
  const std::smatch rtf = [&] {
    std::smatch m;
    std::regex_search(json, m,
                      std::regex("\"sim_s\": ([0-9.]+), \"sweep_wall_s\": ([0-9.]+), \"trials_per_s\": "
                                 "([0-9.]+), \"realtime_factor\": ([0-9.]+)"));
    return m;
  }();
  ASSERT_EQ(rtf.size(), 5u) << json;
  EXPECT_GT(std::stod(rtf[1]), 8 * 10.0);  // E1's trials take tens of simulated seconds each
  EXPECT_NEAR(std::stod(rtf[4]), std::stod(rtf[1]) / std::stod(rtf[2]), 0.01 * std::stod(rtf[4]) + 0.01);
  EXPECT_NEAR(std::stod(rtf[3]), 8 / std::stod(rtf[2]), 0.01 * std::stod(rtf[3]) + 0.001);
  if (!plots) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib or numpy: plots not tested";
  const std::string report = Read(out + "/REPORT.md");
  EXPECT_NE(report.find("## E1 crossing"), std::string::npos);
  EXPECT_NE(report.find("| wall time [s] | trials/s | real-time factor |"), std::string::npos) << report;
  EXPECT_NE(report.find("| time to goal, Static [s] | ≈ 40 (Fig 3.23) |"), std::string::npos) << report;
  EXPECT_NE(report.find("![fig3_23_crossing.png](plots/fig3_23_crossing.png)"), std::string::npos) << report;
  EXPECT_NE(report.find("![fig3_17_e1_paths.png](plots/fig3_17_e1_paths.png)"), std::string::npos) << report;
  for (const char* f :
       {"fig3_23_crossing.png", "fig3_23_crossing.svg", "fig3_17_e1_paths.png", "fig3_22_e1_alpha_speed.svg"})
    EXPECT_TRUE(fs::exists(out + "/plots/" + f)) << f;
  // Fig 3.18 in every mode: three moments of one Static trial, front, front, behind.
  for (const char* f : {"fig3_18_1.png", "fig3_18_2.png", "fig3_18_3.png", "fig3_18.csv"})
    EXPECT_TRUE(fs::exists(out + "/e1-crossing/" + f)) << f;
  EXPECT_NE(report.find("### Fig 3.18: the Static robot's plans during one trial"), std::string::npos) << report;
  EXPECT_NE(report.find("](e1-crossing/fig3_18_1.png)"), std::string::npos) << report;
  EXPECT_NE(report.find("moment 1: t = "), std::string::npos) << report;
  EXPECT_NE(report.find("the plan passes **behind** the interferer"), std::string::npos) << report;
  EXPECT_EQ(BareHolds(report), "");
}

// Every experiment runs on cheaper physics (docs/performance.md#cheaper-physics): E1, E2a, E2b and E5 with
// implicitfast, E3 and E4 with the planar B21, a 5 ms step and sleeping items, all with the box
// midphase. Their CI-sized runs stay within every band of baselines/ci.yaml.
TEST(Reproduce, CheaperPhysicsKeepsEveryExperimentInItsCiBands) {
  const std::string out = test::TempDir() + "/results";
  std::string log;
  ASSERT_EQ(Shell(std::string(HRISIM_BINARY) + " reproduce --ci -j2 -q --no-plots --out " + out + " --scenarios " +
                      test::SourceDir() + "/scenarios",
                  &log),
            0)
      << log;
  Shell(std::string(HRISIM_BINARY) + " check " + out + " --baseline " + test::SourceDir() + "/baselines/ci.yaml", &log);
  std::size_t passed = 0;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    passed += line.size() > 4 && line.compare(line.size() - 4, 4, "pass") == 0;
    EXPECT_EQ(line.find("FAIL"), std::string::npos) << line;
  }
  EXPECT_GE(passed, 71u) << log;  // every check of baselines/ci.yaml
}

// The report builds from results whose metric columns are partly missing (scenarios others
// write may lack them): E2-like results without stopped time, E4 with its sequence classes.
TEST(Reproduce, ReportBuildsWithMissingColumns) {
  if (!PythonHas("matplotlib, numpy")) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib or numpy";
  const std::string dir = test::TempDir();
  fs::create_directories(dir + "/e2a-corridor");
  std::string e2 =
      "trial_id,scenario,variant,seed,outcome,sim_time_s,w.outcome,w.time_to_goal_s,w.path_length_m,w.plans,"
      "e.outcome,e.time_to_goal_s,e.path_length_m,e.plans,message\n";
  for (int i = 0; i < 12; ++i) {
    const char* v = i < 4 ? "A" : i < 8 ? "B" : "C";
    const bool dead = i % 4 == 0 && i < 8;
    e2 += fmt::format("{}/0/{},e2a-corridor,{},{},{},{},reached,{},{},5,reached,{},{},5,\n", v, i % 4, v, i,
                      dead ? "deadlock" : "success", 40 + i, dead ? "" : std::to_string(30 + i), 7.5 + 0.1 * i,
                      dead ? "" : std::to_string(31 + i), 7.4 + 0.1 * i);
  }
  test::WriteFile(dir + "/e2a-corridor", "trials.csv", e2);
  fs::create_directories(dir + "/e4-opportunism");
  std::string e4 =
      "trial_id,scenario,variant,seed,outcome,sim_time_s,R.outcome,R.plans,R.task_distance_m,R.task_class,"
      "H.outcome,message\n";
  const char* cells[] = {"S-W80", "S-W30", "S-W5", "A-W80", "A-W30", "A-W5"};
  const char* classes[] = {"B-G-A-G", "B-G-A-G", "B-G-A-G", "B-G-A-G", "B-A-G", "A-B-G"};
  for (int c = 0; c < 6; ++c)
    for (int k = 0; k < 3; ++k)
      e4 += fmt::format("{}/0/{},e4,{},{},success,100,reached,9,{},{},no_goal,\n", cells[c], k, cells[c], k,
                        c < 3 || c == 3 ? 9.7 + 0.01 * k : 7.8 + 0.01 * k, classes[c]);
  test::WriteFile(dir + "/e4-opportunism", "trials.csv", e4);

  std::string log;
  ASSERT_EQ(Shell("/usr/bin/python3 " + test::SourceDir() + "/scripts/plots/report.py " + dir, &log), 0) << log;
  const std::string report = Read(dir + "/REPORT.md");
  EXPECT_NE(report.find("| deadlocks with A | frequent (Fig 3.12a) | 1/4 |"), std::string::npos) << report;
  EXPECT_NE(report.find("metric 'sum stopped time [s] (no deadlock)' left out: no column <robot>.stopped_time_s"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("plot fig_3_12 skipped"), std::string::npos) << report;
  EXPECT_NE(report.find("| A-5 | 0 (0) | 0 (0) | 3 (46) | 0 | 3 / 3 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| adaptive A-30 | 47 B-A-G (all successful) | 3/3 B-A-G | holds (95 % interval of ours "
                        "[0.44, 1.00] at n = 3, thesis 1.00) |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("| deadlocks with A | frequent (Fig 3.12a) | 1/4 | direction only |"), std::string::npos)
      << report;
  EXPECT_EQ(BareHolds(report), "");
  EXPECT_NE(report.find("![fig4_9_distance.png](plots/fig4_9_distance.png)"), std::string::npos) << report;
  EXPECT_NE(report.find("No results: e1-crossing/trials.csv not found."), std::string::npos) << report;
  EXPECT_TRUE(fs::exists(dir + "/plots/fig4_8_sequences.csv"));
}

TEST(Reproduce, ReportStatisticsMatchSciPy) {
  if (!PythonHas("numpy, scipy")) GTEST_SKIP() << "SciPy not installed (the report does not need it)";
  const std::string script = test::WriteFile(test::TempDir(), "stats.py", R"(
import sys
sys.path.insert(0, sys.argv[1])
import numpy as np
from scipy import stats
import hrisim_stats as h
rng = np.random.default_rng(7)
for _ in range(20):
    a = rng.normal(0, 1, rng.integers(3, 40)).round(1)
    b = rng.normal(0.4, 1.3, rng.integers(3, 40)).round(1)
    c = rng.normal(0.1, 0.8, rng.integers(3, 40))
    A, S = h.anova([a, b, c]), stats.f_oneway(a, b, c)
    assert abs(A["F"] - S.statistic) < 1e-9 * max(1, S.statistic) and abs(A["p"] - S.pvalue) < 1e-9, (A, S)
    M, T = h.mann_whitney(a, b), stats.mannwhitneyu(a, b, alternative="two-sided", method="asymptotic")
    assert M["U"] == T.statistic and abs(M["p"] - T.pvalue) < 1e-12, (M, T)
    assert abs(h.cliffs_delta(a, b) - (2 * M["U"] / (a.size * b.size) - 1)) < 1e-12
    d = h.describe(c)
    assert abs(d["q1"] - np.percentile(c, 25)) < 1e-12 and abs(d["median"] - np.median(c)) < 1e-12
print("ok")
)");
  std::string out;
  EXPECT_EQ(Shell("/usr/bin/python3 " + script + " " + test::SourceDir() + "/scripts/plots", &out), 0) << out;
}

}  // namespace
}  // namespace hrisim
