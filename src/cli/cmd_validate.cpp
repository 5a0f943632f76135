// hrisim validate: parse a scenario or sweep (every variant and sweep point) and compile its
// worlds without running anything; the same overrides and messages as `hrisim run`.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "cli/commands.h"
#include "batch/sweep.h"

namespace hrisim {

CommandAction AddValidateCommand(CLI::App& app) {
  struct Options {
    std::string file;
    std::vector<std::string> sets;
    std::vector<std::string> variants;
    std::optional<int> trials;
    std::optional<uint64_t> seed;
  };
  auto o = std::make_shared<Options>();
  CLI::App* validate = app.add_subcommand("validate", "check a scenario or sweep file without running it");
  validate->add_option("scenario", o->file, "scenario or sweep YAML file")->required();
  validate->add_option("--set", o->sets, "override PATH=VALUE, as for run; repeatable")->allow_extra_args(false);
  validate->add_option("--add-variant", o->variants, "add a variant NAME=PATH=VALUE[,...], as for run; repeatable")
      ->allow_extra_args(false);
  validate->add_option("--trials", o->trials, "repetitions per configuration, as for run");
  validate->add_option("--seed", o->seed, "the scenario's seed, as for run")->check(SeedText());
  return [o] {
    const Sweep sweep = LoadSweep(o->file, {o->sets, o->trials, o->seed, false, o->variants, ConfigurationProgress()});
    const Scenario& s = sweep.configurations.front().scenario;
    fmt::print("{}: ok ({} agents, {} items, world {}; {} configurations × {} trials = {} trials, hash {})\n", o->file,
               s.agents.size(), s.world->items().size(), s.world->config().world_file, sweep.configurations.size(),
               sweep.trials, sweep.configurations.size() * sweep.trials, sweep.configuration_hash);
    if (sweep.configurations.size() > 1)
      for (const SweepConfiguration& c : sweep.configurations)
        fmt::print("  {}/{}{}{}\n", c.variant, c.point, c.point_text.empty() ? "" : "  ", c.point_text);
    return 0;
  };
}

}  // namespace hrisim
