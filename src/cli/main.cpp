// hrisim command-line front end. Exit status: 0 success, 1 a trial failed to run, 2 bad input.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "common/config.h"
#include "common/io.h"
#include "experiments/scenario.h"
#include "experiments/trial.h"
#include "experiments/trials_csv.h"
#include "render/renderer.h"
#include "world/mujoco_errors.h"

namespace hrisim {
namespace {

constexpr int kExitBadInput = 2;

void PrintSummary(const TrialResult& r) {
  fmt::print("scenario {}  seed {}  outcome {}  sim time {:.2f} s  steps {}\n", r.scenario, r.seed, r.outcome,
             r.sim_time_s, r.steps);
  for (const AgentResult& a : r.agents)
    fmt::print("  {:<12} {:<11} time to goal {:>7.2f} s  path {:>6.2f} m  stopped {:>6.2f} s  collisions {}\n", a.name,
               a.outcome, a.time_to_goal_s, a.path_length_m, a.stopped_time_s, a.collisions);
  if (!r.message.empty()) fmt::print("  message: {}\n", r.message);
}

int Run(const std::string& file, const std::optional<uint64_t>& seed, std::string out_dir) {
  const Scenario s = LoadScenario(file);
  if (out_dir.empty()) out_dir = "results/" + s.name;
  const TrialResult r = RunTrial(s, seed.value_or(s.seed));
  MakeDirectories(out_dir);
  WriteFileAtomic(out_dir + "/trials.csv", FormatTrialsCsv(s, {{s.name + "-0", "default", {}, r}}));
  PrintSummary(r);
  fmt::print("wrote {}/trials.csv\n", out_dir);
  return r.outcome == "error" ? 1 : 0;
}

int Render(const std::string& file, const std::optional<uint64_t>& seed, const std::string& out, double at_s,
           const std::string& camera_name, int width, int height) {
  CameraView camera;
  if (!ParseCameraView(camera_name, &camera))
    throw ConfigError(fmt::format("--camera: unknown view '{}'; expected top or perspective", camera_name));
  if (width < 16 || height < 16 || width > 4096 || height > 4096)
    throw ConfigError(fmt::format("--size: {}x{} is outside 16..4096 pixels", width, height));
  if (at_s < 0) throw ConfigError("--at: time must be >= 0");
  const std::string dir = std::filesystem::path(out).parent_path().string();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw ConfigError(fmt::format("--out: directory '{}' does not exist", dir));
  const Scenario s = LoadScenario(file);
  TrialOptions options;
  options.record_trajectory = true;
  Trial trial(s, seed.value_or(s.seed), options);
  trial.RunUntil(at_s);
  // Each agent's trajectory so far, drawn on the floor.
  const TrialResult r = trial.Result();
  std::vector<Polyline2> lines(s.agents.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool human = s.agents[i].kind == AgentKind::kHuman;
    const float rgba[4] = {human ? 0.1f : 0.9f, human ? 0.3f : 0.2f, human ? 0.9f : 0.1f, 1.0f};
    std::copy(rgba, rgba + 4, lines[i].rgba);
    for (const TrajectorySample& t : r.trajectory) lines[i].points_m.push_back(t.poses[i].position());
  }
  Renderer renderer(s.world->model(), width, height);
  WritePng(out, renderer.Render(trial.data(), camera, lines));
  fmt::print("wrote {} ({}x{}, t = {:.2f} s)\n", out, width, height, trial.time_s());
  return 0;
}

int Validate(const std::string& file) {
  const Scenario s = LoadScenario(file);
  fmt::print("{}: ok ({} agents, {} items, world {})\n", file, s.agents.size(), s.world->items().size(),
             s.world->config().world_file);
  return 0;
}

}  // namespace
}  // namespace hrisim

int main(int argc, char** argv) {
  using namespace hrisim;
  InstallMujocoHandlers();
  CLI::App app{"hrisim: batch experiments for human-aware robot planning on MuJoCo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("hrisim ") + HRISIM_VERSION + " (MuJoCo " + mj_versionString() + ")");

  std::string file, out;
  std::optional<uint64_t> seed;
  CLI::App* run = app.add_subcommand("run", "run one trial of a scenario and write trials.csv");
  run->add_option("scenario", file, "scenario YAML file")->required();
  run->add_option("--seed", seed, "trial seed (default: the scenario's)");
  run->add_option("--out", out, "output directory (default: results/<scenario name>)");

  double at_s = 0.0;
  std::string camera = "top";
  int width = 640, height = 480;
  CLI::App* render = app.add_subcommand("render", "render a scenario off-screen (OSMesa) to a PNG");
  render->add_option("scenario", file, "scenario YAML file")->required();
  render->add_option("--out", out, "PNG file to write")->required();
  render->add_option("--at", at_s, "simulated time to render at [s]");
  render->add_option("--camera", camera, "top | perspective");
  render->add_option("--width", width, "image width [px]");
  render->add_option("--height", height, "image height [px]");
  render->add_option("--seed", seed, "trial seed (default: the scenario's)");

  CLI::App* validate = app.add_subcommand("validate", "check a scenario file without running it");
  validate->add_option("scenario", file, "scenario YAML file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*run) return Run(file, seed, out);
    if (*render) return Render(file, seed, out, at_s, camera, width, height);
    if (*validate) return Validate(file);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
