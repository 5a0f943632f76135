// One fuzz input through one of hrisim's parsers (issues #11, #30): the first byte picks the
// parser, the rest is its text. The contract: it parses, or it throws ConfigError (the
// documented bad input error, exit 2) — for a planner's reply, std::runtime_error (the trial's
// documented `error`); anything else (another exception, a crash, a hang, memory beyond the
// cap) is a finding. Shared by the libFuzzer target (scripts/fuzz.sh) and the bounded
// seeded-mutation test that ctest runs (tests/test_fuzz_parsers.cpp).
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "agents/robot_controllers/foreign_controller.h"
#include "analysis/check.h"
#include "batch/sweep.h"
#include "common/config.h"
#include "common/config_error.h"
#include "recordings/recording.h"
#include "results/csv_table.h"

namespace hrisim::fuzz {

enum class Target : uint8_t {
  kSweepFile,
  kOverride,
  kBaseline,
  kTrialsCsv,
  kPlannerReply,
  kPluginReply,
  kRecording,
  kCount
};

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
    case Target::kPlannerReply:
      return "external planner's reply";
    case Target::kPluginReply:
      return "plugin's reply";
    case Target::kRecording:
      return "recording (obsmat.txt)";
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
      case Target::kPlannerReply:
        try {
          ForeignReply r = ParseStepReplyLine(text);
          CheckForeignReply(&r, Vec2(1, 2));
        } catch (const std::runtime_error&) {
          // a malformed or refused reply: the trial ends as `error`
        }
        break;
      case Target::kPluginReply: {
        // The bytes as a plugin's command (include/hrisim_planner.h): its kind, (v, ω), then
        // path points, through the checks every reply passes.
        std::vector<double> v((text.size() + 7) / 8, 0.0);
        std::memcpy(v.data(), text.data(), text.size());
        ForeignReply r;
        r.has_path = !text.empty() && (text[0] & 1);
        if (v.size() > 1) r.v_mps = v[1];
        if (v.size() > 2) r.omega_radps = v[2];
        for (std::size_t k = 1; r.has_path && k + 1 < v.size(); k += 2) r.path_m.emplace_back(v[k], v[k + 1]);
        try {
          CheckForeignReply(&r, Vec2(1, 2));
        } catch (const std::runtime_error&) {
        }
        break;
      }
      case Target::kRecording: {
        const std::string scene = dir + "/scene";
        ::mkdir(scene.c_str(), 0755);
        std::ofstream(scene + "/obsmat.txt", std::ios::binary | std::ios::trunc) << text;
        LoadRecording(scene);
        break;
      }
      default:
        break;
    }
  } catch (const ConfigError&) {
    // documented bad input
  }
}

}  // namespace hrisim::fuzz
