#include "recordings/scores.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hrisim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The first time the simulated person is within radius of p (linear between samples), or NaN;
// *index is the sample after which it happens.
double FirstTimeWithin(const Track& sim, const Vec2& p, double radius_m, std::size_t* index) {
  const std::vector<TrackSample>& q = sim.samples;
  if (q.empty()) return kNaN;
  if ((q[0].pos_m - p).norm() <= radius_m) {
    *index = 0;
    return q[0].t_s;
  }
  for (std::size_t k = 1; k < q.size(); ++k) {
    if ((q[k].pos_m - p).norm() > radius_m) continue;
    // Solve |a + u d − p| = r for the smallest u in [0, 1].
    const Vec2 a = q[k - 1].pos_m - p, d = q[k].pos_m - q[k - 1].pos_m;
    const double A = d.squaredNorm(), B = 2 * a.dot(d), C = a.squaredNorm() - radius_m * radius_m;
    double u = 1.0;
    if (A > 0) u = std::clamp((-B - std::sqrt(std::max(0.0, B * B - 4 * A * C))) / (2 * A), 0.0, 1.0);
    *index = k - 1;
    return q[k - 1].t_s + u * (q[k].t_s - q[k - 1].t_s);
  }
  return kNaN;
}

// The path length of a track up to its first time within radius of p (linear between samples),
// or all of it if it never comes that close.
double PathLengthUntilWithin(const Track& track, const Vec2& p, double radius_m) {
  std::size_t k = 0;
  const double t = FirstTimeWithin(track, p, radius_m, &k);
  const std::vector<TrackSample>& q = track.samples;
  double length = 0.0;
  const std::size_t last = std::isnan(t) ? q.size() - 1 : k;
  for (std::size_t i = 1; i <= last; ++i) length += (q[i].pos_m - q[i - 1].pos_m).norm();
  if (!std::isnan(t)) length += (SimulatedPositionAt(track, t) - q[k].pos_m).norm();
  return length;
}

}  // namespace

Vec2 SimulatedPositionAt(const Track& simulated, double t_s) {
  const std::vector<TrackSample>& q = simulated.samples;
  if (t_s <= q.front().t_s) return q.front().pos_m;
  if (t_s >= q.back().t_s) return q.back().pos_m;
  return TrackAt(simulated, t_s, Interpolation::kLinear).pos_m;
}

double AverageDisplacementError(const Track& simulated, const Track& recorded) {
  double sum = 0.0;
  for (const TrackSample& s : recorded.samples) sum += (SimulatedPositionAt(simulated, s.t_s) - s.pos_m).norm();
  return sum / static_cast<double>(recorded.samples.size());
}

double FinalDisplacementError(const Track& simulated, const Track& recorded) {
  const TrackSample& last = recorded.samples.back();
  return (SimulatedPositionAt(simulated, last.t_s) - last.pos_m).norm();
}

double ArrivalTimeError(const Track& simulated, const Track& recorded, double arrival_radius_m) {
  std::size_t k = 0;
  const double t = FirstTimeWithin(simulated, recorded.samples.back().pos_m, arrival_radius_m, &k);
  return t - recorded.end_s();
}

double PathLengthRatio(const Track& simulated, const Track& recorded, double arrival_radius_m) {
  // Both paths end where they first come within the arrival radius of the recorded end, so a
  // simulated person walking the recorded path scores 1 (the recorded one walks on to its end).
  const double recorded_m = PathLengthUntilWithin(recorded, recorded.samples.back().pos_m, arrival_radius_m);
  if (!(recorded_m > 0)) return kNaN;
  return PathLengthUntilWithin(simulated, recorded.samples.back().pos_m, arrival_radius_m) / recorded_m;
}

double KolmogorovSmirnov(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) return kNaN;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  double d = 0.0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    d = std::max(d, std::fabs(i / na - j / nb));
  }
  return d;
}

