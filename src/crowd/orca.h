// Optimal reciprocal collision avoidance (van den Berg, Guy, Lin & Manocha 2011, "Reciprocal
// n-body collision avoidance", Robotics Research, STAR 70; docs/crowds.md#orca): each agent's
// velocity is the one closest to its preferred velocity in the intersection of half-planes,
// one per neighbour (its ORCA^τ line, Eq. 5: responsibility ½ when the other reciprocates, 1
// when it does not, as a robot) and one per nearby obstacle edge (time horizon τ_obst; the
// polygonal obstacles of RVO2, van den Berg et al.'s reference library), within the speed disc: a 2-D linear program
// solved incrementally (§5.2), with the 3-D program minimising the largest violation when the constraints are
// infeasible.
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

// Static obstacles as RVO2 represents them: closed polygons, vertices counter-clockwise (the
// free side on the right of every edge), each vertex knowing its edge's direction and whether
// it is convex. A polygon of two vertices is a thin wall with two faces.
class OrcaObstacles {
 public:
  struct Vertex {
    Vec2 point_m = Vec2::Zero();
    Vec2 direction = Vec2::UnitX();  // unit, towards the next vertex
    bool convex = true;
    int next = 0, previous = 0;
  };
  OrcaObstacles() = default;
  explicit OrcaObstacles(const std::vector<std::vector<Vec2>>& polygons_ccw);
  const std::vector<Vertex>& vertices() const { return vertices_; }
  // The edges (by first vertex) within range_m of p that p is on the free side of, nearest first
  // (ties by index), into *out (cleared first).
  void Near(Vec2 p_m, double range_m, std::vector<std::pair<double, int>>* out) const;

 private:
  std::vector<Vertex> vertices_;
};

// Appends the obstacle lines for an agent at p with velocity v and radius r against the edges
// `near` (from OrcaObstacles::Near, nearest first) with time horizon τ_obst: RVO2's construction
// (edges already covered by earlier lines are skipped; a colliding edge or vertex gives the
// line through the origin; otherwise the cut-off line, a leg or a cut-off circle of the
// truncated velocity obstacle, whichever is closest to v; legs never point into a neighbouring
// edge at a convex vertex). Velocities on the permitted side never reach the obstacle within
// τ_obst; the lines are hard (SolveOrca's num_hard).
void AppendOrcaObstacleLines(const OrcaObstacles& obstacles, const std::vector<std::pair<double, int>>& near, Vec2 p_m,
                             Vec2 v_mps, double radius_m, double horizon_obst_s, std::vector<OrcaLine>* lines);

// The velocity closest to preferred within max_speed satisfying the lines; the first
// num_hard lines (walls) are never relaxed when the problem is infeasible.
Vec2 SolveOrca(const std::vector<OrcaLine>& lines, int num_hard, double max_speed_mps, Vec2 preferred_mps);

}  // namespace hrisim
