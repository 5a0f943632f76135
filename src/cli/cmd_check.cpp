// hrisim check: compares a results directory (one folder per scenario with its trials.csv, as
// `hrisim reproduce` or `hrisim run --out DIR/<scenario>` write them) with a baseline file and
// exits 1 naming every check that failed (experiments/check.h).
#include <memory>
#include <string>

#include <fmt/core.h>

#include "cli/commands.h"
#include "analysis/check.h"

namespace hrisim {
namespace {

struct CheckCommandOptions {
  std::string results_dir;
  std::string baseline;
};

int Check(const CheckCommandOptions& o) {
  const Baseline baseline = LoadBaseline(o.baseline);  // bad files: ConfigError, exit 2
  const std::vector<CheckResult> results = EvaluateBaseline(baseline, o.results_dir);
  fmt::print("{} against {}\n{}", o.results_dir, o.baseline, FormatCheckReport(results));
  for (const CheckResult& r : results)
    if (!r.pass) return 1;
  return 0;
}

}  // namespace

CommandAction AddCheckCommand(CLI::App& app) {
  auto o = std::make_shared<CheckCommandOptions>();
  CLI::App* cmd =
      app.add_subcommand("check", "check trial metrics of a results directory against a baseline (CI regression)");
  cmd->add_option("results", o->results_dir, "results directory: <scenario>/trials.csv per scenario")->required();
  cmd->add_option("--baseline", o->baseline, "baseline YAML (bands, rates, orderings per scenario)")->required();
  return [o] { return Check(*o); };
}

}  // namespace hrisim
