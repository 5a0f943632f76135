// The walking human's crossing decision and steering (docs/human-model.md), without MuJoCo:
// one person walking +x from (0, 0) to (11, 0) meets an agent driven by a script.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "agents/human_behaviours/walking.h"

namespace hrisim {
namespace {

struct Scripted {  // the other agent: position and yaw at time t
  std::function<Vec2(double)> at;
  std::function<double(double)> yaw;
  double radius_m = 0.26;
  bool is_human = false;
};

struct Outcome {
  double min_distance_m = 1e9;
  double max_lateral_m = 0.0;    // signed: the largest |y|, with its sign
  double min_speed_mps = 1e9;    // after reaching the preferred speed, away from the goal
  double t_person_cross_s = -1;  // the person's centre passes the other's line x = cross_x
  double t_other_cross_s = -1;   // the other's centre passes y = 0
  WalkingHuman::Role first_role = WalkingHuman::Role::kNone;
};

WalkingHumanConfig Config() {
  WalkingHumanConfig c;
  c.goal_m = {11, 0};
  c.preferred_speed_mps = 1.6;
  c.margin_sd_m = 0.0;  // deterministic decisions
  return c;
}

Outcome Cross(WalkingHumanConfig config, const Scripted& other, double cross_x, uint64_t seed = 1, double t_end = 10) {
  WalkingHuman h(Pose2{0, 0, 0}, 0.25, 0, config);
  Rng rng(seed);
  h.Reset(rng);
  Perception p;
  p.self = 0;
  p.agents.resize(2);
  p.agents[0].radius_m = 0.25;
  p.agents[0].is_human = true;
  p.agents[1].radius_m = other.radius_m;
  p.agents[1].is_human = other.is_human;
  const double dt = 0.01;
  Outcome out;
  Pose2 me = h.pose(), me_prev = me;
  bool reached = false;
  double other_y_prev = other.at(0).y();
  for (int step = 0; step * dt < t_end; ++step) {
    const double t = step * dt;
    const Vec2 o = other.at(t);
    if (step % 5 == 0) {  // 20 Hz
      p.t_s = t;
      p.agents[0].pose = me;
      p.agents[0].velocity_mps = (me.position() - me_prev.position()) / dt;
      p.agents[1].pose = {o.x(), o.y(), other.yaw(t)};
      p.agents[1].velocity_mps = (other.at(t + dt) - o) / dt;
      h.Observe(p);
      if (out.first_role == WalkingHuman::Role::kNone) out.first_role = h.role();
    }
    me_prev = me;
    me = h.PoseAt(t + dt, dt);
    const Vec2 o2 = other.at(t + dt);
    out.min_distance_m = std::min(out.min_distance_m, (me.position() - o2).norm());
    if (std::abs(me.y_m) > std::abs(out.max_lateral_m)) out.max_lateral_m = me.y_m;
    const double v = (me.position() - me_prev.position()).norm() / dt;
    if (v >= config.preferred_speed_mps - 1e-6) reached = true;
    if (reached && me.x_m < 10) out.min_speed_mps = std::min(out.min_speed_mps, v);
    if (out.t_person_cross_s < 0 && me.x_m >= cross_x) out.t_person_cross_s = t + dt;
    if (out.t_other_cross_s < 0 && other_y_prev > 0 && o2.y() <= 0) out.t_other_cross_s = t + dt;
    other_y_prev = o2.y();
    if (h.Status().done) break;
  }
  return out;
}

// A robot driving −y along x = 5.5 at 0.5 m/s from (5.5, y0), heading steady.
Scripted Robot(double y0, double speed = 0.5) {
  Scripted s;
  s.at = [y0, speed](double t) { return Vec2(5.5, y0 - speed * t); };
  s.yaw = [](double) { return -kPi / 2; };
  return s;
}

// The closest start of the steady robot that the person (seed 1) decides to pass in front of.
double FirstBoundary(const WalkingHumanConfig& c) {
  for (double y = 1.6; y < 3.5; y += 0.01)
    if (Cross(c, Robot(y), 5.5).first_role == WalkingHuman::Role::kFirst) return y;
  return 0;
}

TEST(WalkingHuman, RobotArrivingMuchEarlierIsLetPassFirstAndPassedBehind) {
  // The robot reaches y = 0 at 2.4 s, the person (5.5 m at 1.6 m/s) not before 3.4 s.
  const Outcome o = Cross(Config(), Robot(1.2), 5.5);
  EXPECT_EQ(o.first_role, WalkingHuman::Role::kBehind);
  ASSERT_GT(o.t_other_cross_s, 0);
  EXPECT_GT(o.t_person_cross_s, o.t_other_cross_s);  // the robot passed first
  EXPECT_GT(o.min_distance_m, 0.51);                 // no contact
  EXPECT_LT(o.min_distance_m, 0.9);                  // §3.4.4: close behind it
}

TEST(WalkingHuman, PersonArrivingMuchEarlierGoesFirstWithoutSlowing) {
  // The robot reaches y = 0 at 6 s, the person at ≈ 4 s.
  const Outcome o = Cross(Config(), Robot(3.0), 5.5);
  EXPECT_EQ(o.first_role, WalkingHuman::Role::kFirst);
  ASSERT_GT(o.t_person_cross_s, 0);
  EXPECT_TRUE(o.t_other_cross_s < 0 || o.t_person_cross_s < o.t_other_cross_s);
  EXPECT_GE(o.min_speed_mps, Config().preferred_speed_mps - 0.02);
}

TEST(WalkingHuman, YieldingCurvesBehindTheRobotNotOnlyBrakes) {
  // Over several people (seeded offsets), the path bends towards where the robot came from
  // (+y, behind it), and some keep walking while they do.
  WalkingHumanConfig c = Config();
  double largest = 0.0;
  int kept_walking = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Outcome o = Cross(c, Robot(1.2), 5.5, seed);
    ASSERT_EQ(o.first_role, WalkingHuman::Role::kBehind) << seed;
    if (std::abs(o.max_lateral_m) > 0.02) {
      EXPECT_GT(o.max_lateral_m, 0) << "seed " << seed << ": curved the wrong way";
    }
    largest = std::max(largest, o.max_lateral_m);
    if (o.min_speed_mps > 0.3) ++kept_walking;
    EXPECT_GT(o.min_distance_m, 0.51) << seed;
  }
  EXPECT_GT(largest, 0.1);
  EXPECT_GT(kept_walking, 0);
}

TEST(WalkingHuman, GoingFirstCurvesAwayFromTheRobotsApproach) {
  // A robot that would pass close behind the person: going first, the person bends away from
  // it (−y, the side the robot drives to) to gain clearance.
  const WalkingHumanConfig c = Config();
  const double y0 = FirstBoundary(c);
  ASSERT_GT(y0, 0);
  double largest = 0.0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Outcome o = Cross(c, Robot(y0 + 0.02), 5.5, seed);
    ASSERT_EQ(o.first_role, WalkingHuman::Role::kFirst) << seed;
    if (std::abs(o.max_lateral_m) > 0.02) {
      EXPECT_LT(o.max_lateral_m, 0) << "seed " << seed << ": curved the wrong way";
    }
    largest = std::max(largest, -o.max_lateral_m);
    EXPECT_GT(o.min_distance_m, 0.51) << seed;
  }
  EXPECT_GT(largest, 0.05);
}

