// hrisim check: baselines against small synthetic results directories (trials.csv written
// here), the failures it names, and the located errors of malformed baseline files.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "analysis/check.h"
#include "fixture.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

// E1-like: static slower than context, one static deadlock (no time to goal), a text column.
constexpr const char* kCrossingCsv =
    "trial_id,scenario,variant,seed,outcome,sim_time_s,robot.time_to_goal_s,robot.min_distance_interferer_m,"
    "robot.task_class,message\n"
    "static/0/0,e1,static,1,success,40,40,0.6,B-G-A-G,\n"
    "static/0/1,e1,static,2,success,42,42,0.5,B-G-A-G,\n"
    "static/0/2,e1,static,3,success,44,44,0.7,B-A-G,\n"
    "static/0/3,e1,static,4,deadlock,120,,0.4,other,\n"
    "context/0/0,e1,context,5,success,25,25,1.2,A-B-G,\n"
    "context/0/1,e1,context,6,success,26,26,1.3,A-B-G,\n"
    "context/0/2,e1,context,7,success,27,27,1.25,A-B-G,\n";

// Two robots and a sweep column (E2-like sums, `where` on a sweep point).
constexpr const char* kCorridorCsv =
    "trial_id,scenario,variant,timing.timeout_s,seed,outcome,sim_time_s,a.time_to_goal_s,b.time_to_goal_s,message\n"
    "A/0/0,e2,A,60,1,success,30,10,20,\n"
    "A/0/1,e2,A,60,2,deadlock,60,,20,\n"
    "A/1/0,e2,A,90,3,success,40,15,25,\n"
    "C/0/0,e2,C,60,4,success,20,8,9,\n";

std::string ResultsDir() {
  const std::string dir = test::TempDir();
  fs::create_directories(dir + "/e1-crossing");
  fs::create_directories(dir + "/e2a-corridor");
  test::WriteFile(dir + "/e1-crossing", "trials.csv", kCrossingCsv);
  test::WriteFile(dir + "/e2a-corridor", "trials.csv", kCorridorCsv);
  return dir;
}

std::vector<CheckResult> Evaluate(const std::string& baseline_yaml, const std::string& dir, Baseline* keep) {
  *keep = ParseBaseline(ParseYamlString(baseline_yaml, "baseline.yaml"));
  return EvaluateBaseline(*keep, dir);
}

TEST(Check, PassingBaselineMeasuresMediansRatesAndOrders) {
  const std::string dir = ResultsDir();
  Baseline b;
  const auto r = Evaluate(R"(
scenarios:
  e1-crossing:
    - {median: static.robot.time_to_goal_s, within: [41, 43]}
    - {q1: context.robot.time_to_goal_s, at_least: 25}
    - {max: context.robot.min_distance_interferer_m, at_most: 1.3}
    - {rate: static.outcome = deadlock, at_most: 0.25}
    - {rate: "*.outcome != success", within: [0.1, 0.2]}
    - {rate: context.robot.min_distance_interferer_m >= 1.2, at_least: 1}
    - {rate: static.robot.task_class == B-G-A-G, at_least: 0.5}
    - {order: context.robot.time_to_goal_s < static.robot.time_to_goal_s}
    - {order: static.robot.min_distance_interferer_m < context.robot.min_distance_interferer_m, by: mean}
    - {median: robot.time_to_goal_s, variant: static, where: {outcome: success}, within: [42, 42]}
  e2a-corridor:
    - {median: A.a.time_to_goal_s + b.time_to_goal_s, within: [35, 35]}
    - {median: A.a.time_to_goal_s + b.time_to_goal_s, where: {timing.timeout_s: 90}, within: [40, 40]}
    - {rate: A.outcome = deadlock, within: [0.33, 0.34]}
    - {order: C.a.time_to_goal_s + b.time_to_goal_s < A.a.time_to_goal_s + b.time_to_goal_s}
)",
                          dir, &b);
  ASSERT_EQ(r.size(), 14u);
  for (const CheckResult& c : r) EXPECT_TRUE(c.pass) << c.check->Text() << ": " << c.measured;
  EXPECT_EQ(r[0].measured, "42 (n 3)");  // the deadlock has no time to goal
  EXPECT_EQ(r[3].measured, "0.25 (1/4)");
  EXPECT_EQ(r[4].measured, "0.1429 (1/7)");
  EXPECT_EQ(r[7].measured, "26 < 42 (n 3, 3)");
  EXPECT_EQ(r[10].measured, "35 (n 2)");  // sums only where both robots have a value
  EXPECT_EQ(r[0].check->Text(), "median static.robot.time_to_goal_s");
  EXPECT_EQ(r[10].check->Text(), "median A.a.time_to_goal_s + b.time_to_goal_s");
  const std::string table = FormatCheckReport(r);
  EXPECT_NE(table.find("14 checks: 14 passed, 0 failed"), std::string::npos) << table;
}

