#include "planning/social_costs.h"

#include <algorithm>
#include <cmath>

namespace hrisim {

double TruncatedGaussian(double d_m, double sigma_m, double cutoff_m) {
  if (d_m >= cutoff_m) return 0.0;
  const double g = std::exp(-0.5 * d_m * d_m / (sigma_m * sigma_m));
  const double g_cut = std::exp(-0.5 * cutoff_m * cutoff_m / (sigma_m * sigma_m));
  return std::max(0.0, (g - g_cut) / (1.0 - g_cut));
}

double SafetyCost(const HumanEstimate& h, Vec2 p_m, const SafetyParams& params) {
  const double d = (p_m - h.position_m).norm();
  if (d >= params.cutoff_m) return 0.0;
  const double c = std::cos(0.5 * kPi * d / params.cutoff_m);
  if (c <= 1e-9) return 0.0;  // exactly 0 at the radius, not cos(π/2)'s rounding error
  const double f = c * params.knee_m / (params.knee_m + d);
  return f * f * f;
}

double VisibilityCost(const HumanEstimate& h, Vec2 p_m, const VisibilityParams& params) {
  const Vec2 to_p = p_m - h.position_m;
  const double d = to_p.norm();
  // At the human itself the angle is undefined; safety owns that region.
  if (d < 1e-9 || d >= params.cutoff_m) return 0.0;
  const double off_axis_rad = std::abs(WrapAngle(std::atan2(to_p.y(), to_p.x()) - h.yaw_rad));
  if (off_axis_rad <= params.fov_half_angle_rad) return 0.0;
  const double g = params.back_gain_per_rad;
  const double angular =
      (1.0 + g * (off_axis_rad - params.fov_half_angle_rad)) / (1.0 + g * (kPi - params.fov_half_angle_rad));
  const double c = std::cos(0.5 * kPi * d / params.cutoff_m);
  return c <= 1e-9 ? 0.0 : std::min(1.0, angular) * c * c;
}

double HiddenZoneCost(const HumanEstimate& h, Vec2 p_m, const OccupancyGrid& grid, const HiddenZoneParams& params) {
  const double d = (p_m - h.position_m).norm();
  if (d >= params.range_m) return 0.0;
  if (LineOfSight(grid, h.position_m, p_m)) return 0.0;
  return 1.0 - d / params.range_m;
}

double PredictiveCost(const HumanEstimate& h, Vec2 p_m, const PredictiveParams& params) {
  const Vec2 rel = p_m - h.position_m;
  Vec2 axis;            // unit vector of the long half
  double sigma_long_m;  // σ of the long half
  if (h.moving()) {
    const double speed = h.velocity_mps.norm();
    axis = h.velocity_mps / speed;
    sigma_long_m = std::min(params.max_sigma_m, params.sigma_m + speed * params.lookahead_s);
  } else {
    axis = -Heading(h.yaw_rad);
    sigma_long_m = params.standing_back_sigma_m;
  }
  const double along = rel.dot(axis);
  const double across = rel.x() * axis.y() - rel.y() * axis.x();
  const double s_along = along >= 0.0 ? sigma_long_m : params.sigma_m;
  const double m2 = (along * along) / (s_along * s_along) + (across * across) / (params.sigma_m * params.sigma_m);
  // Same truncation as TruncatedGaussian, in Mahalanobis distance.
  return TruncatedGaussian(std::sqrt(m2), 1.0, params.cutoff_sigmas);
}

double ProjectedPathDistance(const HumanEstimate& h, Vec2 p_m) {
  return ProjectedPathDistance(h, MovingDirection(h), p_m);
}

double ProjectedPathDistance(const HumanEstimate& h, Vec2 u, Vec2 p_m) {
  const Vec2 rel = p_m - h.position_m;
  if (!h.moving()) return rel.norm();
  const double t = std::max(0.0, rel.dot(u));  // a ray: points behind the human project onto it
  return (rel - t * u).norm();
}

double ContextAngle(const HumanEstimate& h, Vec2 robot_heading) {
  const Vec2 inverted = -h.velocity_mps.normalized();
  // Eq. 3.4: acos already lies in [0, π], which is the "norm" the thesis applies.
  return std::acos(std::clamp(inverted.dot(robot_heading.normalized()), -1.0, 1.0));
}

// φ as §3.3.3's text states it, not as Eq. 3.5 is printed: the printed product (d_p − d_low)/d_high ·
// α/α_max is 0 at d_low and grows as the agents turn head-on, contradicting the thesis' own text
// (docs/models.md#eq-35-erratum). "0 when α ≥ α_max or d_p ≥ d_high" is a = 0 or s = 0.
double ContextFactor(const HumanEstimate& h, Vec2 p_m, Vec2 robot_heading, const ContextParams& params) {
  if (!h.moving()) return 1.0;  // ĥd undefined
  return ContextDistanceFactor(h, p_m, params) * ContextAngleFactor(h, robot_heading, params);
}

double ContextDistanceFactor(const HumanEstimate& h, Vec2 p_m, const ContextParams& params) {
  return ContextDistanceFactor(h, MovingDirection(h), p_m, params);
}

double ContextDistanceFactor(const HumanEstimate& h, Vec2 direction, Vec2 p_m, const ContextParams& params) {
  const double d_p = ProjectedPathDistance(h, direction, p_m);
  if (d_p >= params.d_high_m) return 0.0;
  return d_p <= params.d_low_m ? 1.0 : (params.d_high_m - d_p) / (params.d_high_m - params.d_low_m);
}

double ContextAngleFactor(const HumanEstimate& h, Vec2 robot_heading, const ContextParams& params) {
  const double alpha = ContextAngle(h, robot_heading);
  return alpha >= params.alpha_max_rad ? 0.0 : 1.0 - alpha / params.alpha_max_rad;
}

double StaticSocialCost(const HumanEstimate& h, Vec2 p_m, const OccupancyGrid& grid, const StaticCostParams& params) {
  return StaticSocialCost(h, p_m, grid, params, true);
}

double StaticSocialCost(const HumanEstimate& h, Vec2 p_m, const OccupancyGrid& grid, const StaticCostParams& params,
                        bool occluders_near) {
  // Eq. 2.1; hidden zones last because line of sight is the expensive one, and it cannot raise
  // the max once another function has reached its bound. Without an occluder near, every line of
  // sight is clear and HiddenZoneCost is 0: max(c, weight · 0) is c (c ≥ 0).
  double c =
      std::max(SafetyCost(h, p_m, params.safety), params.visibility_weight * VisibilityCost(h, p_m, params.visibility));
  if (occluders_near) {
    const double d = (p_m - h.position_m).norm();
    if (c < params.hidden_weight * (1.0 - d / params.hidden.range_m))
      c = std::max(c, params.hidden_weight * HiddenZoneCost(h, p_m, grid, params.hidden));
  }
  return c < params.zero_below ? 0.0 : c;
}

double StaticCostRange(const StaticCostParams& params) {
  return std::max({params.safety.cutoff_m, params.visibility.cutoff_m, params.hidden.range_m});
}

double UnoccludedStaticCostRange(const StaticCostParams& params) {
  const double cutoff_m = std::max(params.safety.cutoff_m, params.visibility.cutoff_m);
  if (!(params.zero_below > 0.0)) return cutoff_m;
  // Upper bounds of the two terms at distance d, each non-increasing in d: safety itself, and
  // visibility with its angular factor at its maximum 1 (VisibilityCost is min(1, ·) · c · c,
  // and (m · c) · c ≤ c · c in floating point for m ≤ 1).
  const HumanEstimate at_origin;
  const auto bound = [&](double d) {
    const double safety = SafetyCost(at_origin, Vec2(d, 0.0), params.safety);
    double visibility = 0.0;
    if (d < params.visibility.cutoff_m) {
      const double c = std::cos(0.5 * kPi * d / params.visibility.cutoff_m);
      if (c > 1e-9) visibility = std::max(0.0, params.visibility_weight) * (c * c);
    }
    return std::max(safety, visibility);
  };
  if (bound(0.0) < params.zero_below) return 0.01;
  double lo = 0.0, hi = cutoff_m;  // bound(lo) ≥ zero_below; beyond hi both terms are 0
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (bound(mid) >= params.zero_below ? lo : hi) = mid;
  }
  return std::min(cutoff_m, hi + 0.01);
}

double PredictiveCostRange(const HumanEstimate& h, const PredictiveParams& params) {
  double sigma_long_m = params.standing_back_sigma_m;
  if (h.moving()) {
    sigma_long_m = std::min(params.max_sigma_m, params.sigma_m + h.velocity_mps.norm() * params.lookahead_s);
  }
  return params.cutoff_sigmas * std::max(params.sigma_m, sigma_long_m);
}

}  // namespace hrisim
