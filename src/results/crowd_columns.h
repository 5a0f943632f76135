// trials.csv with a crowd (docs/crowds.md#columns): beyond kPairColumnsMaxHumans people,
// per-person and per-pair columns give way to aggregates, so a row stays readable and every
// configuration of a sweep keeps one layout (the number of people does not vary in a sweep).
//  - per robot: the standard set's aggregates over the people (docs/metrics.md:
//    min_distance_to_humans_m, mean_distance_to_closest_human_m, share_intimate / personal /
//    social, the personal-space violations both ways, min_time_to_collision_s);
//  - per crowd: crowd.people, crowd.legs, crowd.mean_speed_mps (mean of the people's mean
//    walking speeds), crowd.mean_extra_time_s (per leg: time taken − straight line at the
//    preferred speed), crowd.collisions (contact onsets between two people); with replayed
//    people (behaviour replay), crowd.reacted and crowd.reacted_s (how many were handed to a
//    reactive model near a robot, and their summed time as such, docs/recordings.md#reacting).
#pragma once

#include <vector>

#include "results/trials_csv.h"

namespace hrisim {

bool UsesCrowdColumns(const Scenario& scenario);

void AppendCrowdColumns(const Scenario& scenario, const TrialResult& result, bool have, std::vector<MetricValue>* out);

}  // namespace hrisim