TEST(WalkingHuman, BrakingRobotIsSeenGivingWay) {
  // At constant velocity this robot would be first (as in the first test), but it brakes from
  // the start at 0.4 m/s² and stops 0.9 m short of the person's line.
  Scripted s;
  s.at = [](double t) {
    const double v0 = 0.6, a = 0.2;
    const double tt = std::min(t, v0 / a);
    return Vec2(5.5, 1.8 - (v0 * tt - 0.5 * a * tt * tt));
  };
  s.yaw = [](double) { return -kPi / 2; };
  const Outcome o = Cross(Config(), s, 5.5);
  EXPECT_EQ(o.first_role, WalkingHuman::Role::kFirst);
  EXPECT_GT(o.min_speed_mps, 1.5);
}

TEST(WalkingHuman, RotatingRobotIsLessPredictable) {
  // The same straight motion, once with a steady heading and once with the base turning back
  // and forth (±0.3 rad): the person who goes first in front of the steady robot yields to the
  // rotating one.
  const double y0 = FirstBoundary(Config());
  ASSERT_GT(y0, 0);
  Scripted rot = Robot(y0);
  rot.yaw = [](double t) { return -kPi / 2 + 0.3 * std::sin(2 * kPi * t / 1.5); };
  EXPECT_EQ(Cross(Config(), Robot(y0), 5.5).first_role, WalkingHuman::Role::kFirst);
  EXPECT_EQ(Cross(Config(), rot, 5.5).first_role, WalkingHuman::Role::kBehind);
}

