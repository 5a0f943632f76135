// The social force model's terms in its two published parameterisations (docs/crowds.md#social-force):
// Helbing, Farkas & Vicsek 2000 ("Simulating dynamical features of escape panic", Nature 407),
// bodies with a repulsion from their gap, a body force and sliding friction; and Helbing & Molnár
// 1995 ("Social force model for pedestrian dynamics", Phys. Rev. E 51), point pedestrians with an
// elliptical potential of the centre distance; and the group terms of Moussaïd et al. 2010 ("The
// walking behaviour of pedestrian social groups", PLoS ONE 5). Pure functions of positions and
// velocities; the crowd (agents/crowd.h) sums them.
#pragma once

#include "common/types.h"

namespace hrisim {

enum class SocialForceModel { kHelbingFarkasVicsek2000, kHelbingMolnar1995 };

// Helbing, Farkas & Vicsek (2000), Eqs. 2–3 and their parameters, in the paper's units (forces
// in N on a body of mass_kg; the crowd divides by the mass).
struct BodyForceParams {
  double mass_kg = 80.0;           // m_i (80 kg)
  double strength_N = 2000.0;      // A_i (2 × 10³ N)
  double range_m = 0.08;           // B_i (0.08 m)
  double stiffness_kgps2 = 1.2e5;  // k, the body force (1.2 × 10⁵ kg s⁻²)
  double friction_kgpmps = 2.4e5;  // κ, sliding friction (2.4 × 10⁵ kg m⁻¹ s⁻¹)
};

struct SocialForceParams {
  SocialForceModel model = SocialForceModel::kHelbingFarkasVicsek2000;
  BodyForceParams body;
  double relaxation_s = 0.5;          // τ_α (both papers: 0.5 s)
  double ped_strength_m2ps2 = 2.1;    // V⁰_αβ (2.1 m²/s²)
  double ped_range_m = 0.3;           // σ (0.3 m)
  double step_s = 0.4;                // Δt of the elliptical potential's step s_β = v_β Δt (a step's duration)
  double wall_strength_m2ps2 = 10.0;  // U⁰_αB (10 m²/s²)
  double wall_range_m = 0.2;          // R (0.2 m)
  double fov_deg = 200.0;             // 2φ, the field of view (200°)
  double out_of_view_weight = 0.5;    // c: weight of what is behind (0.5)
  double max_speed_factor = 1.3;      // v_max = 1.3 v⁰ (Helbing & Molnár 1995)
  // Helbing & Molnár 1995 only: their pedestrians are points and V⁰ = 2.1 m²/s², σ = 0.3 m were
  // fitted for centre distances, so the potential is evaluated centre to centre. True: at the gap
  // between the two bodies (r shortened by the sum of the radii) with the 1995 V⁰ and σ, ≈ 5×
  // stronger at equal centre distance, a variant rather than either paper's model (kept for
  // comparisons, docs/crowds.md#social-force).
  bool from_body_surface = false;
};

// r shortened by `radii` along its direction (at least 1 cm left): the gap between two discs.
Vec2 SurfaceGap(Vec2 r_m, double radii_m);

// (v⁰ e − v) / τ: the acceleration towards the desired velocity.
Vec2 DrivingForce(Vec2 velocity_mps, Vec2 desired_velocity_mps, double relaxation_s);

// −∇_r V(b) with V(b) = V⁰ e^{−b/σ} and the elliptical b of Eq. (4):
// 2b = √((‖r‖ + ‖r − v_β Δt‖)² − (‖v_β‖ Δt)²), r = r_α − r_β. For a standing β the circle b = ‖r‖.
Vec2 PedestrianRepulsion(Vec2 r_ab_m, Vec2 v_b_mps, double step_s, double strength_m2ps2, double range_m);

// f_ij / m_i of Helbing, Farkas & Vicsek (2000), Eq. 2, on i from j: {A e^{(r_ij − d_ij)/B} +
// k g(r_ij − d_ij)} n_ij + κ g(r_ij − d_ij) Δv^t_ji t_ij, with r_ij = `radii_m`, d_ij = ‖r_ij_m‖,
// n_ij = r_ij_m / d_ij (r_ij_m = r_i − r_j), t_ij = (−n², n¹), Δv^t_ji = (v_j − v_i)·t_ij and
// g(x) = max(x, 0): the body force and the friction act only while the bodies touch.
Vec2 BodyForce(Vec2 r_ij_m, Vec2 v_i_mps, Vec2 v_j_mps, double radii_m, const BodyForceParams& p);

// f_iW / m_i of Eq. 3 against a wall point W: {A e^{(r_i − d_iW)/B} + k g(r_i − d_iW)} n_iW −
// κ g(r_i − d_iW) (v_i·t_iW) t_iW, r_iW_m from W to i's centre, r_i = `radius_m`.
Vec2 BodyWallForce(Vec2 r_iW_m, Vec2 v_i_mps, double radius_m, const BodyForceParams& p);

// −∇ U(‖r‖), U = U⁰ e^{−‖r‖/R}, r from the nearest wall point to α.
Vec2 WallRepulsion(Vec2 r_aB_m, double strength_m2ps2, double range_m);

// w(e, f) of Eq. (7): 1 when f lies within the field of view around the desired direction e,
// c otherwise. Helbing & Molnár weigh a repulsion f_αβ by w(e, −f_αβ): −f points at a standing
// source, and for a moving one at the ellipse's side that pushes.
double ViewWeight(Vec2 desired_dir, Vec2 f, double cos_half_fov, double out_of_view_weight);

struct GroupForceParams {
  // Moussaïd et al. 2010: β1 = 4 (gaze), β2 = 3 (coherence), β3 = 1 (repulsion); the gaze
  // turns the head at most φ = 90° from the walking direction.
  double gaze_strength = 4.0;
  double coherence_strength = 3.0;
  double repulsion_strength = 1.0;
  double vision_half_angle_deg = 90.0;
  // Members within this body gap of each other repel (the overlap term; Moussaïd et al. 2010
  // use the bodies' sizes; the gap is a comfort margin, documented in docs/crowds.md).
  double repulsion_gap_m = 0.1;
};

// f_vis = −β1 α v: slow down when the group's centre of mass needs a head turn α beyond the
// vision half-angle to be seen (Moussaïd et al. 2010, Eq. 3).
Vec2 GroupGaze(Vec2 velocity_mps, Vec2 walking_dir, Vec2 to_centre_m, const GroupForceParams& p);
// f_att = q_A β2 U: towards the centre when farther than (N − 1)/2 m from it (Eq. 4).
Vec2 GroupCoherence(Vec2 to_centre_m, int group_size, const GroupForceParams& p);
// f_rep = q_R β3 W: away from a member closer than the two bodies plus the gap (Eq. 5).
Vec2 GroupRepulsion(Vec2 from_member_m, double contact_m, const GroupForceParams& p);

}  // namespace hrisim
