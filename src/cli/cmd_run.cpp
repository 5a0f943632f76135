// hrisim run: one trial of a scenario → DIR/trials.csv and a summary on stdout.
#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>

#include "cli/commands.h"
#include "common/io.h"
#include "experiments/scenario.h"
#include "experiments/trial.h"
#include "experiments/trials_csv.h"

namespace hrisim {
namespace {

struct RunOptions {
  std::string file;
  std::optional<uint64_t> seed;
  std::string out_dir;
};

void PrintSummary(const TrialResult& r) {
  fmt::print("scenario {}  seed {}  outcome {}  sim time {:.2f} s  steps {}\n", r.scenario, r.seed, r.outcome,
             r.sim_time_s, r.steps);
  for (const AgentResult& a : r.agents)
    fmt::print("  {:<12} {:<11} time to goal {:>7.2f} s  path {:>6.2f} m  stopped {:>6.2f} s  collisions {}\n", a.name,
               a.outcome, a.time_to_goal_s, a.path_length_m, a.stopped_time_s, a.collisions);
  if (!r.message.empty()) fmt::print("  message: {}\n", r.message);
}

int Run(const RunOptions& o) {
  const Scenario s = LoadScenario(o.file);
  const std::string out_dir = o.out_dir.empty() ? "results/" + s.name : o.out_dir;
  const TrialResult r = RunTrial(s, o.seed.value_or(s.seed));
  MakeDirectories(out_dir);
  WriteFileAtomic(out_dir + "/trials.csv", FormatTrialsCsv(s, {{s.name + "-0", "default", {}, r}}));
  PrintSummary(r);
  fmt::print("wrote {}/trials.csv\n", out_dir);
  return r.outcome == "error" ? 1 : 0;
}

}  // namespace

CommandAction AddRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "run one trial of a scenario and write trials.csv");
  run->add_option("scenario", o->file, "scenario YAML file")->required();
  run->add_option("--seed", o->seed, "trial seed (default: the scenario's)");
  run->add_option("--out", o->out_dir, "output directory (default: results/<scenario name>)");
  return [o] { return Run(*o); };
}

}  // namespace hrisim
