// Sweep files, overrides, trial seeds, CSV reading and summary statistics (no trials run).
#include <cmath>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "results/csv_table.h"
#include "batch/runner.h"
#include "results/summary.h"
#include "batch/sweep.h"
#include "fixture.h"

namespace hrisim {
namespace {

// Writes `yaml` as <tmp>/sweep.yaml ($WORLDS → models/worlds) and returns its path.
std::string SweepFile(std::string yaml) {
  const std::string token = "$WORLDS";
  for (std::size_t p = yaml.find(token); p != std::string::npos; p = yaml.find(token))
    yaml.replace(p, token.size(), test::SourceDir() + "/models/worlds");
  return test::WriteFile(test::TempDir(), "sweep.yaml", yaml);
}

// Overrides with only `--set`s, or only `--trials` (the other fields at their defaults).
SweepOverrides Sets(std::vector<std::string> sets) {
  SweepOverrides o;
  o.sets = std::move(sets);
  return o;
}
SweepOverrides Trials(int trials) {
  SweepOverrides o;
  o.trials = trials;
  return o;
}

constexpr const char* kAgents = R"(
timing: {timeout_s: 60}
agents:
  - name: robot
    kind: robot
    start: robot_start
    goal: robot_goal
    limits: {max_speed_mps: 0.2}
    controller: {type: go_to_goal}
  - name: walker
    kind: human
    start: human_start
    behaviour:
      type: script
      steps:
        - {move_to: human_goal, speed_mps: 0.2}
)";

std::string WithAgents(const std::string& head) { return head + kAgents; }

bool Matches(const std::string& text, const std::string& pattern) {
  return std::regex_search(text, std::regex(pattern));
}

TEST(Fnv1a64, KnownValues) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(TrialSeed, IsTheScenarioSeedForAnUnvariedFirstTrialAndMixedOtherwise) {
  EXPECT_EQ(TrialSeed(5, "default", "", 0), 5u);
  std::set<uint64_t> seeds;
  for (const char* v : {"default", "a", "b"})
    for (const char* p : {"", "x=1", "x=2"})
      for (int r = 0; r < 3; ++r) seeds.insert(TrialSeed(5, v, p, r));
  EXPECT_EQ(seeds.size(), 27u);
  EXPECT_EQ(TrialSeed(5, "a", "x=1", 2), TrialSeed(5, "a", "x=1", 2));
}

TEST(LoadSweep, ExpandsVariantsTimesPointsInFileOrder) {
  const std::string path = SweepFile(WithAgents(R"(
world: $WORLDS/crossing_room.xml
seed: 3
trials: 2
variants:
  slow: {agents.robot.limits.max_speed_mps: 0.1}
  fast: {agents.robot.limits.max_speed_mps: 0.4}
sweep:
  timing.timeout_s: [10, 20, 30]
  agents.walker.behaviour.steps.0.speed_mps: [0.2, 0.5]
)"));
  const Sweep s = LoadSweep(path);
  EXPECT_EQ(s.trials, 2);
  ASSERT_EQ(s.configurations.size(), 12u);
  EXPECT_EQ(s.parameter_names,
            (std::vector<std::string>{"timing.timeout_s", "agents.walker.behaviour.steps.0.speed_mps"}));
  // First parameter varies slowest.
  const SweepConfiguration& c = s.configurations[6 + 3];  // fast, point 3
  EXPECT_EQ(c.variant, "fast");
  EXPECT_EQ(c.point, 3);
  EXPECT_EQ(c.point_text, "timing.timeout_s=20;agents.walker.behaviour.steps.0.speed_mps=0.5");
  EXPECT_DOUBLE_EQ(c.scenario.timing.timeout_s, 20.0);
  EXPECT_NE(c.resolved_yaml.find("max_speed_mps: 0.4"), std::string::npos) << c.resolved_yaml;
  EXPECT_EQ(c.resolved_yaml.find("variants"), std::string::npos);

  const std::vector<TrialSpec> trials = ListTrials(s);
  ASSERT_EQ(trials.size(), 24u);
  EXPECT_EQ(trials[19].id, "fast/3/1");
  EXPECT_EQ(trials[19].seed, TrialSeed(3, "fast", c.point_text, 1));
  std::set<uint64_t> seeds;
  for (const TrialSpec& t : trials) seeds.insert(t.seed);
  EXPECT_EQ(seeds.size(), trials.size());
}

TEST(LoadSweep, CommandLineOverridesWinOverVariantsAndChangeTheHash) {
  const std::string path = SweepFile(WithAgents(R"(
world: $WORLDS/crossing_room.xml
variants:
  a: {timing.timeout_s: 10}
)"));
  const Sweep plain = LoadSweep(path);
  const Sweep set = LoadSweep(path, {{"timing.timeout_s=7", "agents.robot.limits.max_accel_mps2=2"}, 4, 9});
  EXPECT_DOUBLE_EQ(plain.configurations[0].scenario.timing.timeout_s, 10.0);
  EXPECT_DOUBLE_EQ(set.configurations[0].scenario.timing.timeout_s, 7.0);
  EXPECT_EQ(set.trials, 4);
  EXPECT_EQ(set.configurations[0].scenario.seed, 9u);
  EXPECT_NE(plain.configuration_hash, set.configuration_hash);
  EXPECT_EQ(plain.configuration_hash, LoadSweep(path).configuration_hash);
  EXPECT_TRUE(Matches(plain.configuration_hash, "^[0-9a-f]{16}$")) << plain.configuration_hash;
}

TEST(LoadSweep, AMissingPathNamesThePathAndWhereTheOverrideWasWritten) {
  const std::string path = SweepFile(WithAgents(R"(
world: $WORLDS/crossing_room.xml
variants:
  a:
    agents.robt.limits.max_speed_mps: 0.1
)"));
  const std::string msg = test::ConfigErrorOf([&] { LoadSweep(path); });
  EXPECT_TRUE(Matches(
      msg,
      R"(sweep\.yaml:5:5: override 'agents\.robt\.limits\.max_speed_mps': no element named 'robt' in 'agents' \(names: robot, walker)"))
      << msg;

  const std::string clean = SweepFile(WithAgents("world: $WORLDS/crossing_room.xml\n"));
  const std::string set_msg = test::ConfigErrorOf([&] { LoadSweep(clean, Sets({"timing.nope.x=1"})); });
  EXPECT_TRUE(Matches(set_msg, R"(sweep\.yaml: --set 'timing\.nope\.x': no key 'nope' in 'timing' \(keys: timeout_s;)"))
      << set_msg;

  const std::string index_msg =
      test::ConfigErrorOf([&] { LoadSweep(clean, Sets({"agents.walker.behaviour.steps.4.speed_mps=1"})); });
  EXPECT_NE(index_msg.find("index 4 is past the end of 'agents.walker.behaviour.steps' (1 elements)"),
            std::string::npos)
      << index_msg;
}

TEST(LoadSweep, TheLastKeyMayBeNewAndTheScenarioParserChecksIt) {
  const std::string path = SweepFile(WithAgents("world: $WORLDS/crossing_room.xml\n"));
  EXPECT_NO_THROW(LoadSweep(path, Sets({"agents.robot.limits.max_accel_mps2=1.5"})));
  const std::string msg = test::ConfigErrorOf([&] { LoadSweep(path, Sets({"agents.robot.limits.max_sped_mps=1"})); });
  EXPECT_NE(msg.find("unknown key 'max_sped_mps'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[--set agents.robot.limits.max_sped_mps=1]"), std::string::npos) << msg;
}

TEST(LoadSweep, ScenarioErrorsKeepTheirPlaceAndSayWhichConfiguration) {
  const std::string path = SweepFile(WithAgents(R"(
world: $WORLDS/crossing_room.xml
sweep:
  timing.timeout_s: [10, -1]
)"));
  const std::string msg = test::ConfigErrorOf([&] { LoadSweep(path); });
  EXPECT_TRUE(Matches(msg, R"(sweep\.yaml:4:26: timeout_s must be positive .*\[sweep point 1: timing\.timeout_s=-1\])"))
      << msg;
}

TEST(LoadSweep, RejectsMalformedSweepsWithTheirPlace) {
  auto error_of = [](const std::string& head, SweepOverrides o = {}) {
    const std::string path = SweepFile(WithAgents(head));
    return test::ConfigErrorOf([&] { LoadSweep(path, o); });
  };
  const std::string w = "world: $WORLDS/crossing_room.xml\n";
  EXPECT_TRUE(Matches(error_of(w + "trials: 0\n"), R"(sweep\.yaml:2:9: trials must be >= 1)"));
  EXPECT_TRUE(
      Matches(error_of(w + "sweep: {timing.timeout_s: []}\n"), R"(sweep\.yaml:2:27: expected a non-empty list)"));
  EXPECT_TRUE(Matches(error_of(w + "sweep: {timing: [{timeout_s: 5}], timing.timeout_s: [1]}\n"),
                      "sweep parameter 'timing.timeout_s' overlaps 'timing'"));
  EXPECT_TRUE(Matches(error_of(w + "variants: {a/b: {}}\n"), R"(sweep\.yaml:2:12: variant name 'a/b' must be)"));
  EXPECT_TRUE(Matches(error_of(w + "variants: {a: {trials: 3}}\n"), "overrides cannot change trials"));
  EXPECT_TRUE(Matches(error_of(w + "sweep: {timing.timeout_s: [5, 6]}\n", Sets({"timing.timeout_s=3"})),
                      "--set 'timing.timeout_s': overlaps the sweep parameter 'timing.timeout_s'"));
  EXPECT_TRUE(Matches(error_of(w, Sets({"oops"})), "--set 'oops': expected path=value"));
  EXPECT_TRUE(Matches(error_of(w, Trials(0)), "--trials: must be >= 1"));
  // Variants must keep the agents (the columns of trials.csv).
  EXPECT_TRUE(Matches(error_of(w + "variants: {a: {}, b: {agents.walker.name: other}}\n"),
                      "variant 'a' point 0 and variant 'b' point 0 have different agents"));
}

TEST(ParseShard, IsZeroBasedAndValidated) {
  const ShardSpec s = ParseShard("2/4");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.Text(), "2/4");
  for (const char* bad : {"4/4", "1/0", "x", "1", "-1/4", "1/4/2", ""}) {
    const std::string msg = test::ConfigErrorOf([&] { ParseShard(bad); });
    EXPECT_EQ(msg.rfind("--shard: ", 0), 0u) << bad << ": " << msg;
  }
}

TEST(ParseCsv, ReadsQuotedFieldsAndRejectsDamagedFiles) {
  const CsvTable t = ParseCsv("a,b,c\n1,\"x, \"\"y\"\"\",\n2,\"two\nlines\",z\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.header, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(t.rows[0].fields, (std::vector<std::string>{"1", "x, \"y\"", ""}));
  EXPECT_EQ(t.rows[1].fields[1], "two\nlines");
  EXPECT_EQ(t.rows[1].text, "2,\"two\nlines\",z\n");
  EXPECT_NE(test::ConfigErrorOf([] { ParseCsv("a,b\n1,2\n3,", "t.csv"); }).find("t.csv:3: truncated record"),
            std::string::npos);
  EXPECT_NE(test::ConfigErrorOf([] { ParseCsv("a,b\n1,2,3\n", "t.csv"); }).find("t.csv:2: 3 fields, the header has 2"),
            std::string::npos);
}

TEST(ComputeStats, KnownNumbers) {
  const MetricStats s = ComputeStats({4, 1, 3, 2});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, 1.2909944487358056, 1e-15);  // sample sd
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);  // linear interpolation: h = (n - 1) p
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.max, 4);
  const MetricStats five = ComputeStats({10, 20, 30, 40, 50});
  EXPECT_DOUBLE_EQ(five.q1, 20);
  EXPECT_DOUBLE_EQ(five.median, 30);
  EXPECT_DOUBLE_EQ(five.q3, 40);
  const MetricStats one = ComputeStats({7});
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_DOUBLE_EQ(one.q1, 7);
  EXPECT_EQ(ComputeStats({}).n, 0u);
}

