// hrisim equivalence: whether a candidate results directory shows the statistics of a reference
// one (analysis/equivalence.h, docs/equivalence.md); writes the report and exits 1 when a test
// fails.
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "analysis/equivalence.h"
#include "cli/commands.h"
#include "common/io.h"

namespace hrisim {
namespace {

struct EquivalenceOptions {
  std::string reference_dir, candidate_dir;
  std::vector<std::string> baselines;
  std::vector<std::string> only;
  std::string out;
  EquivalenceConfig config;
};

int Equivalence(const EquivalenceOptions& o) {
  std::vector<Baseline> baselines;
  for (const std::string& path : o.baselines) baselines.push_back(LoadBaseline(path));  // ConfigError: exit 2
  const std::vector<EquivalenceTest> tests =
      TestEquivalence(o.reference_dir, o.candidate_dir, baselines, o.config, o.only);
  const std::string report = FormatEquivalenceReport(o.reference_dir, o.candidate_dir, o.config, tests);
  if (!o.out.empty()) WriteFileAtomic(o.out, report);
  std::size_t failed = 0;
  for (const EquivalenceTest& t : tests) failed += !t.pass;
  for (const EquivalenceTest& t : tests)
    if (!t.pass)
      fmt::print("FAILED {} {}: {} (reference {:.4g}, candidate {:.4g}, margin ± {:.4g}, p {:.3g}){}\n", t.experiment,
                 t.variant, t.metric, t.ref, t.cand, t.margin, t.p,
                 t.note.empty() ? std::string() : fmt::format("; {}", t.note));
  fmt::print("{} equivalence tests: {} passed, {} failed{}\n", tests.size(), tests.size() - failed, failed,
             o.out.empty() ? std::string() : fmt::format("; report {}", o.out));
  if (tests.empty()) {
    fmt::print("no experiment of the baselines has results in either directory\n");
    return 1;
  }
  return failed > 0 ? 1 : 0;
}

}  // namespace

CommandAction AddEquivalenceCommand(CLI::App& app) {
  auto o = std::make_shared<EquivalenceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "equivalence", "test whether a candidate run shows a reference run's statistics (TOST per metric)");
  cmd->add_option("reference", o->reference_dir, "reference results directory: <experiment>/trials.csv")->required();
  cmd->add_option("candidate", o->candidate_dir, "candidate results directory, the same layout")->required();
  cmd->add_option("--baseline", o->baselines,
                  "baseline YAML whose metrics are tested (repeatable; e.g. baselines/quick.yaml)")
      ->required();
  cmd->add_option("--only", o->only, "experiment ids to test (repeatable; default: all)");
  cmd->add_option("--out", o->out, "write the report (Markdown) here");
  cmd->add_option("--alpha", o->config.alpha, "level of each one-sided test")->check(FiniteIn(1e-6, 0.5));
  cmd->add_option("--margin-sd", o->config.margin_sd, "a mean's margin in pooled standard deviations")
      ->check(FiniteIn(1e-6, 100));
  cmd->add_option("--share-margin", o->config.share_margin, "a share of trials' margin (absolute)")
      ->check(FiniteIn(1e-6, 1));
  return [o] { return Equivalence(*o); };
}

}  // namespace hrisim
