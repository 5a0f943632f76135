// The human-behaviour family: what decides where a human's kinematic body is at every physics
// step (docs/models.md#human-body). Chosen by name (`behaviour: {type: NAME, ...}`); the built-in
// ones are in this folder, one file each, registered in builtin.cpp. A Prepare function (the
// factory) runs once per scenario configuration: it parses and checks the parameters and builds
// what its instances share read-only; the maker it returns builds a fresh instance per trial and
// is called from several worker threads at once.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agents/agent.h"

namespace hrisim {

class HumanBehaviour {
 public:
  virtual ~HumanBehaviour() = default;
  virtual void Reset(Rng& /*rng*/) {}
  // Once, before Reset: the trial's shared objects (agents/crowd.h joins its crowd here).
  virtual void Join(SharedObjects& /*trial*/) {}
  // At the control rate; reactive behaviours read the others here.
  virtual void Observe(const Perception& /*perception*/) {}
  // Every physics step, with non-decreasing t_s.
  virtual Pose2 PoseAt(double t_s, double dt_s) = 0;
  // Agent::Status: with its destination when known (crossing metrics); no plan.
  virtual AgentStatus Status() const = 0;
  virtual void AppendMetrics(AgentMetrics* /*out*/) const {}  // Agent::AppendMetrics
  // True when the positions are given rather than chosen by a model (a script, a recording):
  // recorded people walk closer to each other than two model bodies and through imported
  // obstacle lines, which is data, not a placement error, so the scenario's placement checks
  // leave such a person alone (docs/crowds.md#placement).
  virtual bool prescribed() const { return false; }
  virtual std::string group_name() const { return {}; }  // Agent::group_name
};

using HumanBehaviourMaker = std::function<std::unique_ptr<HumanBehaviour>()>;
using HumanBehaviourFactory = std::function<HumanBehaviourMaker(const ConfigNode& params, const AgentContext& context)>;

}  // namespace hrisim
