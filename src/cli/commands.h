// One file per subcommand. Each Add*Command registers its options on `app` and returns the
// action to run when that subcommand was chosen. Actions throw ConfigError for bad input.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

namespace hrisim {

using CommandAction = std::function<int()>;

constexpr int kExitBadInput = 2;

// The one check of every floating-point option: a finite number in [lo, hi]. CLI11's Range
// lets NaN through (every comparison with NaN is false), so options use this instead.
inline CLI::Validator FiniteIn(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !(v >= lo && v <= hi))
          return fmt::format("expected a number from {} to {}, got '{}'", lo, hi, text);
        return "";
      },
      fmt::format("NUMBER in [{}, {}]", lo, hi));
}

CommandAction AddRunCommand(CLI::App& app);
CommandAction AddRenderCommand(CLI::App& app);
CommandAction AddValidateCommand(CLI::App& app);
CommandAction AddMergeCommand(CLI::App& app);
CommandAction AddCostmapCommand(CLI::App& app);
CommandAction AddReproduceCommand(CLI::App& app);
CommandAction AddCheckCommand(CLI::App& app);
CommandAction AddListCommand(CLI::App& app);
CommandAction AddViewCommand(CLI::App& app);
CommandAction AddImportRecordingCommand(CLI::App& app);
CommandAction AddScoreHumansCommand(CLI::App& app);

// Writes DIR/index.html (the results browser) and says so; run and reproduce call it too.
int WriteViewAndSay(const std::string& dir);

}  // namespace hrisim
