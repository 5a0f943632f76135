#include "agents/human_agent.h"

namespace hrisim {

HumanAgent::HumanAgent(const AgentHandle& handle, double control_period_s, std::unique_ptr<HumanBehaviour> behaviour)
    : handle_(handle), control_period_s_(control_period_s), behaviour_(std::move(behaviour)) {}

void HumanAgent::Actuate(mjData* d, double t_s, double dt_s) {
  SetMocapPose(handle_, d, behaviour_->PoseAt(t_s, dt_s));
}

}  // namespace hrisim
