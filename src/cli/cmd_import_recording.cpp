// hrisim import-recording: a recorded scene (models/recordings/<scene>/) as an hrisim world and
// scenario, written to OUT/world.xml and OUT/scenario.yaml and then validated as `hrisim
// validate` would (docs/recordings.md#import).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "batch/sweep.h"
#include "cli/commands.h"
#include "common/config_error.h"
#include "common/data_dir.h"
#include "common/io.h"
#include "recordings/import.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

// `to` as the scenario in `from_dir` names it: relative when both are on one tree, else absolute.
std::string PathFrom(const fs::path& from_dir, const fs::path& to) {
  std::error_code ec;
  const fs::path abs_to = fs::weakly_canonical(to, ec);
  const fs::path rel = fs::relative(abs_to, fs::weakly_canonical(from_dir, ec), ec);
  return ec || rel.empty() ? abs_to.string() : rel.string();
}

std::optional<Vec2> Point(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  return Vec2(v[0], v[1]);
}

}  // namespace

CommandAction AddImportRecordingCommand(CLI::App& app) {
  struct Options {
    std::string dir, out, people = "replay", controller = "hanp", name;
    std::vector<double> window, start, goal;
    double resample_s = kRecordingSamplePeriod_s;
    bool overwrite = false, no_validate = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("import-recording",
                                     "turn a recorded scene (models/recordings/<scene>) into a world and a scenario");
  cmd->add_option("dir", o->dir, "scene folder with obsmat.txt (groups.txt, destinations.txt, map.xml)")->required();
  cmd->add_option("--out", o->out, "folder to write world.xml and scenario.yaml into")->required();
  cmd->add_option("--window", o->window, "T0 T1: the part of the recording, seconds from its first frame")
      ->expected(2)
      ->check(FiniteIn(0, 1e6));
  cmd->add_option("--people", o->people,
                  "replay (default: behaviour replay, each person present only during its track) | script (waypoints)");
  cmd->add_option("--controller", o->controller, "the robot's: hanp (ContextCost) | go_to_goal");
  cmd->add_option("--robot-start", o->start, "X Y: the robot's start [m] (default: across the main flow)")
      ->expected(2)
      ->check(FiniteIn(-1e5, 1e5));
  cmd->add_option("--robot-goal", o->goal, "X Y: the robot's goal [m] (default: across the main flow)")
      ->expected(2)
      ->check(FiniteIn(-1e5, 1e5));
  cmd->add_option("--name", o->name, "scenario name (default: the scene's, with the window)");
  cmd->add_option("--resample", o->resample_s, "script waypoint period [s] (default 0.4, the annotation period)")
      ->check(FiniteIn(0.01, 60));
  cmd->add_flag("--overwrite", o->overwrite, "replace world.xml and scenario.yaml in --out");
  cmd->add_flag("--no-validate", o->no_validate, "do not parse and compile the written scenario");
  return [o] {
    ImportOptions io;
    if (o->people == "script")
      io.people = ImportedPeople::kScript;
    else if (o->people == "replay")
      io.people = ImportedPeople::kReplay;
    else
      throw ConfigError(fmt::format("--people: unknown '{}'; expected script or replay", o->people));
    io.controller = o->controller;
    io.name = o->name;
    io.resample_period_s = o->resample_s;
    if (!o->window.empty()) {
      if (!(o->window[1] > o->window[0]))
        throw ConfigError(fmt::format("--window: T1 ({}) must be after T0 ({})", o->window[1], o->window[0]));
      io.t0_s = o->window[0];
      io.t1_s = o->window[1];
    }
    io.robot_start_m = Point(o->start);
    io.robot_goal_m = Point(o->goal);
    const fs::path out(o->out);
    if (fs::exists(out) && !fs::is_directory(out))
      throw ConfigError(fmt::format("--out: '{}' is an existing file, not a folder", o->out));
    const fs::path world = out / "world.xml", scenario = out / "scenario.yaml";
    if (!o->overwrite)
      for (const fs::path& f : {world, scenario})
        if (fs::exists(f))
          throw ConfigError(fmt::format("--out: '{}' exists; give --overwrite to replace it", f.string()));
    const Recording rec = LoadRecording(o->dir);
    MakeDirectories(o->out);
    io.recording_path = PathFrom(out, o->dir);
    io.models_dir = PathFrom(out, fs::path(DataDir()) / "models");
    const ImportedScene scene = ImportRecording(rec, io);
    WriteFileAtomic(world.string(), scene.world_xml);
    WriteFileAtomic(scenario.string(), scene.scenario_yaml);
    fmt::print(
        "wrote {} and {}: scene {}, window [{:.1f}, {:.1f}] s, {} people ({}), {} walls, {} pillars; robot ({:.2f}, "
        "{:.2f}) -> ({:.2f}, {:.2f}) across the main flow ({:.2f}, {:.2f})\n",
        world.string(), scenario.string(), rec.name, scene.t0_s, scene.t1_s, scene.people, o->people,
        rec.obstacles.size(), rec.pillars.size(), scene.robot_start_m.x(), scene.robot_start_m.y(),
        scene.robot_goal_m.x(), scene.robot_goal_m.y(), scene.main_flow.x(), scene.main_flow.y());
    if (!o->no_validate) {
      const Sweep sweep = LoadSweep(scenario.string(), {});
      fmt::print("{}: ok ({} agents, world compiles)\n", scenario.string(),
                 sweep.configurations.front().scenario.agents.size());
    }
    return 0;
  };
}

}  // namespace hrisim
