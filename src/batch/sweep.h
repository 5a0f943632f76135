// Sweep files: a scenario plus `trials` (repetitions), `variants` (named overrides) and `sweep`
// (a cartesian product of parameter lists), expanded into one parsed Scenario per
// (variant, sweep point), and the trials of a sweep with seeds derived from their identity only.
//
// Overrides address the YAML tree with dotted paths: `timing.timeout_s`,
// `agents.robot.limits.max_speed_mps` (a list element by its `name`), or list indices
// `agents.interferer.behaviour.steps.0.speed_mps`. Every segment must exist, except that the
// last one may add a key to an existing map (so defaults can be overridden); an unknown key is
// then reported by the scenario parser. Order: file < variant < sweep point < --set (the command
// line wins over variants; a --set that overlaps a sweep parameter is an error).
#pragma once

#include <cstdint>
#include <optional>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/scenario.h"

namespace hrisim {

// The seed of one trial: the scenario's seed for the first repetition of an unvaried run (so
// `hrisim run` and `hrisim render` show the same trial), otherwise MixSeed over the seed, the
// variant name, the sweep point's canonical text and the repetition; components that are
// trivial (variant "default", no sweep, repetition 0) are skipped.
uint64_t TrialSeed(uint64_t scenario_seed, const std::string& variant, const std::string& point_text, int repetition);

// One resolved configuration: a variant at one sweep point.
struct SweepConfiguration {
  std::string variant = "default";
  int point = 0;  // index in the sweep's cartesian product (first parameter varies slowest)
  std::vector<std::pair<std::string, std::string>> parameters;  // sweep path → canonical value
  std::string point_text;                                       // "path=value;path=value" ("" without a sweep)
  std::string resolved_yaml;  // the scenario after every override, without trials/variants/sweep
  Scenario scenario;          // parsed; its world is compiled and shared read-only by the trials
};

struct Sweep {
  std::string file;
  int trials = 1;                                  // repetitions per configuration
  std::vector<std::string> parameter_names;        // the sweep's paths, in file order
  std::vector<SweepConfiguration> configurations;  // variants in file order, then sweep points
  std::string configuration_hash;                  // 16 hex digits over trials and every resolved configuration
  // trials.csv's metric columns: the union over the configurations (results/trials_csv.h
  // MetricColumns), computed once at load, where a column named twice is refused.
  std::vector<std::string> metric_columns;
};

// Command-line overrides, applied on top of the file.
struct SweepOverrides {
  std::vector<std::string> sets;  // "path=value", value parsed as YAML (--set, repeatable)
  std::optional<int> trials;      // --trials: replaces the file's `trials`
  std::optional<uint64_t> seed;   // --seed: the same as --set seed=N
  // --counterfactual: the counterfactual on in every configuration (`counterfactual: true`, or
  // `enabled: true` in a scenario's own `counterfactual: {remove: [...]}`; docs/metrics.md#counterfactual).
  bool counterfactual = false;
  // --add-variant NAME=PATH=VALUE,PATH=VALUE...: variants added to (or replacing those of) the
  // file's `variants:`; a file without variants keeps its own configuration as `default`.
  std::vector<std::string> variants = {};
  // Called after each configuration is parsed (a sweep of 100000 configurations takes minutes
  // to check: `validate` and `run` say how far they are).
  std::function<void(std::size_t parsed, std::size_t total)> progress = {};
};

// Parses the file, expands and parses every configuration. Throws ConfigError naming
// file:line:col (or the option) and, when there are several configurations, which one.
// With `worlds`, the compiled worlds are shared beyond this sweep too (a reproduction loads each
// experiment's sweep up to three times, and E3 and E4 share the kitchen).
Sweep LoadSweep(const std::string& path, const SweepOverrides& overrides = {}, WorldCache* worlds = nullptr);

// One trial of a sweep, in the deterministic order (configuration, then repetition).
struct TrialSpec {
  std::size_t index = 0;          // position in that order; shards take index % N == I
  std::size_t configuration = 0;  // into Sweep::configurations
  int repetition = 0;
  std::string id;  // "<variant>/<point>/<repetition>"
  uint64_t seed = 0;
};

std::vector<TrialSpec> ListTrials(const Sweep& sweep);

// The first configuration of `variant` ("" = the sweep's first); ConfigError listing the
// variants when there is none (for commands that look at one trial: render, costmap).
const SweepConfiguration& FindConfiguration(const Sweep& sweep, const std::string& variant);

// "a/0/3" → "a_0_3": trial ids as file names (unique: the last two parts are numbers).
std::string TrialFileStem(const std::string& trial_id);

}  // namespace hrisim
