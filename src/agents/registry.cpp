#include "agents/registry.h"

#include "agents/foreign_controller.h"
#include "agents/crowd_human.h"
#include "agents/go_to_goal.h"
#include "agents/hanp_controller.h"
#include "agents/human_script.h"
#include "agents/task_robot.h"
#include "agents/walking_human.h"
#include "common/params.h"
#include "nav/astar.h"
#include "nav/cost_model.h"
#include "nav/velocity_mode.h"
#include "tasks/action_selector.h"

namespace hrisim {
namespace {

Registry<RobotControllerFactory>* MakeBuiltInControllers() {
  auto* r = new Registry<RobotControllerFactory>("controller");
  r->Add({"go_to_goal", "turn towards the next goal, then drive (no planner; checks the loop end to end)",
          GoToGoalParamTable().Describe(), PrepareGoToGoal});
  r->Add({"hanp", "the thesis' stack: tracking → HANP planner → plan execution (Fig 3.9) → velocity mode → follower",
          HanpParamTable().Describe(), PrepareHanp});
  r->Add({"task", "AT(item, location) goals, action selection by γ (§4.1.6) driving with the hanp stack",
          TaskRobotParamTable().Describe(), PrepareTaskRobot});
  r->Add(ExternalControllerEntry());
  r->Add(PluginControllerEntry());
  return r;
}

Registry<HumanBehaviourFactory>* MakeBuiltInBehaviours() {
  auto* r = new Registry<HumanBehaviourFactory>("behaviour");
  r->Add({"script", "move_to / wait steps at constant speed, ignoring others (Listing 4.2, §3.3.1)",
          HumanScriptParamTable().Describe(), PrepareHumanScript});
  r->Add({"walking", "walks to its goal at its preferred speed and resolves crossings (§3.3.2, §3.4)",
          WalkingHumanParamTable().Describe(), PrepareWalkingHuman});
  r->Add({"social_force",
          "Helbing & Molnár (1995) social forces, groups (Moussaïd et al. 2010), HuNavSim reactions (docs/crowds.md)",
          SocialForceParamTable().Describe(), PrepareSocialForceHuman});
  r->Add({"orca", "ORCA (van den Berg et al. 2011), the robot not reciprocating, HuNavSim reactions (docs/crowds.md)",
          OrcaParamTable().Describe(), PrepareOrcaHuman});
  return r;
}

}  // namespace

Registry<RobotControllerFactory>& RobotControllers() {
  static Registry<RobotControllerFactory>* registry = MakeBuiltInControllers();  // never destroyed: used until exit
  return *registry;
}

Registry<HumanBehaviourFactory>& HumanBehaviours() {
  static Registry<HumanBehaviourFactory>* registry = MakeBuiltInBehaviours();  // never destroyed: used until exit
  return *registry;
}

std::vector<FamilyListing> ListFamilies() {
  return {ListFamily("robot_controllers", RobotControllers()), ListFamily("human_behaviours", HumanBehaviours()),
          ListFamily("global_planners", GlobalPlanners()),     ListFamily("cost_models", CostModels()),
          ListFamily("velocity_modes", VelocityModes()),       ListFamily("action_selectors", ActionSelectors())};
}

RobotControllerMaker PrepareRobotController(const ConfigNode& params, const AgentContext& context) {
  return FindOrFail(RobotControllers(), params["type"].AsString(), params["type"]).make(params, context);
}

HumanBehaviourMaker PrepareHumanBehaviour(const ConfigNode& params, const AgentContext& context) {
  return FindOrFail(HumanBehaviours(), params["type"].AsString(), params["type"]).make(params, context);
}

}  // namespace hrisim
