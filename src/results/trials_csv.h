// trials.csv: one row per trial with stable column names (documented in the README). The
// structured TrialResult is flattened into named columns here, in one place, so the runner,
// merge and check never need to know which metrics exist.
#pragma once

#include <string>
#include <vector>

#include "sim/trial.h"

namespace hrisim {

// One column of a trial's row: a number (NaN = not applicable, written empty) or a text.
struct MetricValue {
  std::string name;
  double value = 0.0;
  std::string text;
  bool is_text = false;
};

// The metric columns of a trial of `scenario`, always the same names in the same order for a
// scenario (an errored trial gets empty values), so every row of a sweep lines up.
std::vector<MetricValue> FlattenMetrics(const Scenario& scenario, const TrialResult& result);

// Where trials.csv's fixed columns are: trial_id, scenario, variant, <one per sweep parameter>,
// seed, outcome, <metrics...>, message (README "trials.csv").
struct TrialsCsvLayout {
  static constexpr std::size_t kTrialId = 0, kScenario = 1, kVariant = 2, kFirstParameter = 3;
  std::size_t parameters = 0;  // sweep parameter columns
  std::size_t seed() const { return kFirstParameter + parameters; }
  std::size_t outcome() const { return seed() + 1; }
  std::size_t first_metric() const { return outcome() + 1; }
  std::size_t parameter(std::size_t p) const { return kFirstParameter + p; }
};

// A trial's identity in a sweep: everything before the metrics.
struct TrialRow {
  std::string trial_id;
  std::string variant = "default";
  std::vector<std::pair<std::string, std::string>> parameters;  // the sweep's varying parameters
  TrialResult result;
};

std::string FormatCsvField(const std::string& s);
std::string FormatMetricValue(const MetricValue& v);

// The metric columns of a scenario (FlattenMetrics' names), and those of several: every name of
// each, in the first's order, a name the first lacks placed after the name before it in its own
// scenario (so an agent's columns stay together). A sweep whose variants use controllers with
// different metrics (hanp next to an external planner) writes this union; a row leaves the
// columns its controller does not have empty.
std::vector<std::string> MetricColumns(const Scenario& scenario);
std::vector<std::string> MetricColumns(const std::vector<const Scenario*>& scenarios);

// Header line (with newline) and one line per row; without `metric_columns`, the scenario's own.
std::string TrialsCsvHeader(const Scenario& scenario, const std::vector<std::string>& parameter_names);
std::string TrialsCsvHeader(const std::vector<std::string>& metric_columns,
                            const std::vector<std::string>& parameter_names);
std::string TrialsCsvLine(const Scenario& scenario, const TrialRow& row);
std::string TrialsCsvLine(const Scenario& scenario, const TrialRow& row,
                          const std::vector<std::string>& metric_columns);
std::string FormatTrialsCsv(const Scenario& scenario, const std::vector<TrialRow>& rows);

}  // namespace hrisim
