// The robot-controller family: what proposes (v, omega) at the control rate (the agent enforces
// the limits, agents/robot_agent.h). Chosen by name (`controller: {type: NAME, ...}`); the
// built-in ones are in this folder, one file each, registered in builtin.cpp. A Prepare function
// (the factory) runs once per scenario configuration: it parses and checks the parameters and
// builds what its instances share read-only (an occupancy grid, say); the maker it returns builds
// a fresh instance per trial and is called from several worker threads at once.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "agents/agent.h"

namespace hrisim {

class RobotController {
 public:
  virtual ~RobotController() = default;
  virtual void Reset(Rng& /*rng*/) {}
  virtual void Join(SharedObjects& /*trial*/) {}     // Agent::Join (an in-process driver's slot, in_process.h)
  virtual void Begin(const TrialInfo& /*trial*/) {}  // Agent::Begin
  virtual void End(std::string_view /*outcome*/) {}  // Agent::End
  virtual BaseCommand Compute(const Perception& perception) = 0;
  // Before each physics step, after the base command is written: controllers that move things
  // in the world (grippers holding items, src/tasks/grippers.h) write them here.
  virtual void Actuate(mjData* /*d*/, double /*t_s*/, double /*dt_s*/) {}
  // Agent::Status (its destination unset); `failed` when its planner found no path to its goal
  // for fail_timeout_s (Fig 3.9's failure).
  virtual AgentStatus Status() const = 0;
  // Agent::AppendMetrics: controller-specific metrics (replans, plan changes, ...).
  virtual void AppendMetrics(AgentMetrics* /*out*/) const {}
};

using RobotControllerMaker = std::function<std::unique_ptr<RobotController>()>;
using RobotControllerFactory =
    std::function<RobotControllerMaker(const ConfigNode& params, const AgentContext& context)>;

}  // namespace hrisim
