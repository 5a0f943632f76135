// hrisim equivalence: whether a candidate run (e.g. cheaper physics) shows the same statistics as
// a reference run of the same experiments (docs/equivalence.md). Not byte identity: per
// experiment, variant and metric, two one-sided tests (TOST, Schuirmann 1987) that the
// difference lies within a stated margin. The metrics are those the baselines check
// (baselines/*.yaml: every statistic, both sides of every order, every rate), each variant of a
// `*` on its own, and every variant's share of each trial outcome.
#pragma once

#include <string>
#include <vector>

#include "analysis/check.h"

namespace hrisim {

struct EquivalenceConfig {
  // Each one-sided test's level: equivalence is shown when both reject at alpha, i.e. the
  // (1 − 2·alpha) confidence interval of the difference lies inside the margin.
  double alpha = 0.05;
  // A mean's margin in pooled standard deviations of the two samples (Cohen's d = 0.5, a
  // "medium" effect): a shift of half the trial-to-trial spread is the largest accepted.
  double margin_sd = 0.5;
  // A share of trials' margin (success, deadlock, a task class), absolute.
  double share_margin = 0.1;
};

struct EquivalenceTest {
  std::string experiment;
  std::string variant;
  std::string metric;  // "mean robot.time_to_goal_s [outcome=success]" or "share outcome = success"
  bool share = false;  // a share of trials (z test) rather than a mean (Welch t)
  std::size_t n_ref = 0, n_cand = 0;
  double ref = 0, cand = 0;  // the means or shares
  double margin = 0;         // δ: the difference accepted
  double se = 0;             // of the difference
  double p = 1;              // TOST: the larger one-sided p
  bool pass = false;
  std::string note;  // why there is no test, or what decided it without one
};

// Tests every experiment the baselines name that either directory has (`only`: just these ids).
// A bad baseline throws ConfigError; a missing or damaged trials.csv is a failed test.
std::vector<EquivalenceTest> TestEquivalence(const std::string& reference_dir, const std::string& candidate_dir,
                                             const std::vector<Baseline>& baselines, const EquivalenceConfig& config,
                                             const std::vector<std::string>& only = {});

// The report (Markdown): the settings, per experiment the tests passed and failed, every
// failure, then every test.
std::string FormatEquivalenceReport(const std::string& reference_dir, const std::string& candidate_dir,
                                    const EquivalenceConfig& config, const std::vector<EquivalenceTest>& tests);

// Student's t distribution function with df degrees of freedom (df > 0, any real).
double StudentTCdf(double t, double df);

}  // namespace hrisim
