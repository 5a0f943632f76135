// The velocity-mode family: velocity adaptation of the local planner (thesis §3.3.1, §3.4, §3.4.1;
// docs/models.md#velocity-modes): the robot stays on its path and only chooses how fast to move along it. Modes are
// chosen by name:
//   none            always the maximum speed
//   projection      E1: project robot (along its path) and humans (linearly) 5 s ahead, take the
//                   highest speed that predicts no collision
//   stop_in_front   E5 Static: full speed, except no forward motion while a human is within 1 m in
//                   front (centre to centre)
//   keep_distance   E5 ContextCost: keep the predicted robot–human distance ≥ 1.3 m, with growing
//                   uncertainty on the human's prediction and a full-speed projection before
//                   restarting: brake → wait → restart, never re-accelerating while braking or
//                   waiting (Fig 3.26)
// The built-in modes are in this folder, one file each, registered in builtin.cpp.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/types.h"
#include "planning/human_estimate.h"

namespace hrisim {

struct VelocityInput {
  Pose2 pose;
  double speed_mps = 0.0;    // current forward speed
  double command_mps = 0.0;  // the speed limit this mode returned last time
  double max_speed_mps = kDefaultMaxSpeed_mps;
  double max_accel_mps2 = kDefaultMaxAccel_mps2;
  double robot_radius_m = kB21Radius_m;
  const std::vector<Vec2>* remaining_m = nullptr;  // path ahead, starting at the robot
  std::span<const HumanEstimate> humans;           // every other agent
};

// Velocity-profile phase (Fig 3.26), reported for the brake/wait/restart metrics.
enum class VelocityPhase { kCruise, kBrake, kWait, kRestart };
const char* VelocityPhaseName(VelocityPhase phase);

class VelocityMode {
 public:
  virtual ~VelocityMode() = default;
  virtual void Reset() {}
  // The speed limit along the path for the next control period [m/s], in [0, max_speed_mps].
  virtual double SpeedLimit(const VelocityInput& in) = 0;
  virtual VelocityPhase phase() const { return VelocityPhase::kCruise; }
};

// Made per trial (modes keep phase state); prepared (parameters parsed) once per scenario.
using VelocityModeMaker = std::function<std::unique_ptr<VelocityMode>()>;
using VelocityModeFactory = std::function<VelocityModeMaker(const ConfigNode& params)>;

}  // namespace hrisim
