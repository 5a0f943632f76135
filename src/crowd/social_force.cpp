#include "crowd/social_force.h"

#include <algorithm>
#include <cmath>

namespace hrisim {

Vec2 SurfaceGap(Vec2 r, double radii) {
  const double d = r.norm();
  if (d < 1e-12) return r;
  return r * (std::max(0.01, d - radii) / d);
}

Vec2 DrivingForce(Vec2 v, Vec2 desired, double relaxation_s) { return (desired - v) / relaxation_s; }

Vec2 PedestrianRepulsion(Vec2 r, Vec2 v_b, double step_s, double strength, double range) {
  const Vec2 s = v_b * step_s;
  const double a = r.norm();
  const Vec2 rs = r - s;
  const double c = rs.norm();
  if (a < 1e-9) return Vec2::Zero();  // coincident: no direction to push along
  const double q = s.norm();
  const double two_b = std::sqrt(std::max(0.0, (a + c) * (a + c) - q * q));
  const double b = 0.5 * two_b;
  // ∂b/∂r = (a + c)/(4b) · (r/a + (r − s)/c); V'(b) = −V⁰/σ e^{−b/σ}.
  Vec2 grad_dir = r / a;
  if (c > 1e-9) grad_dir += rs / c;
  const double db = b > 1e-9 ? (a + c) / (4.0 * b) : 0.5;
  return (strength / range) * std::exp(-b / range) * db * grad_dir;
}

Vec2 BodyForce(Vec2 r, Vec2 v_i, Vec2 v_j, double radii, const BodyForceParams& p) {
  const double d = r.norm();
  if (d < 1e-9) return Vec2::Zero();  // coincident: no direction to push along
  const Vec2 n = r / d, t(-n.y(), n.x());
  const double overlap = std::max(0.0, radii - d);
  const double normal = p.strength_N * std::exp((radii - d) / p.range_m) + p.stiffness_kgps2 * overlap;
  return (normal * n + p.friction_kgpmps * overlap * (v_j - v_i).dot(t) * t) / p.mass_kg;
}

Vec2 BodyWallForce(Vec2 r, Vec2 v_i, double radius, const BodyForceParams& p) {
  const double d = r.norm();
  if (d < 1e-9) return Vec2::Zero();
  const Vec2 n = r / d, t(-n.y(), n.x());
  const double overlap = std::max(0.0, radius - d);
  const double normal = p.strength_N * std::exp((radius - d) / p.range_m) + p.stiffness_kgps2 * overlap;
  return (normal * n - p.friction_kgpmps * overlap * v_i.dot(t) * t) / p.mass_kg;
}

Vec2 WallRepulsion(Vec2 r, double strength, double range) {
  const double d = r.norm();
  if (d < 1e-9) return Vec2::Zero();
  return (strength / range) * std::exp(-d / range) * (r / d);
}

double ViewWeight(Vec2 e, Vec2 f, double cos_half_fov, double c) {
  const double n = f.norm();
  if (n < 1e-12) return 1.0;
  return e.dot(f) >= n * cos_half_fov ? 1.0 : c;
}

Vec2 GroupGaze(Vec2 v, Vec2 walking_dir, Vec2 to_centre, const GroupForceParams& p) {
  const double n = to_centre.norm();
  if (n < 1e-9 || walking_dir.squaredNorm() < 1e-12) return Vec2::Zero();
  const double angle = std::acos(std::clamp(walking_dir.dot(to_centre) / (n * walking_dir.norm()), -1.0, 1.0));
  const double alpha = std::max(0.0, angle - p.vision_half_angle_deg * kPi / 180.0);
  return -p.gaze_strength * alpha * v;
}

Vec2 GroupCoherence(Vec2 to_centre, int group_size, const GroupForceParams& p) {
  const double n = to_centre.norm();
  if (n < 1e-9 || n <= 0.5 * (group_size - 1)) return Vec2::Zero();
  return p.coherence_strength * to_centre / n;
}

Vec2 GroupRepulsion(Vec2 from_member, double contact_m, const GroupForceParams& p) {
  const double n = from_member.norm();
  if (n < 1e-9 || n >= contact_m + p.repulsion_gap_m) return Vec2::Zero();
  return p.repulsion_strength * from_member / n;
}

}  // namespace hrisim
