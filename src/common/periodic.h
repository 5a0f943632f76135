// A periodic band of the floor (docs/crowds.md#periodic-corridor): along one axis, the interval
// [from_m, to_m) is closed on itself, so a crowd member leaving it at one end re-enters at the
// other with the same lateral position and velocity, and the people's interactions take the
// nearest image of each other (the minimum-image convention). Off by default; a scenario's
// `periodic:` key (docs/scenario-format.md#periodic) turns it on.
#pragma once

#include <cmath>

#include "common/types.h"

namespace hrisim {

struct PeriodicBand {
  int axis = -1;  // 0: x, 1: y; -1: no band (every function is then the identity)
  double from_m = 0.0, to_m = 0.0;

  bool on() const { return axis >= 0; }
  double length_m() const { return to_m - from_m; }
  // A point of the floor moved into the band (its lateral coordinate unchanged).
  Vec2 Wrap(Vec2 p) const {
    if (!on()) return p;
    double& c = p[axis];
    if (c < from_m || c >= to_m) {
      c = from_m + std::fmod(c - from_m, length_m());
      if (c < from_m) c += length_m();
      if (c >= to_m) c = from_m;  // fmod's rounding just below a multiple of the length
    }
    return p;
  }
  // The shortest of the difference vector's images: d with a multiple of the length removed
  // along the axis, so |d_axis| ≤ length / 2. A difference already that short is returned
  // exactly (the same bits), so motion inside the band is measured as without a band.
  Vec2 MinImage(Vec2 d) const {
    if (!on()) return d;
    double& c = d[axis];
    if (std::abs(c) > 0.5 * length_m()) c -= length_m() * std::round(c / length_m());
    return d;
  }
};

}  // namespace hrisim
