// timeseries/<trial>.csv: a trial's recorded trajectory (TrialOptions::record_trajectory), one
// row per sample: t_s, then per agent in world order <agent>.x_m, .y_m, .yaw_rad, .speed_mps,
// .plan_id, .state (execution state), .phase (velocity-mode phase, Fig 3.26) and .plan: the
// waypoints of a plan adopted since the previous row ("x y x y ..." in metres, cm precision,
// points within 1 cm of the line through their neighbours dropped), empty when the plan did not
// change, "-" when it became empty. The plan at time t is the last non-empty .plan at or before t.
// An agent that declared an intent (docs/external-planners.md#intent) has three more columns
// after .plan: .intent_path, .intent_predictions (tracks separated by ";") and .intent_text,
// filled in the rows where its intent changed ("-" for an empty part), empty in the others.
#pragma once

#include <string>
#include <vector>

#include "sim/trial.h"

namespace hrisim {

std::string FormatTimeseriesCsv(const Scenario& scenario, const TrialResult& result);

// The polyline with every point dropped that lies within tolerance_m of the simplified line
// (Douglas–Peucker); the first and last points are kept.
std::vector<Vec2> SimplifyPolyline(const std::vector<Vec2>& points_m, double tolerance_m);

}  // namespace hrisim
