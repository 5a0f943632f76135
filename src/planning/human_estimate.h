// What the planner knows about a human: perceived pose and a velocity estimated from recent
// positions (§4.2 "linear interpolations of several positions"; docs/models.md#human-tracking).
#pragma once

#include "common/types.h"

namespace hrisim {

struct HumanEstimate {
  Vec2 position_m = Vec2::Zero();
  // Zero means standing: then the human has no heading of motion (ContextCost's "ĥd undefined",
  // Eq. 3.5) and predictive costs use the standing shape. HumanTracker zeroes small speeds.
  Vec2 velocity_mps = Vec2::Zero();
  double yaw_rad = 0.0;    // facing direction (field of view, standing shapes)
  double radius_m = 0.25;  // body disc (docs/models.md#human-body: 0.25–0.3 m)

  bool moving() const { return velocity_mps.squaredNorm() > 1e-18; }
};

}  // namespace hrisim
