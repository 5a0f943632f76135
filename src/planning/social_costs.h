// Social cost functions f_j(H, w) of HANP (thesis §2.5, Fig 2.11; Sisbot et al. 2007) and of
// this thesis' extensions (§3.2.4.2 predictive, §3.3.3 ContextCost). Each is a pure function of
// one human and one floor point, normalised to [0, 1] (peak 1) and exactly 0 beyond its range;
// the cost models scale them (CostModelParams::social_scale). The thesis gives no shapes or
// widths: E1 used "the costs defined in [135]" (§3.3.1), i.e. Sisbot et al. 2007. Safety,
// visibility and their relative weights follow HANP as Sisbot and Kruse implemented it at LAAS
// (Move3D's hri_bitmap planner, libmove3d hri_bitmap_cost.c / hri_bitmap.c, human state
// "standing": safety radius 1.3 m and height 8, visibility radius 2 m, height 40, stretch back 50,
// 8-/16-neighbour A* with g += val + 40·δ_cells, values < 10 ignored).
#pragma once

#include "common/types.h"
#include "planning/grid.h"
#include "planning/human_estimate.h"

namespace hrisim {

// Gaussian of the distance d, shifted and rescaled so it is 1 at d = 0 and reaches exactly 0 at
// cutoff_m (no cliff at the cutoff, and "zero far away" is exact).
double TruncatedGaussian(double d_m, double sigma_m, double cutoff_m);

// Safety (Fig 2.11a): HANP's bell around the human, f = [cos(π d / 2R) · k / (k + d)]³ for d < R:
// 1 at the human, steep near it (the cubed 1/(k + d)), exactly 0 at R. At 0.5 / 0.8 / 1.0 m it
// is 0.090 / 0.014 / 0.0024 of its peak; with StaticCostParams::zero_below it ends near 0.95 m.
struct SafetyParams {
  double cutoff_m = 1.3;  // R: HANP's safety radius of a standing person
  double knee_m = 0.6;    // k: HANP's constant in 1/(k + d)
};
double SafetyCost(const HumanEstimate& h, Vec2 p_m, const SafetyParams& params = {});

// Visibility (Fig 2.11b): the effort of the person to keep the robot in sight. Zero inside the
// central field of view; outside it (1 + g·(θ − θ_fov)) / (1 + g·(π − θ_fov)) for the angle θ off
// the facing direction (a quarter of the maximum at the edge of the field of view, half at the
// side, 1 straight behind), times cos²(π d / 2R), 0 at R.
struct VisibilityParams {
  double fov_half_angle_rad = kPi / 4.0;  // θ_fov: HANP leaves ±45° in front of the person free
  double back_gain_per_rad = 1.25;        // g: HANP's "stretch back" over its base height (50 / 40)
  double cutoff_m = 2.0;                  // R: HANP's visibility radius of a standing person
};
double VisibilityCost(const HumanEstimate& h, Vec2 p_m, const VisibilityParams& params = {});

// Hidden zones (Fig 2.11c): points near the human that static obstacles hide from it, where a
// robot would appear by surprise. Line of sight on the grid's `occluding` layer; the cost falls
// linearly from 1 at the human to 0 at range_m.
struct HiddenZoneParams {
  double range_m = 2.5;
};
double HiddenZoneCost(const HumanEstimate& h, Vec2 p_m, const OccupancyGrid& grid, const HiddenZoneParams& params = {});

// Predictive "space ahead" (§3.2.4.2, Fig 3.7): an anisotropic Gaussian around the human whose
// long half lies ahead of a moving human (stretched with speed: the space it is about to walk
// into) and behind a standing one (HANP's "higher behind than in front").
struct PredictiveParams {
  double sigma_m = 0.45;               // lateral, and the short half along the axis
  double lookahead_s = 2.0;            // moving: long half σ = sigma_m + speed · lookahead_s ...
  double max_sigma_m = 2.0;            // ... capped here (E5's 1.5 m/s walker would reach 3.5 m)
  double standing_back_sigma_m = 0.9;  // standing: the long half behind
  double cutoff_sigmas = 3.0;          // zero beyond this Mahalanobis distance
  // Peak relative to HANP's safety peak (CostModelParams::social_scale). The thesis gives no
  // magnitude for its predictive cost; 3 / 355 keeps the σ peak of 3 that E2's strategy C and
  // E3's H were run with before social_scale became HANP's (HANP's own moving-person cone in
  // Move3D, 40 + π·40 ≈ 166, would be 0.07).
  double weight = 3.0 / 355.0;
};
double PredictiveCost(const HumanEstimate& h, Vec2 p_m, const PredictiveParams& params = {});

// ContextCost's incompatibility φ(H, w_i, w_{i−1}) ∈ [0, 1] (§3.3.3, Fig 3.21; docs/models.md#contextcost).
// robot_heading = unit vector w_{i−1} → w_i.
struct ContextParams {
  double d_low_m = 1.0;                       // d_p ≤ d_low: spatially incompatible (thesis value)
  double d_high_m = 2.0;                      // d_p ≥ d_high: compatible (thesis value)
  double alpha_max_rad = 80.0 * kPi / 180.0;  // α ≥ α_max: compatible (thesis value)
};
// d_p: distance from p to the human's projected path, the ray from its position along its velocity.
double ProjectedPathDistance(const HumanEstimate& h, Vec2 p_m);
// The same with the velocity's unit vector computed once per human (MovingDirection).
double ProjectedPathDistance(const HumanEstimate& h, Vec2 direction, Vec2 p_m);
inline Vec2 MovingDirection(const HumanEstimate& h) { return h.moving() ? h.velocity_mps.normalized() : Vec2::Zero(); }
// α (Eq. 3.4): angle between the robot heading and the human's inverted heading; 0 = head-on.
double ContextAngle(const HumanEstimate& h, Vec2 robot_heading);
// φ = s(d_p) · a(α) for a moving human, 1 for a standing one. The factors are separate so a
// cost layer computes s once per cell and a once per direction.
double ContextFactor(const HumanEstimate& h, Vec2 p_m, Vec2 robot_heading, const ContextParams& params = {});
double ContextDistanceFactor(const HumanEstimate& h, Vec2 p_m, const ContextParams& params = {});  // s
double ContextDistanceFactor(const HumanEstimate& h, Vec2 direction, Vec2 p_m, const ContextParams& params);
double ContextAngleFactor(const HumanEstimate& h, Vec2 robot_heading, const ContextParams& params = {});  // a

// ζ_Static (Eq. 2.1): max over safety, visibility and hidden zones, each times its weight, 0 below
// zero_below; in [0, 1].
// HANP weighs its functions by their peaks: safety 2370 (= (8 / 0.6)³), visibility
// 40 + (π − π/4)·50 ≈ 158 straight behind, hidden zones 1000, and ignores combined values below
// 10 ("too little to matter for safety and comfort"). Relative to the safety peak:
struct StaticCostParams {
  SafetyParams safety;
  VisibilityParams visibility;
  HiddenZoneParams hidden;
  double visibility_weight = 158.0 / 2370.0;  // ≈ 0.067
  double hidden_weight = 1000.0 / 2370.0;     // ≈ 0.42
  double zero_below = 10.0 / 2370.0;          // ≈ 0.0042: ζ below this is 0
};
double StaticSocialCost(const HumanEstimate& h, Vec2 p_m, const OccupancyGrid& grid,
                        const StaticCostParams& params = {});
// The same value for a human with no occluding cell near (OccludingNear over hidden.range_m is
// false): every line of sight is clear, so the hidden-zone term is 0 and its tests are skipped.
double StaticSocialCost(const HumanEstimate& h, Vec2 p_m, const OccupancyGrid& grid, const StaticCostParams& params,
                        bool occluders_near);
// Distance from the human beyond which StaticSocialCost is 0.
double StaticCostRange(const StaticCostParams& params);
// The same for a human with no occluder near: where the bounds of safety and of weighted
// visibility (cos² of its distance term) fall below zero_below, plus a margin of 1 cm; at most
// the larger of their cutoffs (docs/performance.md#crowds-at-scale-third-round).
double UnoccludedStaticCostRange(const StaticCostParams& params);
// Distance from the human beyond which PredictiveCost is 0 for this human.
double PredictiveCostRange(const HumanEstimate& h, const PredictiveParams& params);

}  // namespace hrisim