std::vector<Proximity> PersonProximity(const std::vector<Track>& tracks) {
  std::vector<Proximity> out;
  out.reserve(tracks.size());
  for (const Track& me : tracks) {
    Proximity p{me.id, kInf, kInf, kInf};
    for (const Track& other : tracks) {
      if (&other == &me || other.end_s() < me.start_s() || other.start_s() > me.end_s()) continue;
      const bool mate = me.group >= 0 && other.group == me.group;
      double closest = kInf;
      for (const TrackSample& s : me.samples) {
        const TrackState o = TrackAt(other, s.t_s);
        if (o.present) closest = std::min(closest, (o.pos_m - s.pos_m).norm());
      }
      p.min_any_m = std::min(p.min_any_m, closest);
      double& kind = mate ? p.min_group_mate_m : p.min_stranger_m;
      kind = std::min(kind, closest);
    }
    out.push_back(p);
  }
  return out;
}

namespace {
double Of(const Proximity& p, Others others) {
  switch (others) {
    case Others::kGroupMates:
      return p.min_group_mate_m;
    case Others::kStrangers:
      return p.min_stranger_m;
    case Others::kAnyone:
      break;
  }
  return p.min_any_m;
}
}  // namespace

double CollisionShare(const std::vector<Proximity>& people, double radius_m, Others others) {
  if (people.empty()) return kNaN;
  std::size_t n = 0;
  for (const Proximity& p : people) n += Of(p, others) < 2 * radius_m;
  return static_cast<double>(n) / static_cast<double>(people.size());
}

std::vector<double> MinDistances(const std::vector<Proximity>& people, Others others) {
  std::vector<double> out;
  for (const Proximity& p : people)
    if (std::isfinite(Of(p, others))) out.push_back(Of(p, others));
  return out;
}

GroupSeparation SeparationByGroup(const std::vector<Proximity>& people) {
  const std::vector<double> mates = MinDistances(people, Others::kGroupMates);
  const std::vector<double> strangers = MinDistances(people, Others::kStrangers);
  return {Median(mates), Median(strangers), static_cast<int>(mates.size()), static_cast<int>(strangers.size())};
}

Track ConstantVelocityBaseline(const Track& recorded) {
  Track out;
  out.id = recorded.id;
  out.group = recorded.group;
  const TrackSample& first = recorded.samples.front();
  for (const TrackSample& s : recorded.samples)
    out.samples.push_back({s.t_s, first.pos_m + first.vel_mps * (s.t_s - first.t_s), first.vel_mps});
  return out;
}

Track StraightLineBaseline(const Track& recorded) {
  Track out;
  out.id = recorded.id;
  out.group = recorded.group;
  const TrackSample& first = recorded.samples.front();
  const Vec2 to = recorded.samples.back().pos_m;
  const double distance_m = (to - first.pos_m).norm();
  const double duration_s = recorded.duration_s();
  const double speed_mps = duration_s > 0 ? PathLength(recorded) / duration_s : 0.0;
  const Vec2 dir = distance_m > 0 ? Vec2((to - first.pos_m) / distance_m) : Vec2::Zero();
  const double arrival_s = speed_mps > 0 ? first.t_s + distance_m / speed_mps : first.t_s;
  bool arrived_sample = false;
  for (const TrackSample& s : recorded.samples) {
    if (s.t_s > arrival_s && !arrived_sample) {
      out.samples.push_back({arrival_s, to, Vec2::Zero()});
      arrived_sample = true;
    }
    if (s.t_s >= arrival_s) {
      if (s.t_s > arrival_s || !arrived_sample) out.samples.push_back({s.t_s, to, Vec2::Zero()});
      arrived_sample = true;
      continue;
    }
    out.samples.push_back({s.t_s, first.pos_m + dir * speed_mps * (s.t_s - first.t_s), dir * speed_mps});
  }
  return out;
}

}  // namespace hrisim
