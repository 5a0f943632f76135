// hrisim list [FAMILY...]: every registered name per plugin family, with a one-line description
// and its parameters (default, unit), from the same declarations the parsers read
// (docs/architecture.md).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "agents/components.h"
#include "cli/commands.h"
#include "common/config_error.h"

namespace hrisim {
CommandAction AddListCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> families;
    bool names_only = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* list = app.add_subcommand("list",
                                      "registered controllers, behaviours, planners, cost models, "
                                      "velocity modes and action selectors, with their parameters");
  list->add_option("families", o->families,
                   "robot_controllers, human_behaviours, global_planners, cost_models, velocity_modes, "
                   "action_selectors (default: all)");
  list->add_flag("--names", o->names_only, "only the names, one per line");
  return [o] {
    const std::vector<FamilyListing> all = ListFamilies();
    for (const std::string& want : o->families) {
      if (std::none_of(all.begin(), all.end(), [&](const FamilyListing& f) { return f.key == want; })) {
        std::string known;
        for (const auto& f : all) known += (known.empty() ? "" : ", ") + f.key;
        throw ConfigError(fmt::format("list: unknown family '{}'; known: {}", want, known));
      }
    }
    std::vector<FamilyListing> chosen;
    for (const FamilyListing& f : all)
      if (o->families.empty() || std::find(o->families.begin(), o->families.end(), f.key) != o->families.end())
        chosen.push_back(f);
    fmt::print("{}", FormatFamilies(chosen, o->names_only));
    return 0;
  };
}

}  // namespace hrisim
