// One fuzz input through one of hrisim's parsers (issue #11): the first byte picks the parser,
// the rest is its text. The contract: it parses, or it throws ConfigError (the documented bad
// input error, exit 2); anything else (another exception, a crash, a hang, memory beyond the
// cap) is a finding. Shared by the libFuzzer target (scripts/fuzz.sh) and the bounded
// seeded-mutation test that ctest runs (tests/test_fuzz_parsers.cpp).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "analysis/check.h"
#include "batch/sweep.h"
#include "common/config.h"
#include "common/config_error.h"
#include "results/csv_table.h"

namespace hrisim::fuzz {

enum class Target : uint8_t { kSweepFile, kOverride, kBaseline, kTrialsCsv, kCount };

inline const char* TargetName(Target t) {
  switch (t) {
    case Target::kSweepFile:
      return "scenario/sweep file";
    case Target::kOverride:
      return "--set override";
    case Target::kBaseline:
      return "baseline";
    case Target::kTrialsCsv:
      return "trials.csv";
    default:
      return "?";
  }
}

// `dir` holds the scratch scenario file; `worlds` is models/worlds (the scenario's `world:`
// key is resolved against the scratch file's folder, so inputs name it as $W/...).
inline void ParseOne(Target target, const std::string& text, const std::string& dir, const std::string& worlds) {
  const std::string path = dir + "/fuzz.yaml";
  auto write = [&](const std::string& body) {
    std::string b = body;
    for (std::size_t p = b.find("$W"); p != std::string::npos; p = b.find("$W", p + worlds.size()))
      b.replace(p, 2, worlds);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << b;
  };
  try {
    switch (target) {
      case Target::kSweepFile:
        write(text);
        LoadSweep(path);
        break;
      case Target::kOverride: {
        write(
            "world: $W/crossing_room.xml\ntiming: {timeout_s: 1}\nagents:\n"
            "  - {name: robot, kind: robot, start: robot_start, goal: robot_goal, controller: {type: go_to_goal}}\n");
        SweepOverrides o;
        o.sets.push_back(text);
        LoadSweep(path, o);
        break;
      }
      case Target::kBaseline:
        ParseBaseline(ParseYamlString(text, "fuzz-baseline.yaml"));
        break;
      case Target::kTrialsCsv:
        ParseCsv(text, "fuzz-trials.csv");
        break;
      default:
        break;
    }
  } catch (const ConfigError&) {
    // documented bad input
  }
}

}  // namespace hrisim::fuzz
