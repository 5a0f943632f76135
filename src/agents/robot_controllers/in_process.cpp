#include "agents/robot_controllers/in_process.h"

#include <fmt/core.h>

namespace hrisim {
namespace {

const ParamTable<ForeignConfig>& InProcessParamTable() {
  static const ParamTable<ForeignConfig> table(ForeignParams());
  return table;
}

// The planner is the slot: each control step takes the driver's unread reply.
class SlotPlanner : public ForeignPlanner {
 public:
  explicit SlotPlanner(std::string robot) : robot_(std::move(robot)) {}
  void Begin(const ForeignTrial& /*trial*/) override {}
  void End(std::string_view /*outcome*/) override {}
  ForeignReply Step(const ForeignTrial& /*trial*/, const ForeignState& state) override {
    if (!slot_ || !slot_->answered)
      throw std::runtime_error(
          fmt::format("controller in_process of '{}' got no answer to control step {}: it is driven from Python "
                      "(hrisim.Env, docs/python.md), not by the hrisim command",
                      robot_, state.step));
    slot_->answered = false;
    return std::move(slot_->reply);
  }
  std::shared_ptr<InProcessSlot> slot_;

 private:
  std::string robot_;
};

class InProcessController : public ForeignController {
 public:
  InProcessController(std::shared_ptr<const ForeignShared> shared, std::unique_ptr<SlotPlanner> planner,
                      SlotPlanner* slot_planner)
      : ForeignController(shared, std::move(planner)), robot_(shared->trial.robot), planner_(slot_planner) {}
  void Join(SharedObjects& trial) override {
    planner_->slot_ =
        trial.GetOrMake<InProcessSlot>(InProcessSlotKey(robot_), [] { return std::make_shared<InProcessSlot>(); });
    planner_->slot_->controller = this;
  }

 private:
  std::string robot_;
  SlotPlanner* planner_;  // owned by the base
};

RobotControllerMaker PrepareInProcess(const ConfigNode& params, const AgentContext& context) {
  ForeignConfig c;
  InProcessParamTable().Parse(params, &c);
  std::shared_ptr<const ForeignShared> shared = PrepareForeignShared(params, context, c, "in_process");
  return [shared]() -> std::unique_ptr<RobotController> {
    auto planner = std::make_unique<SlotPlanner>(shared->trial.robot);
    SlotPlanner* raw = planner.get();
    return std::make_unique<InProcessController>(shared, std::move(planner), raw);
  };
}

}  // namespace

std::string InProcessSlotKey(const std::string& robot) { return "in_process/" + robot; }

Registry<RobotControllerFactory>::Entry InProcessControllerEntry() {
  return {"in_process", "decided for by a driver in the same process: the Python module's Env (docs/python.md)",
          InProcessParamTable().Describe(), PrepareInProcess};
}

}  // namespace hrisim
