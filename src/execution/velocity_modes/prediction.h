// What the projecting velocity modes share (§3.3.1, §3.4.1): the robot projected along its path,
// the humans linearly, and the candidate speeds; and the entry every built-in mode is registered
// with.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/params.h"
#include "common/registry.h"
#include "execution/velocity_modes/velocity_mode.h"

namespace hrisim {

// Robot position after t_s moving along `path` from its start, starting at v0 and changing speed
// towards v_target at most by accel (a constant-acceleration profile; stops at the path's end).
Vec2 ProjectAlongPath(const std::vector<Vec2>& path_m, double v0_mps, double v_target_mps, double accel_mps2,
                      double t_s);
// Smallest predicted centre-to-centre distance minus the humans' radii and the robot's radius
// (i.e. the predicted gap between bodies) over the horizon, for a robot heading for v_target.
// `spread_mps` inflates each human's predicted disc by spread·t (prediction uncertainty).
double PredictedGap(const VelocityInput& in, double v_target, double horizon_s, double step_s, double spread_mps,
                    double spread0_m);
// Candidate speeds, fastest first.
std::vector<double> Candidates(double max_speed, int count);

// Checks shared by the projecting modes.
template <typename Config>
inline void CheckProjection(const ConfigNode& node, const Config& c) {
  if (c.horizon_s <= 0 || c.step_s <= 0 || c.candidates < 1)
    node.Fail("horizon_s, step_s and candidates must be positive");
}

// A built-in entry: the mode's parameter table parses its map, `check` (if any) checks the result,
// the maker copies it into Mode(config).
template <typename Mode, typename Config>
Registry<VelocityModeFactory>::Entry VelocityModeEntry(std::string name, std::string description,
                                                       ParamTable<Config> table,
                                                       void (*check)(const ConfigNode&, const Config&) = nullptr) {
  std::vector<ParamInfo> info = table.Describe();
  return {std::move(name), std::move(description), std::move(info),
          [table, check](const ConfigNode& node) -> VelocityModeMaker {
            Config c;
            table.Parse(node, &c);
            if (check) check(node, c);
            return [c] { return std::make_unique<Mode>(c); };
          }};
}

}  // namespace hrisim