TEST(Check, FailuresAreNamedWithWhereTheyWereStated) {
  const std::string dir = ResultsDir();
  Baseline b;
  const auto r = Evaluate(R"(scenarios:
  e1-crossing:
    - {median: context.robot.time_to_goal_s, within: [20, 24]}
    - {order: static.robot.time_to_goal_s < context.robot.time_to_goal_s}
    - {rate: static.outcome = deadlock, at_most: 0.1}
    - {median: planner.robot.time_to_goal_s, at_most: 1}
    - {median: static.robot.no_such_metric_s, at_most: 1}
    - {median: static.robot.task_class, at_most: 1}
    - {median: static.robot.time_to_goal_s, where: {outcome: timeout}, at_most: 1}
  e3-kitchen:
    - {median: R.R.task_done_s, at_most: 1}
)",
                          dir, &b);
  ASSERT_EQ(r.size(), 8u);
  for (const CheckResult& c : r) EXPECT_FALSE(c.pass) << c.check->Text();
  EXPECT_EQ(r[0].measured, "26 (n 3)");
  EXPECT_EQ(r[1].measured, "42 < 26 (n 3, 3)");
  EXPECT_EQ(r[3].measured, "no trials of variant 'planner' (have: static, context)");
  EXPECT_NE(r[4].measured.find("no column 'robot.no_such_metric_s'"), std::string::npos) << r[4].measured;
  EXPECT_NE(r[5].measured.find("column 'robot.task_class' is not numeric (trial static/0/0: 'B-G-A-G')"),
            std::string::npos)
      << r[5].measured;
  EXPECT_EQ(r[6].measured, "no trials match `where`");
  EXPECT_NE(r[7].measured.find("no results:"), std::string::npos);
  EXPECT_NE(r[7].measured.find("e3-kitchen/trials.csv not found"), std::string::npos);

  const std::string table = FormatCheckReport(r);
  EXPECT_NE(table.find("8 checks: 0 passed, 8 failed"), std::string::npos) << table;
  EXPECT_NE(table.find("FAILED e1-crossing: median context.robot.time_to_goal_s: 26 (n 3), expected in [20, 24] "
                       "(baseline.yaml:3:7)"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("FAILED e1-crossing: static.robot.time_to_goal_s < context.robot.time_to_goal_s: 42 < 26"),
            std::string::npos)
      << table;
}

// The message of the ConfigError a baseline text raises.
std::string BaselineError(const std::string& yaml) {
  return test::ConfigErrorOf([&] { ParseBaseline(ParseYamlString(yaml, "b.yaml")); });
}

void ExpectError(const std::string& yaml, const std::string& pattern) {
  const std::string message = BaselineError(yaml);
  EXPECT_TRUE(std::regex_search(message, std::regex(pattern))) << "message: " << message << "\npattern: " << pattern;
}

