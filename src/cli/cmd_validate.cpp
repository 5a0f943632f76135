// hrisim validate: parse a scenario and compile its world without running anything.
#include <memory>
#include <string>

#include <fmt/core.h>

#include "cli/commands.h"
#include "experiments/scenario.h"

namespace hrisim {

CommandAction AddValidateCommand(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* validate = app.add_subcommand("validate", "check a scenario file without running it");
  validate->add_option("scenario", *file, "scenario YAML file")->required();
  return [file] {
    const Scenario s = LoadScenario(*file);
    fmt::print("{}: ok ({} agents, {} items, world {})\n", *file, s.agents.size(), s.world->items().size(),
               s.world->config().world_file);
    return 0;
  };
}

}  // namespace hrisim
