#include "agents/robot_controllers/registry.h"

#include "common/params.h"

namespace hrisim {

Registry<RobotControllerFactory>& RobotControllers() {
  static Registry<RobotControllerFactory>* registry =
      new Registry<RobotControllerFactory>("controller");  // never destroyed: used until exit
  return *registry;
}

RobotControllerMaker PrepareRobotController(const ConfigNode& params, const AgentContext& context) {
  return FindOrFail(RobotControllers(), params["type"].AsString(), params["type"]).make(params, context);
}

}  // namespace hrisim