TEST(FormatSummaryCsv, GroupsByConfigurationAndSkipsTextColumns) {
  const std::string trials =
      "trial_id,scenario,variant,speed,seed,outcome,r.outcome,r.time_s,r.hits,message\n"
      "a/0/0,s,a,0.1,1,success,reached,1,0,\n"
      "a/0/1,s,a,0.1,2,timeout,not_reached,,2,\n"
      "a/0/2,s,a,0.1,3,success,reached,3,1,\n"
      "a/1/0,s,a,0.2,4,error,,,,\"boom, bad\"\n"
      "b/0/0,s,b,0.1,5,deadlock,not_reached,,4,\n"
      "b/0/1,s,b,0.1,6,no_path,not_reached,,5,\n";
  const std::string out = FormatSummaryCsv(ParseCsv(trials, "t"), 1);
  EXPECT_EQ(out,
            "variant,speed,trials,success,timeout,deadlock,no_path,error,metric,n,mean,sd,min,q1,median,q3,max\n"
            "a,0.1,3,2,1,0,0,0,r.time_s,2,2,1.41421356,1,1.5,2,2.5,3\n"
            "a,0.1,3,2,1,0,0,0,r.hits,3,1,1,0,0.5,1,1.5,2\n"
            "a,0.2,1,0,0,0,0,1,r.time_s,0,,,,,,,\n"
            "a,0.2,1,0,0,0,0,1,r.hits,0,,,,,,,\n"
            "b,0.1,2,0,0,1,1,0,r.time_s,0,,,,,,,\n"
            "b,0.1,2,0,0,1,1,0,r.hits,2,4.5,0.707106781,4,4.25,4.5,4.75,5\n");
}

}  // namespace
}  // namespace hrisim
