// This lab's components: each one file, each one registry entry (main.cpp adds them).
#pragma once

#include <hrisim/agents/robot_controllers/registry.h>
#include <hrisim/planning/cost_models/registry.h>

namespace lab {

// Cost model `keep_right`: people's discs blocked, and a cost on each walking person's left, so
// the robot passes them on their right (a keep-right convention; not from the thesis).
hrisim::Registry<hrisim::CostModelFactory>::Entry KeepRightCostModel();

// Robot controller `cautious`: straight to the goal, stopping while anyone is within
// stop_distance_m ahead (a naive safety baseline).
hrisim::Registry<hrisim::RobotControllerFactory>::Entry CautiousController();

}  // namespace lab
