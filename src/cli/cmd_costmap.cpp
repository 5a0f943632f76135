// hrisim costmap: the planner's view of one agent at one moment — the cost field, the humans
// with their headings, the planned path and the cells the search expanded. What a researcher
// looks at first when a planner misbehaves.
#include <memory>
#include <optional>
#include <filesystem>
#include <string>

#include <fmt/core.h>

#include "analysis/planner_view.h"
#include "batch/sweep.h"
#include "cli/commands.h"
#include "common/config_error.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

struct CostmapOptions {
  std::string file;
  std::string agent;
  std::string out;
  double at_s = 0.0;
  std::string variant;
  std::optional<uint64_t> seed;
  std::string cost_model;  // default: the agent's controller's
  double cell_size_m = 0.0;
  int pixels_per_cell = 6;
};

int Costmap(const CostmapOptions& o) {
  if (o.at_s < 0) throw ConfigError("--at: time must be >= 0");
  if (o.pixels_per_cell < 1 || o.pixels_per_cell > 32) throw ConfigError("--pixels-per-cell: expected 1..32");
  std::error_code ec;
  if (std::filesystem::is_directory(o.out, ec))
    throw ConfigError(fmt::format("--out: '{}' is a directory; it names the PNG to write", o.out));
  const Sweep sweep = LoadSweep(o.file);
  const SweepConfiguration& config = FindConfiguration(sweep, o.variant);
  const Scenario& s = config.scenario;
  PlannerViewer viewer(s, FindAgent(s, o.agent, o.file), {o.cost_model, o.cell_size_m});
  const uint64_t seed = o.seed.value_or(TrialSeed(s.seed, config.variant, config.point_text, 0));
  Trial trial(s, seed);
  trial.RunUntil(o.at_s);
  const PlannerView view = viewer.Look(trial);
  WritePng(o.out, viewer.Draw(view, o.pixels_per_cell));
  fmt::print("{} at t = {:.2f} s, variant {}, cost model {}: ", o.agent, view.t_s, config.variant, viewer.cost_model());
  if (view.plan.found())
    fmt::print("path {:.2f} m, cost {:.3f}, {} expansions\n", view.plan.length_m, view.plan.cost, view.plan.expansions);
  else
    fmt::print("no path: {}\n", view.plan.failure);
  fmt::print("wrote {}\n", o.out);
  return 0;
}

}  // namespace

CommandAction AddCostmapCommand(CLI::App& app) {
  auto o = std::make_shared<CostmapOptions>();
  CLI::App* c = app.add_subcommand("costmap", "picture of an agent's cost field, plan and search at a moment");
  c->add_option("scenario", o->file, "scenario YAML file")->required();
  c->add_option("--agent", o->agent, "the planning agent")->required();
  c->add_option("--out", o->out, "PNG file to write")->required();
  c->add_option("--at", o->at_s, "simulated time [s]")->check(FiniteIn(0, 1e6));
  c->add_option("--variant", o->variant, "variant of the scenario (default: the first)");
  c->add_option("--seed", o->seed, "trial seed (default: the variant's first trial)")->check(SeedText());
  c->add_option("--cost-model", o->cost_model, "none | static | optimistic | optimistic_predictive | context");
  // The planner's own bounds (cell_size_m of hanp): a tiny cell would allocate a huge grid.
  c->add_option("--cell-size", o->cell_size_m, "grid cell size [m] (default: the agent's)")->check(FiniteIn(0.01, 1.0));
  c->add_option("--pixels-per-cell", o->pixels_per_cell, "image scale");
  return [o] { return Costmap(*o); };
}

}  // namespace hrisim
