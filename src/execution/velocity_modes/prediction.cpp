#include "execution/velocity_modes/prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.h"

namespace hrisim {

Vec2 ProjectAlongPath(const std::vector<Vec2>& path, double v0, double v1, double a, double t) {
  // Distance covered with speed moving linearly from v0 to v1 at rate a, then constant.
  const double ramp_s = a > 0 ? std::abs(v1 - v0) / a : 0.0;
  double s;
  if (t <= ramp_s) {
    const double v_t = v0 + (v1 > v0 ? a : -a) * t;
    s = 0.5 * (v0 + v_t) * t;
  } else {
    s = 0.5 * (v0 + v1) * ramp_s + v1 * (t - ramp_s);
  }
  return PointAtArcLength(path, s);
}

// Smallest predicted centre-to-centre distance minus the humans' radii and the robot's radius
// (i.e. the predicted gap between bodies) over the horizon, for a robot heading for v_target.
// `spread_mps` inflates each human's predicted disc by spread·t (prediction uncertainty).
double PredictedGap(const VelocityInput& in, double v_target, double horizon_s, double step_s, double spread_mps,
                    double spread0_m) {
  double gap = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t <= horizon_s + 1e-9; t += step_s) {
    const Vec2 r = ProjectAlongPath(*in.remaining_m, in.speed_mps, v_target, in.max_accel_mps2, t);
    for (const HumanEstimate& h : in.humans) {
      const Vec2 p = h.position_m + t * h.velocity_mps;
      gap = std::min(gap, (r - p).norm() - in.robot_radius_m - h.radius_m - spread0_m - spread_mps * t);
    }
  }
  return gap;
}

std::vector<double> Candidates(double max_speed, int count) {
  std::vector<double> v;
  for (int k = count; k >= 0; --k) v.push_back(max_speed * k / count);
  return v;
}

}  // namespace hrisim
