// Plain geometric types shared by every layer. Planar world: x, y on the floor, yaw about +z.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace hrisim {

using Vec2 = Eigen::Vector2d;

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  Vec2 position() const { return {x_m, y_m}; }
};

constexpr double kPi = 3.14159265358979323846;

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a_rad) {
  a_rad = std::fmod(a_rad + kPi, 2.0 * kPi);
  if (a_rad < 0.0) a_rad += 2.0 * kPi;
  return a_rad - kPi;
}

inline Vec2 Heading(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

}  // namespace hrisim