TEST(Check, BadBaselinesAreLocatedConfigErrors) {
  ExpectError("checks: {}\n", R"(^b\.yaml:1:1: unknown key 'checks'; expected one of: scenarios)");
  ExpectError("scenarios: [a, b]\n", R"(^b\.yaml:1:12: `scenarios` maps a results folder)");
  ExpectError("scenarios:\n  e1: {median: x.y}\n", R"(^b\.yaml:2:7: 'e1': expected a list of checks)");
  ExpectError("scenarios:\n  e1:\n    - {median: static.t, within: [3, 1]}\n",
              R"(^b\.yaml:3:34: `within` is \[low, high\] with low <= high)");
  ExpectError("scenarios:\n  e1:\n    - {median: static.t}\n",
              R"(^b\.yaml:3:7: a `median` check needs `within: \[a, b\]`, `at_least` or `at_most`)");
  ExpectError("scenarios:\n  e1:\n    - {mediam: static.t, at_most: 1}\n",
              R"(^b\.yaml:3:8: unknown key 'mediam'; expected one of: median, mean, q1, q3, min, max, rate, order)");
  ExpectError("scenarios:\n  e1:\n    - {median: static.t, mean: static.t, at_most: 1}\n",
              R"(^b\.yaml:3:7: a check is one statistic, rate or order; found both 'median' and 'mean')");
  ExpectError("scenarios:\n  e1:\n    - {median: time_to_goal_s, at_most: 1}\n",
              R"(^b\.yaml:3:16: 'time_to_goal_s': expected VARIANT\.COLUMN)");
  ExpectError(
      "scenarios:\n  e1:\n    - {rate: static.outcome = dedlock, at_most: 1}\n",
      R"(^b\.yaml:3:14: 'static\.outcome = dedlock': 'dedlock' is not a trial outcome; known: success, timeout, deadlock, no_path, error)");
  ExpectError("scenarios:\n  e1:\n    - {rate: static.outcome deadlock, at_most: 1}\n",
              R"(^b\.yaml:3:14: 'static\.outcome deadlock': expected a comparison)");
  ExpectError("scenarios:\n  e1:\n    - {rate: static.outcome < deadlock, at_most: 1}\n",
              R"(^b\.yaml:3:14: .*< compares numbers; 'deadlock' is not one)");
  ExpectError("scenarios:\n  e1:\n    - {rate: static.outcome = deadlock, at_most: 5}\n",
              R"(^b\.yaml:3:7: a rate's bounds are fractions in \[0, 1\])");
  ExpectError("scenarios:\n  e1:\n    - {order: a.t = b.t}\n", R"(^b\.yaml:3:15: 'a\.t = b\.t': an order is one of)");
  ExpectError("scenarios:\n  e1:\n    - {order: a.t < b.t, at_most: 3}\n", R"(^b\.yaml:3:7: an `order` has no bounds)");
  ExpectError("scenarios:\n  e1:\n    - {order: a.t < b.t, by: mode}\n", R"(^b\.yaml:3:30: `by` is one of median)");
  ExpectError("scenarios:\n  e1:\n    - {median: s.t, at_most: lots}\n",
              R"(^b\.yaml:3:30: expected a number, found 'lots')");
  ExpectError("scenarios:\n  e1:\n    - {median: s.t +, at_most: 1}\n", R"(^b\.yaml:3:16: 's\.t \+': empty term)");
  ExpectError("scenarios:\n  e1:\n    - {median: s.t, where: [outcome], at_most: 1}\n",
              R"(^b\.yaml:3:28: `where` is a map of column: value)");
}

int RunCli(const std::string& args, std::string* output) {
  const std::string log = test::TempDir() + "/out.txt";
  const int st = std::system((std::string(HRISIM_BINARY) + " " + args + " >" + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  *output = ss.str();
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(Check, CommandExitsOneOnFailureAndTwoOnABadBaseline) {
  const std::string dir = ResultsDir();
  const std::string bdir = test::TempDir();
  const std::string good = test::WriteFile(
      bdir, "good.yaml",
      "scenarios:\n  e1-crossing:\n    - {order: context.robot.time_to_goal_s < static.robot.time_to_goal_s}\n");
  const std::string bad = test::WriteFile(
      bdir, "bad.yaml", "scenarios:\n  e1-crossing:\n    - {median: context.robot.time_to_goal_s, at_most: 20}\n");
  const std::string broken =
      test::WriteFile(bdir, "broken.yaml", "scenarios:\n  e1-crossing:\n    - {median: x, at_most: 1}\n");
  std::string out;
  EXPECT_EQ(RunCli("check " + dir + " --baseline " + good, &out), 0) << out;
  EXPECT_NE(out.find("1 checks: 1 passed, 0 failed"), std::string::npos) << out;
  EXPECT_EQ(RunCli("check " + dir + " --baseline " + bad, &out), 1) << out;
  EXPECT_NE(
      out.find("FAILED e1-crossing: median context.robot.time_to_goal_s: 26 (n 3), expected <= 20 (" + bad + ":3:7)"),
      std::string::npos)
      << out;
  EXPECT_EQ(RunCli("check " + dir + " --baseline " + broken, &out), 2) << out;
  EXPECT_NE(out.find("error: " + broken + ":3:16: 'x': expected VARIANT.COLUMN"), std::string::npos) << out;
}

// The project's baselines parse (their checks are exercised by .ci/run on a real reproduction).
TEST(Check, ProjectBaselinesParse) {
  for (const char* name : {"quick.yaml", "ci.yaml"}) {
    const Baseline b = LoadBaseline(test::SourceDir() + "/baselines/" + name);
    EXPECT_GT(b.checks.size(), 10u) << name;
  }
}

}  // namespace
}  // namespace hrisim
