#include "crowd/power_law.h"

#include <cmath>

namespace hrisim {

namespace {

constexpr double kEps = 1e-9;

double Det(Vec2 a, Vec2 b) { return a.x() * b.y() - a.y() * b.x(); }

struct DiscHit {
  double tau_s = kNoCollision;
  Vec2 grad_w = Vec2::Zero();  // ∂τ/∂w
};

// τ and its gradient with respect to w for the disc problem ‖w − v τ‖ = R.
DiscHit HitDisc(Vec2 w, Vec2 v, double radii) {
  DiscHit h;
  const double a = v.dot(v);
  if (a < kEps) return h;
  const double b = w.dot(v);
  const double c = w.dot(w) - radii * radii;
  const double disc = b * b - a * c;
  if (disc <= 0) return h;
  const double root = std::sqrt(disc);
  const double tau = (b - root) / a;
  if (tau <= 0) return h;
  h.tau_s = tau;
  // ∂b/∂w = v, ∂c/∂w = 2w, so ∂√(b² − ac)/∂w = (b v − a w)/√(b² − ac).
  h.grad_w = (v - (b * v - a * w) / root) / a;
  return h;
}

}  // namespace

double DiscTimeToCollision(Vec2 w, Vec2 v, double radii) { return HitDisc(w, v, radii).tau_s; }

double PowerLawEnergySlope(double tau, const PowerLawParams& p) {
  return p.k_m2 * std::exp(-tau / p.tau0_s) / std::pow(tau, p.exponent) * (p.exponent / tau + 1.0 / p.tau0_s);
}

Vec2 PowerLawAgentForce(Vec2 w, Vec2 v, double radii, const PowerLawParams& p) {
  const double d = w.norm();
  if (std::abs(d - radii) < kEps) return Vec2::Zero();
  const DiscHit h = HitDisc(w, v, d < radii ? radii - d : radii);
  if (h.tau_s == kNoCollision) return Vec2::Zero();
  // w = x_j − x_i, so ∂τ/∂x_i = −∂τ/∂w and −∂E/∂x_i = E'(τ) ∂τ/∂w = −slope · ∂τ/∂w.
  return -PowerLawEnergySlope(h.tau_s, p) * h.grad_w;
}

Vec2 PowerLawWallForce(Vec2 x, Vec2 v, const WallSegment& s, double radius, double range, const PowerLawParams& p) {
  const Vec2 to_wall = ClosestOnSegment(s.a_m, s.b_m, x) - x;
  const double d = to_wall.norm();
  if (v.dot(to_wall) < 0 || std::abs(d - radius) < kEps || d > range) return Vec2::Zero();
  const double r = d < radius ? d : radius;  // already touching: the distance, as the authors do
  // The end discs.
  DiscHit best;
  for (const Vec2& end : {s.a_m, s.b_m}) {
    const DiscHit h = HitDisc(end - x, v, r);
    if (h.tau_s < best.tau_s) best = h;
  }
  // The face offset by r to the free side: x + v τ = o1 + σ o with σ ∈ [0, 1].
  const Vec2 o1 = s.a_m + r * s.normal;
  const Vec2 o = s.b_m - s.a_m;
  const double det = Det(v, o);
  if (std::abs(det) > kEps) {
    const double tau = Det(o, x - o1) / det;
    const double sigma = Det(v, x - o1) / det;
    if (tau > 0 && sigma >= 0 && sigma <= 1 && tau < best.tau_s) {
      // τ = det(o, x − o1)/det(v, o), so ∂τ/∂x = (−o_y, o_x)/det(v, o).
      return PowerLawEnergySlope(tau, p) * Vec2(-o.y(), o.x()) / det;
    }
  }
  if (best.tau_s == kNoCollision) return Vec2::Zero();
  // The disc problem with w = end − x: ∂τ/∂x = −∂τ/∂w.
  return -PowerLawEnergySlope(best.tau_s, p) * best.grad_w;
}

}  // namespace hrisim
