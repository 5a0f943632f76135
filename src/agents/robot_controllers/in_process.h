// `controller: in_process`: a robot decided for by a driver in the same process — the Python
// module's Env (docs/python.md) — instead of a planner behind a pipe or a C ABI. It is the
// external planner's controller (foreign_controller.h: goals within goal_tolerance_m, the others
// as the robot perceives them, the static map, path replies through hanp's local planner), so the
// driver sees what an external planner is told and answers what it answers. The driver and the
// controller meet in the trial's SharedObjects (docs/architecture.md): the driver seeds the trial
// with a slot under InProcessSlotKey(robot), the controller fills in itself when it joins. The
// driver pauses the trial at the robot's control tick (Trial::ControlDue), observes
// (ForeignController::Observe), writes its reply into the slot and steps. Registered by the
// Python module only (the `hrisim` command does not know it); a trial whose slot nobody answers
// ends as error, saying so.
#pragma once

#include <string>

#include "agents/robot_controllers/foreign_controller.h"

namespace hrisim {

struct InProcessSlot {
  ForeignController* controller = nullptr;  // the robot's controller, once it has joined the trial
  ForeignReply reply;                       // the driver's answer to controller->state()
  bool answered = false;                    // reply is unread
};

std::string InProcessSlotKey(const std::string& robot);

Registry<RobotControllerFactory>::Entry InProcessControllerEntry();

}  // namespace hrisim
