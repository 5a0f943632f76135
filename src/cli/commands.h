// One file per subcommand. Each Add*Command registers its options on `app` and returns the
// action to run when that subcommand was chosen. Actions throw ConfigError for bad input.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "common/config.h"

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

// The check of every seed option: digits only, 0 to 2^64 − 1, as `seed:` in a scenario file
// (ConfigNode::AsUint64). CLI11's conversion to uint64_t reads "-1" as 2^64 − 1.
inline CLI::Validator SeedText() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        uint64_t v = 0;
        return ParseUint64Text(text, &v) ? ""
                                         : fmt::format("expected an integer from 0 to {}, got '{}'", UINT64_MAX, text);
      },
      "INTEGER in [0, 2^64-1]");
}

// Progress of parsing a sweep's configurations on stderr (SweepOverrides::progress): nothing
// for the first second, then a line a second, and the last one.
inline std::function<void(std::size_t, std::size_t)> ConfigurationProgress() {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto next = std::make_shared<Clock::time_point>(start + std::chrono::seconds(1));
  return [start, next](std::size_t parsed, std::size_t total) {
    const auto now = Clock::now();
    if (now < *next && !(parsed == total && *next > start + std::chrono::seconds(1))) return;
    *next = now + std::chrono::seconds(1);
    std::fprintf(stderr, "parsed %zu of %zu configurations (%.0f s)\n", parsed, total,
                 std::chrono::duration<double>(now - start).count());
  };
}

CommandAction AddRunCommand(CLI::App& app);
CommandAction AddRenderCommand(CLI::App& app);
CommandAction AddValidateCommand(CLI::App& app);
CommandAction AddMergeCommand(CLI::App& app);
CommandAction AddCostmapCommand(CLI::App& app);
CommandAction AddReproduceCommand(CLI::App& app);
CommandAction AddCheckCommand(CLI::App& app);
CommandAction AddEquivalenceCommand(CLI::App& app);
CommandAction AddListCommand(CLI::App& app);
CommandAction AddViewCommand(CLI::App& app);
CommandAction AddImportRecordingCommand(CLI::App& app);
CommandAction AddScoreHumansCommand(CLI::App& app);

// Writes DIR/index.html (the results browser) and says so; run and reproduce call it too.
int WriteViewAndSay(const std::string& dir);

}  // namespace hrisim
