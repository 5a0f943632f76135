#include "agents/registry.h"

#include <fmt/core.h>

#include "agents/go_to_goal.h"
#include "agents/human_script.h"

namespace hrisim {
namespace {

struct RobotEntry {
  const char* name;
  RobotControllerFactory make;
};
struct HumanEntry {
  const char* name;
  HumanBehaviourFactory make;
};

constexpr RobotEntry kRobotControllers[] = {
    {"go_to_goal", MakeGoToGoal},
};

constexpr HumanEntry kHumanBehaviours[] = {
    {"script", MakeHumanScript},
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
    if (type == e.name) return e.make(params, context);
  params["type"].Fail(fmt::format("unknown {} '{}'; known: {}", what, type, Known(table)));
}

}  // namespace

std::unique_ptr<RobotController> MakeRobotController(const ConfigNode& params, const AgentContext& context) {
  return Make<decltype(kRobotControllers), std::unique_ptr<RobotController>>(kRobotControllers, "controller", params,
                                                                             context);
}

std::unique_ptr<HumanBehaviour> MakeHumanBehaviour(const ConfigNode& params, const AgentContext& context) {
  return Make<decltype(kHumanBehaviours), std::unique_ptr<HumanBehaviour>>(kHumanBehaviours, "behaviour", params,
                                                                           context);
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
