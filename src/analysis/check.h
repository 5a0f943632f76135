// hrisim check: a baseline file states what the trials.csv files of a results directory must
// show, so trial metrics can serve as a regression check in CI (README "Regression checks in
// CI"). Per scenario (the results folder's name), a list of checks:
//
//   scenarios:
//     e1-crossing:
//       - {median: context.robot.time_to_goal_s, within: [22, 30]}       band on a statistic
//       - {q3: static.robot.min_distance_interferer_m, at_most: 1.0}     (median mean q1 q3 min max)
//       - {rate: static.outcome = deadlock, at_most: 0.1}                share of the variant's trials
//       - {order: context.robot.time_to_goal_s < static.robot.time_to_goal_s}   medians (by: mean ...)
//
// A metric is VARIANT.COLUMN, or a sum VARIANT.COLUMN + COLUMN (E2's "sum time to goal" of both
// robots; a row counts only when every term has a value); the variant is what precedes the first
// dot, or `variant: NAME` gives it explicitly (then metrics are bare columns), `*` is every
// variant. `where: {column: value, ...}` keeps only matching rows (a sweep point, `outcome:
// success`). Conditions compare as numbers when both sides are numbers, else as text.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/config.h"

namespace hrisim {

struct MetricSelector {
  std::string variant;               // "*" = every variant
  std::vector<std::string> columns;  // summed per row
  std::string Text() const;          // "variant.a + b"
};

struct BaselineCheck {
  enum class Kind { kStatistic, kRate, kOrder };
  Kind kind = Kind::kStatistic;
  std::string scenario;
  std::string where;                        // file:line:col of the check, for messages
  std::string statistic;                    // median mean q1 q3 min max (kStatistic, kOrder)
  MetricSelector metric;                    // kStatistic; the left side of kOrder; the condition's column for kRate
  MetricSelector right;                     // kOrder
  std::string op;                           // kRate: = != < <= > >=; kOrder: < <= > >=
  std::string value;                        // kRate: the condition's right side
  std::optional<double> at_least, at_most;  // kStatistic, kRate (rate in [0, 1])
  std::vector<std::pair<std::string, std::string>> filters;  // `where`
  std::string Text() const;                                  // e.g. "median context.robot.time_to_goal_s"
  std::string Expected() const;                              // e.g. "in [22, 30]"
};

struct Baseline {
  std::string file;
  std::vector<BaselineCheck> checks;  // in file order
};

// Throws ConfigError naming file:line:col for anything malformed.
Baseline ParseBaseline(const ConfigNode& root);
Baseline LoadBaseline(const std::string& path);

struct CheckResult {
  const BaselineCheck* check = nullptr;
  bool pass = false;
  std::string measured;  // the value(s) and n, or why nothing could be measured
};

// Reads RESULTS_DIR/<scenario>/trials.csv for each scenario the baseline names. Missing results,
// variants or columns are failed checks (a regression), not input errors; a damaged trials.csv
// throws ConfigError.
std::vector<CheckResult> EvaluateBaseline(const Baseline& baseline, const std::string& results_dir);

// The samples behind checks, read from one results directory (tables read once), for tests
// that compare two directories (analysis/equivalence.h) rather than one against bands.
class CheckSampler {
 public:
  explicit CheckSampler(std::string results_dir);
  ~CheckSampler();
  // The selector's value (its columns summed) in every trial of its variant that passes the
  // check's `where` and has every column; nullopt and why when there is none.
  std::optional<std::vector<double>> Values(const BaselineCheck& check, const MetricSelector& metric, std::string* why);
  // A rate check's condition per selected trial: 1 where it holds, 0 where not.
  std::optional<std::vector<double>> RateValues(const BaselineCheck& check, std::string* why);
  std::vector<std::string> Variants(const std::string& scenario);  // in trials.csv order
  bool Has(const std::string& scenario);                           // a trials.csv with trials

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The table `check` prints: scenario, check, measured, expected, result; then each failure
// with the place it was stated.
std::string FormatCheckReport(const std::vector<CheckResult>& results);

}  // namespace hrisim