TEST(WalkingHuman, TwoWalkersKeepStraightAndAdaptSpeed) {
  // §3.3.2: people crossing at 90° keep their straight paths; the later one slows and passes
  // behind close to the other (≈ 0.4–0.5 m in the thesis; contact is 0.5 m here).
  Scripted other;  // a person walking −y along x = 8.5 at 1.4 m/s, at y = 0 after 5.6 s, ≈ 0.2 s before me
  other.at = [](double t) { return Vec2(8.5, 1.4 * (5.6 - t)); };
  other.yaw = [](double) { return -kPi / 2; };
  other.radius_m = 0.25;
  other.is_human = true;
  const Outcome o = Cross(Config(), other, 8.5);
  EXPECT_EQ(o.first_role, WalkingHuman::Role::kBehind);
  EXPECT_GT(o.t_person_cross_s, o.t_other_cross_s);
  EXPECT_LT(std::abs(o.max_lateral_m), 0.01);  // a straight path between people
  EXPECT_LT(o.min_speed_mps, Config().preferred_speed_mps - 0.2);
  EXPECT_GT(o.min_distance_m, 0.5);
  EXPECT_LT(o.min_distance_m, 0.8);
}

// The person walking +x from (0, 0) to (11, 0) among several scripted agents; the person's
// positions and the others' at each 10 ms step.
struct Walk {
  std::vector<double> t_s;
  std::vector<Vec2> me;
  std::vector<std::vector<Vec2>> others;  // [agent][step]
  // The smallest distance between the person and agent i over the walk.
  double MinDistance(std::size_t i) const {
    double best = 1e9;
    for (std::size_t k = 0; k < me.size(); ++k) best = std::min(best, (me[k] - others[i][k]).norm());
    return best;
  }
  double Extreme(double sign) const {  // the largest (+1) or smallest (−1) y of the person
    double best = -1e9;
    for (const Vec2& m : me) best = std::max(best, sign * m.y());
    return sign * best;
  }
  double TimeAt(bool person, std::size_t i, double x) const {  // first time its x reaches x
    for (std::size_t k = 0; k < me.size(); ++k)
      if ((person ? me[k] : others[i][k]).x() >= x) return t_s[k];
    return -1;
  }
};

