// Scenario files (YAML): the world, the agents with their starts, goals, controllers or
// scripts, the items, timing and seed. Every section parses into a plain struct with
// documented defaults; every error names file:line:column and what was expected.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "common/config.h"
#include "common/periodic.h"
#include "sim/reference_path.h"
#include "world/integrator.h"
#include "world/world.h"

namespace hrisim {

struct TimingConfig {
  double physics_dt_s = 0.002;        // MuJoCo step; the wheeled B21 is stable at 2 ms (implicit)
  double control_rate_hz = 20.0;      // default rate of every agent's Control()
  double timeout_s = 180.0;           // trial ends with outcome "timeout"
  double deadlock_window_s = 30.0;    // "deadlock" when no robot with an open goal moved ...
  double deadlock_progress_m = 0.05;  // ... more than this within the window (docs/models.md#metrics)
  double stop_speed_mps = 0.02;       // v_stop: below it a robot counts as stopped (docs/models.md#metrics)
  double record_period_s = 0.1;       // trajectory sample period when recording
  // Each agent's control loop (its local planner) runs on its own clock: its first tick falls
  // U[0, period) after the trial's start instead of on the common tick, as independently
  // started processes do ("natural dithering in ... the local planner", §3.3.1;
  // docs/models.md#dithering). Off: every agent acts on the same ticks.
  bool control_phase_jitter = false;
  // Items at rest on their support are frozen until something comes near (world/sleep.h,
  // docs/architecture.md "Sleeping items"): the same trials at a fraction of the contact cost.
  bool sleeping_items = true;
  // The physics integrator (world/integrator.h, docs/architecture.md "Integrators"): model keeps
  // the world file's <option integrator> (implicit in hrisim's worlds); implicitfast drops the
  // Coriolis derivatives that make 2.2.2's implicit expensive, keeping the servos implicit.
  Integrator integrator = Integrator::kModel;
  // Which pairs' smallest centre distance a trial keeps (AgentResult::min_distance_m,
  // docs/metrics.md#pair-distances). kAll: every pair, measured on every physics step (n²/2
  // pairs a step). kRobots: only pairs with a robot in them; a pair of two people reads NaN. kAuto:
  // kAll up to kPairColumnsMaxHumans people, kRobots beyond, where trials.csv writes no
  // person-to-person column (docs/crowds.md#columns), so no reported value changes. Radius
  // overlaps are counted for every pair in every mode.
  enum class PairDistances { kAuto, kAll, kRobots };
  PairDistances pair_distances = PairDistances::kAuto;
  // Beyond kPairColumnsMaxHumans people, people far from every robot and item leave MuJoCo's
  // collision pass until something comes near (world/person_culling.h): the same contacts at a
  // fraction of the broad phase's cost. False: every person in every pass.
  bool cull_distant_people = true;
};

// Beyond this many people a trial's row gives per-person and per-pair columns up for the
// crowd's aggregates (results/crowd_columns.h, docs/crowds.md#columns).
inline constexpr std::size_t kPairColumnsMaxHumans = 4;

enum class AgentKind { kRobot, kHuman };

struct AgentConfig {
  std::string name;
  AgentKind kind = AgentKind::kRobot;
  std::vector<Pose2> goals;
  double control_rate_hz = 20.0;
  ConfigNode node;  // the agent's whole map
  // Non-empty when the static grid proves a goal of this robot unreachable from its start: the
  // trial then ends at once with outcome no_path and this message (docs/architecture.md#trial-outcomes).
  std::string unreachable;
  std::function<std::unique_ptr<Agent>()> make;  // prepared once at load, called per trial
  // A person whose positions are given, not chosen by a model (HumanBehaviour::prescribed: a
  // script, a recording): placement checks leave it alone (docs/crowds.md#placement).
  bool prescribed = false;
  // The shortest collision-free path through its goals (or its behaviour's destination) in the
  // static map, for path efficiency, SPL and path irregularity (docs/metrics.md#efficiency).
  ReferencePath reference;
  // The grid that reference was searched on; kept for robots with goals, whose freezing check
  // plans on it (sim/freezing.h, docs/metrics.md#freezing).
  std::shared_ptr<const OccupancyGrid> path_grid;
};

struct Scenario {
  std::string file;
  std::string name;
  uint64_t seed = 1;
  TimingConfig timing;
  std::vector<AgentConfig> agents;  // same order as world->agents()
  std::shared_ptr<const World> world;
  // `counterfactual:` (docs/metrics.md#counterfactual): every trial is paired with the same
  // seed's trial of this configuration without the agents in counterfactual_removed (default
  // every robot); null when off.
  std::vector<std::string> counterfactual_removed;
  std::shared_ptr<const Scenario> counterfactual;
  // `crowd_model:` (docs/scenario-format.md#top-level): every person whose behaviour is a crowd
  // model (kCrowdModelBehaviours) walks by this one instead, with the keys as written; "" keeps each
  // person's own.
  std::string crowd_model;
  // `periodic:` (docs/scenario-format.md#periodic): the band in which crowd members wrap round
  // and see each other across the seam; off when absent.
  PeriodicBand periodic;
  bool Removed(const std::string& agent) const;
};

// Parses and validates (builds the world and every agent once), with the files it extends
// (sim/scenario_tree.h). Throws ConfigError.
Scenario LoadScenario(const std::string& path);
// With a cache, configurations that compose the same model share one compiled World.
Scenario ParseScenario(const ConfigNode& root, const std::string& base_dir, WorldCache* cache = nullptr);

// Fresh agents for one trial, in the world's order. Thread-safe. They join `trial_objects`
// (the trial's shared objects, Agent::Join) when given, e.g. seeded by an in-process driver
// (agents/robot_controllers/in_process.h), else a fresh store.
std::vector<std::unique_ptr<Agent>> BuildAgents(const Scenario& scenario, SharedObjects* trial_objects = nullptr);

}  // namespace hrisim
