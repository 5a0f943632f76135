// hrisim equivalence (analysis/equivalence.h): two synthetic results directories drawn from the
// same distributions pass; a planted shift of one metric, or of the outcome shares, fails that
// test and only it; Student's t against known values.
#include <cmath>
#include <filesystem>
#include <string>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "analysis/equivalence.h"
#include "common/rng.h"
#include "fixture.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kBaseline = R"(
scenarios:
  e2b-curved-room:
    - {rate: "*.outcome = success", at_least: 0.85}
    - {median: A.a.time_to_goal_s + b.time_to_goal_s, where: {outcome: success}, within: [0, 1000]}
    - {order: B.a.path_length_m < A.a.path_length_m}
)";

struct Shift {
  double time_s = 0;          // added to variant A's a.time_to_goal_s
  double deadlock_share = 0;  // of variant A's trials turned into deadlocks (no time to goal)
};

// 300 trials per variant: time to goal ~ N(50, 5) per robot, path length ~ N(9 (A) / 8 (B), 0.5).
std::string WriteRun(uint64_t seed, Shift shift) {
  const std::string dir = test::TempDir();
  fs::create_directories(dir + "/e2b-curved-room");
  std::string csv =
      "trial_id,scenario,variant,seed,outcome,a.time_to_goal_s,b.time_to_goal_s,a.path_length_m,message\n";
  Rng rng(seed);
  for (const char* variant : {"A", "B"})
    for (int k = 0; k < 300; ++k) {
      const bool a = std::string(variant) == "A";
      const bool deadlock = a && k < shift.deadlock_share * 300;
      const double ta = rng.Normal(50, 5) + (a ? shift.time_s : 0), tb = rng.Normal(50, 5);
      const double length = rng.Normal(a ? 9 : 8, 0.5);
      csv += deadlock ? fmt::format("{}/0/{},e2b,{},{},deadlock,,,{},\n", variant, k, variant, k, length)
                      : fmt::format("{}/0/{},e2b,{},{},success,{},{},{},\n", variant, k, variant, k, ta, tb, length);
    }
  test::WriteFile(dir + "/e2b-curved-room", "trials.csv", csv);
  return dir;
}

std::vector<EquivalenceTest> Compare(const std::string& ref, const std::string& cand) {
  const Baseline b = ParseBaseline(ParseYamlString(kBaseline, "baseline.yaml"));
  return TestEquivalence(ref, cand, {b}, EquivalenceConfig{});
}

const EquivalenceTest& Find(const std::vector<EquivalenceTest>& tests, const std::string& variant,
                            const std::string& metric) {
  for (const EquivalenceTest& t : tests)
    if (t.variant == variant && t.metric == metric) return t;
  ADD_FAILURE() << "no test " << variant << " " << metric;
  return tests.front();
}

TEST(Equivalence, SameDistributionsPass) {
  const std::string ref = WriteRun(1, {}), cand = WriteRun(2, {});
  const std::vector<EquivalenceTest> tests = Compare(ref, cand);
  // Per variant the success share (the outcome share and the baseline rate are one test) and the
  // path length; A's sum.
  ASSERT_EQ(tests.size(), 5u);
  for (const EquivalenceTest& t : tests) EXPECT_TRUE(t.pass) << t.variant << " " << t.metric << " p " << t.p;
  const EquivalenceTest& sum = Find(tests, "A", "mean a.time_to_goal_s + b.time_to_goal_s [outcome=success]");
  EXPECT_EQ(sum.n_ref, 300u);
  EXPECT_NEAR(sum.ref, 100, 1.5);
  EXPECT_NEAR(sum.margin, 0.5 * 5 * std::sqrt(2.0), 0.5);  // half the pooled sd of a sum of two N(50, 5)
  const std::string report = FormatEquivalenceReport(ref, cand, EquivalenceConfig{}, tests);
  EXPECT_NE(report.find("5 tests: 5 passed, 0 failed"), std::string::npos) << report;
}

TEST(Equivalence, IdenticalRunsPassEveryTest) {
  const std::string ref = WriteRun(1, {});
  for (const EquivalenceTest& t : Compare(ref, ref)) EXPECT_TRUE(t.pass) << t.metric;
}

TEST(Equivalence, PlantedShiftOfAMeanFailsThatTestOnly) {
  // 7 s on a sum whose sd is ≈ 7: one pooled standard deviation, twice the margin.
  const std::vector<EquivalenceTest> tests = Compare(WriteRun(1, {}), WriteRun(2, {.time_s = 7}));
  const EquivalenceTest& sum = Find(tests, "A", "mean a.time_to_goal_s + b.time_to_goal_s [outcome=success]");
  EXPECT_FALSE(sum.pass) << "p " << sum.p;
  EXPECT_NEAR(sum.cand - sum.ref, 7, 1.5);
  for (const EquivalenceTest& t : tests) {
    if (&t == &sum) continue;
    EXPECT_TRUE(t.pass) << t.variant << " " << t.metric;
  }
}

TEST(Equivalence, PlantedDeadlocksFailTheOutcomeShares) {
  const std::vector<EquivalenceTest> tests = Compare(WriteRun(1, {}), WriteRun(2, {.deadlock_share = 0.2}));
  EXPECT_FALSE(Find(tests, "A", "share outcome = success").pass);
  EXPECT_FALSE(Find(tests, "A", "share outcome = deadlock").pass);
  EXPECT_TRUE(Find(tests, "B", "share outcome = success").pass);
  const std::string report = FormatEquivalenceReport("ref", "cand", EquivalenceConfig{}, tests);
  EXPECT_NE(report.find("- e2b-curved-room A: share outcome = deadlock"), std::string::npos) << report;
}

TEST(Equivalence, MissingCandidateResultsFail) {
  const std::string ref = WriteRun(1, {});
  const std::vector<EquivalenceTest> tests = Compare(ref, test::TempDir());
  ASSERT_FALSE(tests.empty());
  for (const EquivalenceTest& t : tests) {
    EXPECT_FALSE(t.pass) << t.metric;
    EXPECT_NE(t.note.find("candidate: no results"), std::string::npos) << t.note;
  }
}

TEST(Equivalence, StudentTMatchesTables) {
  EXPECT_NEAR(StudentTCdf(0, 3), 0.5, 1e-12);
  EXPECT_NEAR(StudentTCdf(1.644854, 1e7), 0.95, 1e-5);  // the normal limit
  EXPECT_NEAR(StudentTCdf(2.228139, 10), 0.975, 1e-6);  // t(0.975, 10)
  EXPECT_NEAR(StudentTCdf(-1.833113, 9), 0.05, 1e-6);   // t(0.05, 9)
  EXPECT_NEAR(StudentTCdf(6.313752, 1), 0.95, 1e-6);    // Cauchy
  EXPECT_NEAR(StudentTCdf(1.310415, 30), 0.90, 1e-6);
}

}  // namespace
}  // namespace hrisim
