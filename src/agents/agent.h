// Agents behind one small interface (docs/architecture.md): robots turn (v, omega) commands into servo
// targets, humans place their kinematic body. The trial calls Control() at the agent's own
// rate and Actuate() before every physics step.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/config.h"
#include "common/periodic.h"
#include "common/rng.h"
#include "common/shared_objects.h"
#include "common/types.h"
#include "world/world.h"

namespace hrisim {

// What an agent perceives of one agent (ground truth unless noise is configured).
struct AgentView {
  Pose2 pose;
  Vec2 velocity_mps = Vec2::Zero();
  double radius_m = 0.0;
  bool is_human = false;
  // The scenario's group it walks with (Agent::group_name, numbered by the trial in the order
  // the names first appear); -1 alone or absent. Crowd models walk with perceived mates
  // (Moussaïd et al. 2010, docs/crowds.md#groups).
  int group = -1;
};

struct Perception {
  double t_s = 0.0;
  int self = -1;                  // index of the perceiving agent in `agents`
  std::vector<AgentView> agents;  // all agents, in the world's order
};

// Which trial is starting, for controllers that tell an outside planner
// (agents/robot_controllers/foreign_controller.h).
struct TrialInfo {
  std::string scenario;
  uint64_t seed = 0;  // the trial's seed (each agent's own stream is drawn from it and its name)
};

struct BaseCommand {
  double v_mps = 0.0;
  double omega_radps = 0.0;
};

// What a planner from outside says it intends (docs/external-planners.md#intent): the path it
// means to take, where it predicts the others go, a short text. Drawn by the replay and kept
// in the time series; it never drives the robot.
struct AgentIntent {
  std::vector<Vec2> path_m;
  std::vector<std::vector<Vec2>> predictions_m;  // one track per predicted agent
  std::string text;
  bool operator==(const AgentIntent& o) const {
    return path_m == o.path_m && predictions_m == o.predictions_m && text == o.text;
  }
};

// An agent's status at one moment (RobotController::Status and HumanBehaviour::Status fill
// it; RobotAgent and HumanAgent hand it on).
struct AgentStatus {
  bool has_goal = false;
  bool done = false;    // reached its last goal / finished its script
  bool failed = false;  // gave up: no path to its goal for fail_timeout_s (trial outcome no_path, Fig 3.9)
  // False while the agent is out of the world (a replayed person before its first recorded
  // sample and after its last, docs/recordings.md#absent-people): its body is parked far away,
  // and the trial gives it no velocity, path length or distances to others.
  bool present = true;
  // The plan being followed, if the agent plans (renders, time series), and its id (-1 without
  // one; it changes with every adopted plan). Owned by the agent, valid until it next acts.
  const std::vector<Vec2>* plan = nullptr;
  int plan_id = -1;
  // The intent it last declared, if it declares one, and its id (-1 without one; it changes with
  // every different intent). Owned by the agent, valid until it next acts.
  const AgentIntent* intent = nullptr;
  int intent_id = -1;
  const char* state = "";           // a state name (a static string); "" without one
  const char* velocity_phase = "";  // the velocity mode's phase (cruise / brake / wait / restart, Fig 3.26)
  // The agent (index in the world) whose conflict this one waits for; −1 when it waits for none
  // (a trial's outcome message names it, docs/metrics.md#outcome-messages).
  int waiting_for = -1;
  // Where a human ends up, when known (crossing metrics, docs/metrics.md).
  std::optional<Vec2> destination = std::nullopt;
};

// An agent's own metrics at the end of a trial: numbers and text (a task's sequence of
// locations, its class), each in the order the agent appends them.
struct AgentMetrics {
  std::vector<std::pair<std::string, double>> values;
  std::vector<std::pair<std::string, std::string>> text;
};

class Agent {
 public:
  virtual ~Agent() = default;
  // At trial start; draws this agent's trial-to-trial variation from the trial's generator.
  virtual void Reset(Rng& rng) = 0;
  // After Reset, and when the trial has ended (its outcome's name): controllers that drive an
  // outside planner tell it (docs/external-planners.md); others ignore both.
  virtual void Begin(const TrialInfo& /*trial*/) {}
  virtual void End(std::string_view /*outcome*/) {}
  // Once, before Reset: the trial's shared objects (a crowd its pedestrians step together in).
  virtual void Join(SharedObjects& /*trial*/) {}
  virtual void Control(const Perception& perception) = 0;
  // Before each physics step; t_s is the time at the end of that step.
  virtual void Actuate(mjData* d, double t_s, double dt_s) = 0;
  virtual double control_period_s() const = 0;
  // What the agent is doing now, in one call: the trial reads it every step (goals, the
  // outcome) and every record period (the time series). Cheap and allocation-free.
  virtual AgentStatus Status() const = 0;
  // Behaviour-specific metrics (replans, plan changes, a task's sequence of locations, ...):
  // the same names in every trial, fresh agents included (trials.csv's columns).
  virtual void AppendMetrics(AgentMetrics* /*out*/) const {}
  // The scenario-level name of the group it walks with ("" alone; AgentView::group).
  virtual std::string group_name() const { return {}; }
};

// What a factory needs to build an agent; goals and points already resolved from sites.
struct AgentContext {
  const World* world = nullptr;
  int index = -1;  // this agent's index in world->agents()
  Pose2 start;
  std::vector<Pose2> goals;
  double control_rate_hz = 20.0;                // the scenario's default, overridable per agent
  double radius_m = kB21Radius_m;               // the agent's footprint
  double max_speed_mps = kDefaultMaxSpeed_mps;  // robots: from their limits
  double max_accel_mps2 = kDefaultMaxAccel_mps2;
  double max_turn_rate_radps = 1.0;  // robots: RobotLimits' defaults unless the scenario sets them
  double max_turn_accel_radps2 = 2.0;
  // Turns a scenario point ([x, y] or a site name) into world coordinates.
  std::function<Vec2(const ConfigNode&)> resolve_point;
  // The scenario's periodic band (crowd members wrap round in it), off by default.
  PeriodicBand periodic;
  // Read-only data the factories of one configuration share (built once, e.g. wall segments);
  // may be null.
  SharedObjects* prepared = nullptr;
};

}  // namespace hrisim
