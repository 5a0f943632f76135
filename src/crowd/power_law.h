// The anticipatory power-law model of Karamouzas, Skinner & Guy (2014), "Universal power law
// governing pedestrian interactions", Phys. Rev. Lett. 113, 238701 (docs/crowds.md#power-law):
// two pedestrians interact through the energy E(τ) = k τ⁻ᵐ e^{−τ/τ₀} of their time to
// collision τ, and the force on one is −∇ of E with respect to its position, τ taken from the
// linear extrapolation of both discs. Pure functions; the crowd (agents/crowd.h) sums them.
#pragma once

#include <limits>

#include "common/types.h"
#include "crowd/obstacle_segments.h"

namespace hrisim {

struct PowerLawParams {
  // k, τ₀ and m are the paper's fit to the outdoor and bottleneck data sets (k = 1.5, τ₀ = 3 s,
  // m = 2); ξ is the relaxation time of its driving force (v_pref − v)/ξ (0.54 s). The authors'
  // reference implementation (their `AgentInitialParameters` example) uses the same four values,
  // a neighbour distance of 10 m and a maximum acceleration of 20 m/s² (unit mass: the force cap).
  double k_m2 = 1.5;
  double tau0_s = 3.0;
  double exponent = 2.0;
  double relaxation_s = 0.54;
  double neighbor_dist_m = 10.0;
  double max_accel_mps2 = 20.0;
};

constexpr double kNoCollision = std::numeric_limits<double>::infinity();

// The time until two discs whose centres are w = x_j − x_i apart, with relative velocity
// v = v_i − v_j, first touch (‖w − v τ‖ = radii); kNoCollision when they never do or τ ≤ 0.
double DiscTimeToCollision(Vec2 w_m, Vec2 v_rel_mps, double radii_m);

// dE/dτ's magnitude: k τ⁻ᵐ e^{−τ/τ₀} (m/τ + 1/τ₀), so that −∂E/∂τ = this.
double PowerLawEnergySlope(double tau_s, const PowerLawParams& p);

// The force (per unit mass, m/s²) on i from disc j: −∇_{x_i} E(τ), with
// τ = (b − √(b² − a c))/a, a = v·v, b = w·v, c = w·w − R². Overlapping discs (‖w‖ < R) use
// R − ‖w‖ in place of R, as the authors' implementation does, so the push never vanishes.
Vec2 PowerLawAgentForce(Vec2 w_m, Vec2 v_rel_mps, double radii_m, const PowerLawParams& p);

// The force on a disc of radius r at x moving at v from a wall segment: the time to collision
// with the capsule of radius r around the segment — its two end discs and its face offset by r
// on the free side (our segments are one-sided faces of obstacles) — and −∇_x E(τ) of the
// first of them hit, as in the authors' implementation. Zero when moving away from the
// segment's closest point or farther than range_m.
Vec2 PowerLawWallForce(Vec2 x_m, Vec2 v_mps, const WallSegment& s, double radius_m, double range_m,
                       const PowerLawParams& p);

}  // namespace hrisim
