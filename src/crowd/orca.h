// Optimal reciprocal collision avoidance (van den Berg, Guy, Lin & Manocha 2011, "Reciprocal
// n-body collision avoidance", Robotics Research, STAR 70; docs/crowds.md#orca): each agent's
// velocity is the one closest to its preferred velocity in the intersection of half-planes,
// one per neighbour (its ORCA^τ line, Eq. 5: responsibility ½ when the other reciprocates, 1
// when it does not, as a robot or a static obstacle) and one per nearby wall point (time
// horizon τ_obst), within the speed disc: a 2-D linear program solved incrementally (§5.2),
// with the 3-D program minimising the largest violation when the constraints are infeasible.
#pragma once

#include <vector>

#include "common/types.h"

namespace hrisim {

// Permitted velocities lie on the left of `direction` through `point`.
struct OrcaLine {
  Vec2 point = Vec2::Zero();
  Vec2 direction = Vec2::UnitX();
};

// The half-plane of velocities for me against one neighbour. rel_pos = its position − mine,
// rel_vel = my velocity − its velocity, combined_radius = both radii (plus any safety gap),
// horizon_s = τ, step_s = the step length used when already overlapping, responsibility = the
// share of the avoidance I take (½ reciprocal, 1 against a non-reciprocating agent).
OrcaLine OrcaAgentLine(Vec2 my_velocity_mps, Vec2 rel_pos_m, Vec2 rel_vel_mps, double combined_radius_m,
                       double horizon_s, double step_s, double responsibility);

// The velocity closest to preferred within max_speed satisfying the lines; the first
// num_hard lines (walls) are never relaxed when the problem is infeasible.
Vec2 SolveOrca(const std::vector<OrcaLine>& lines, int num_hard, double max_speed_mps, Vec2 preferred_mps);

}  // namespace hrisim