Walk WalkAmong(const WalkingHumanConfig& config, const std::vector<Scripted>& agents, double t_end = 12) {
  WalkingHuman h(Pose2{0, 0, 0}, 0.25, 0, config);
  Rng rng(1);
  h.Reset(rng);
  Perception p;
  p.self = 0;
  p.agents.resize(1 + agents.size());
  p.agents[0].radius_m = 0.25;
  p.agents[0].is_human = true;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    p.agents[1 + i].radius_m = agents[i].radius_m;
    p.agents[1 + i].is_human = agents[i].is_human;
  }
  const double dt = 0.01;
  Walk w;
  w.others.resize(agents.size());
  Pose2 me = h.pose(), me_prev = me;
  for (int step = 0; step * dt < t_end && !h.Status().done; ++step) {
    const double t = step * dt;
    if (step % 5 == 0) {  // 20 Hz
      p.t_s = t;
      p.agents[0].pose = me;
      p.agents[0].velocity_mps = (me.position() - me_prev.position()) / dt;
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const Vec2 o = agents[i].at(t);
        p.agents[1 + i].pose = {o.x(), o.y(), agents[i].yaw(t)};
        p.agents[1 + i].velocity_mps = (agents[i].at(t + dt) - o) / dt;
      }
      h.Observe(p);
    }
    me_prev = me;
    me = h.PoseAt(t + dt, dt);
    w.t_s.push_back(t + dt);
    w.me.push_back(me.position());
    for (std::size_t i = 0; i < agents.size(); ++i) w.others[i].push_back(agents[i].at(t + dt));
  }
  return w;
}

Scripted Standing(Vec2 at) {
  Scripted s;
  s.at = [at](double) { return at; };
  s.yaw = [](double) { return 0.0; };
  return s;
}

// A group mate walking +x at 1.6 m/s on y = `y`, `ahead_m` ahead of the person, who walks at
// that speed from the start too (WalkingTogether).
Scripted Mate(double y, double ahead_m) {
  Scripted s;
  s.at = [y, ahead_m](double t) { return Vec2(ahead_m + 1.6 * t, y); };
  s.yaw = [](double) { return 0.0; };
  s.radius_m = 0.25;
  s.is_human = true;
  return s;
}

WalkingHumanConfig WalkingTogether() {
  WalkingHumanConfig c = Config();
  c.initial_speed_mps = 1.6;
  return c;
}

TEST(WalkingHuman, PassesAStandingRobotOnTheSideNoMateWalksOn) {
  // A robot stands on the person's line; the preferred side to walk around it is its left
  // (+y, keep right), where a group mate walks level with the person 0.6 m to the side: the
  // person takes the free side (−y) instead of stepping into the mate.
  const Walk w = WalkAmong(WalkingTogether(), {Standing({7, 0}), Mate(0.6, 0.0)});
  EXPECT_LT(w.Extreme(-1), -0.5);  // beside the robot on the right
  EXPECT_LT(w.Extreme(1), 0.05);   // never towards the mate
  EXPECT_GT(w.MinDistance(0), 0.51);
  EXPECT_GT(w.MinDistance(1), 0.5);
  // Without the mate it keeps right, walking around the robot on its left.
  const Walk alone = WalkAmong(WalkingTogether(), {Standing({7, 0})});
  EXPECT_GT(alone.Extreme(1), 0.5);
  EXPECT_GT(alone.MinDistance(0), 0.51);
}

TEST(WalkingHuman, WithBothSidesTakenFallsIntoLine) {
  // Mates on both sides: 0.2 m ahead on the preferred side (+y), 0.1 m behind on the other.
  // No side is free: the person goes by on the preferred side behind the mate there, and
  // touches nobody.
  const Walk w = WalkAmong(WalkingTogether(), {Standing({7, 0}), Mate(0.7, 0.2), Mate(-0.7, -0.1)});
  EXPECT_GT(w.Extreme(1), 0.5);
  EXPECT_GT(w.Extreme(-1), -0.05);
  EXPECT_GT(w.MinDistance(0), 0.51);
  EXPECT_GT(w.MinDistance(1), 0.5);
  EXPECT_GT(w.MinDistance(2), 0.5);
  ASSERT_GT(w.TimeAt(true, 0, 7.0), 0);
  EXPECT_LT(w.TimeAt(false, 1, 7.0), w.TimeAt(true, 0, 7.0));  // the mate ahead went by first
}

}  // namespace
}  // namespace hrisim
