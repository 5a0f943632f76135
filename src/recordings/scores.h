// Scoring simulated people against recorded ones (issue 25 part 4; docs/recordings.md#scores):
// pure functions of tracks. A simulated person is a Track too (its samples at whatever period
// the trial recorded), starting at its recorded person's first sample time.
#pragma once

#include <vector>

#include "recordings/recording.h"

namespace hrisim {

// The radius of a person for collision shares: hrisim's human capsule (`radius_m`'s default,
// docs/scenario-format.md). Two people collide when their centres are closer than 2 radii;
// with 0.25 m that is 0.5 m, the distance issue 25 quotes for the recordings (11–23 % of people).
inline constexpr double kScoringRadius_m = 0.25;
// A simulated person has arrived when its centre is this close to its recorded last position
// (hrisim's people reach a goal at about their radius).
inline constexpr double kArrivalRadius_m = 0.5;

// Positions of a simulated track are read with linear interpolation (it is sampled finely and
// may carry no velocities) and held at its ends: a person who arrived early stands at its goal.
Vec2 SimulatedPositionAt(const Track& simulated, double t_s);

// Average and final displacement error (m) over the recorded duration: the distance between
// the simulated and the recorded position at every recorded sample time, averaged (ADE), and
// at the last one (FDE).
double AverageDisplacementError(const Track& simulated, const Track& recorded);
double FinalDisplacementError(const Track& simulated, const Track& recorded);

// Simulated arrival time minus the recorded last sample time (s): arrival is the first time
// the simulated person comes within arrival_radius_m of the recorded last position (linear
// between its samples). NaN when it never arrives.
double ArrivalTimeError(const Track& simulated, const Track& recorded, double arrival_radius_m = kArrivalRadius_m);

// Simulated path length over the recorded path length, each up to its first time within
// arrival_radius_m of the recorded last position (all of the simulated one if it never gets
// there): a simulated person walking the recorded path scores 1. NaN when the recorded person
// did not move.
double PathLengthRatio(const Track& simulated, const Track& recorded, double arrival_radius_m = kArrivalRadius_m);

// The two-sample Kolmogorov–Smirnov statistic sup_x |F_a(x) − F_b(x)| of two empirical
// distributions (ties handled: both steps taken at one x before comparing). Non-finite values
// (a person who never had anyone near) are kept: +inf sorts last. NaN when either is empty.
double KolmogorovSmirnov(std::vector<double> a, std::vector<double> b);

// Each person's closest approach, centre to centre, checked at that person's own sample times
// against everyone present then (others read with TrackAt, Hermite, i.e. exact on a common
// sample grid). Group mates are tracks with the same group >= 0. +inf where nobody was present.
struct Proximity {
  int id = 0;
  double min_any_m;
  double min_group_mate_m;
  double min_stranger_m;
};
std::vector<Proximity> PersonProximity(const std::vector<Track>& tracks);

// Share of people whose closest approach is below 2 · radius_m (NaN for no people).
enum class Others { kAnyone, kGroupMates, kStrangers };
double CollisionShare(const std::vector<Proximity>& people, double radius_m = kScoringRadius_m,
                      Others others = Others::kAnyone);
// The closest approaches of one kind, people without such others left out (for KS and CDFs).
std::vector<double> MinDistances(const std::vector<Proximity>& people, Others others = Others::kAnyone);

// Group-mate against stranger separation: the median closest approach to a group mate (over
// people with a mate present at some time) and to a stranger.
struct GroupSeparation {
  double group_mate_median_m = 0.0;
  double stranger_median_m = 0.0;
  int people_with_mates = 0;
  int people_with_strangers = 0;
};
GroupSeparation SeparationByGroup(const std::vector<Proximity>& people);

// The baselines as tracks at the recorded sample times (issue 25 part 4).
// Constant velocity: p(t) = p₀ + v₀ (t − t₀) from the first recorded position and velocity.
Track ConstantVelocityBaseline(const Track& recorded);
// Straight line from the first to the last recorded position at the recorded mean speed (path
// length over duration); it stands at the end once there (a sample is added at its arrival).
Track StraightLineBaseline(const Track& recorded);

}  // namespace hrisim
