#include "agents/registry.h"

#include <fmt/core.h>

#include "agents/go_to_goal.h"
#include "agents/hanp_controller.h"
#include "agents/human_script.h"
#include "agents/task_robot.h"
#include "agents/walking_human.h"

namespace hrisim {
namespace {

struct RobotEntry {
  const char* name;
  RobotControllerPreparer prepare;
};
struct HumanEntry {
  const char* name;
  HumanBehaviourPreparer prepare;
};

constexpr RobotEntry kRobotControllers[] = {
    {"go_to_goal", PrepareGoToGoal},
    {"hanp", PrepareHanp},
    {"task", PrepareTaskRobot},
};

constexpr HumanEntry kHumanBehaviours[] = {
    {"script", PrepareHumanScript},
    {"walking", PrepareWalkingHuman},
};

template <typename Table>
std::string Known(const Table& table) {
  std::string out;
  for (const auto& e : table) out += (out.empty() ? "" : ", ") + std::string(e.name);
  return out;
}

template <typename Table, typename Result>
Result Make(const Table& table, const char* what, const ConfigNode& params, const AgentContext& context) {
  const std::string type = params["type"].AsString();
  for (const auto& e : table)
    if (type == e.name) return e.prepare(params, context);
  params["type"].Fail(fmt::format("unknown {} '{}'; known: {}", what, type, Known(table)));
}

}  // namespace

RobotControllerMaker PrepareRobotController(const ConfigNode& params, const AgentContext& context) {
  return Make<decltype(kRobotControllers), RobotControllerMaker>(kRobotControllers, "controller", params, context);
}

HumanBehaviourMaker PrepareHumanBehaviour(const ConfigNode& params, const AgentContext& context) {
  return Make<decltype(kHumanBehaviours), HumanBehaviourMaker>(kHumanBehaviours, "behaviour", params, context);
}

std::vector<std::string> RobotControllerNames() {
  std::vector<std::string> out;
  for (const auto& e : kRobotControllers) out.emplace_back(e.name);
  return out;
}

std::vector<std::string> HumanBehaviourNames() {
  std::vector<std::string> out;
  for (const auto& e : kHumanBehaviours) out.emplace_back(e.name);
  return out;
}

}  // namespace hrisim
