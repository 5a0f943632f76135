// Walking human model for E5 (thesis §3.4) and the human–human reference (§3.3.2): a person who,
// at a crossing, decides once who goes first and then steers a curved path and adapts its speed
// to that decision. Equations, parameters and sources: docs/human-model.md.
//
//  - Conflict: another agent is predicted (constant velocity) to come within
//    contact + conflict_margin_m of me walking my line at my preferred speed, and I would reach the
//    crossing point within decision_horizon_s (Olivier et al. 2012; Karamouzas et al. 2014).
//  - Decision: the signed predicted passing distance (Olivier et al. 2012's minimal predicted
//    distance, > 0 when I would pass in front), me at my preferred speed on my line, the other
//    at its current speed, the worst over the heading range I allow it. A robot that rotates
//    widens that range (less predictable, §3.4.4); a robot braking so that it stops before my
//    lane is giving way (§3.4.1). Against a person I go first iff I would pass in front
//    (Olivier et al. 2012); against a robot iff I would pass in front without touching it,
//    plus a margin drawn per trial (walkers give way to robots: Vassallo et al. 2017).
//  - Several agents: the crossing I would reach first is decided; one reached sooner replaces
//    a standing decision, the displaced one is decided anew afterwards.
//  - Commitment: the choice is kept until the passing distance crosses the bar by
//    hysteresis_m the other way, and a change to going first only while short of its lane.
//  - Steering: Fajen & Warren (2003) goal dynamics towards an aim point at the crossing,
//    offset away from the robot's approach when going first, behind the robot when yielding;
//    then towards the goal. Against other people the offset is 0 (§3.3.2: straight paths).
//  - Speed: going first, at least the preferred speed (up to max_speed_factor); passing
//    behind, the speed that reaches the other's lane just as its centre has left mine by
//    contact + behind_gap_m.
//  - Side by side (docs/human-model.md#passing-side-by-side): an agent met head-on, one slower
//    ahead on my way, or one standing in it is not crossed in order but passed beside it, just
//    far enough sideways for contact + pass_gap_m, on the side the other already leaves open,
//    else the preferred side (passing_side: right, Moussaïd et al. 2009; overtaking on the
//    other side). A standing robot gives way: the person goes and walks around it.
//    A side is taken only if it is free over the pass: no other agent within contact +
//    pass_gap_m of where I would walk, and no wall within my body. When neither is free I fall
//    into line on the side chosen as usual: behind the agent walking there if it is ahead of me,
//    in front of it if it is behind (Moussaïd et al. 2010: walking groups turn from abreast into
//    a line where there is no room; docs/human-model.md, "Groups and occupied sides").
#pragma once

#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "agents/human_agent.h"
#include "common/params.h"
#include "crowd/obstacle_segments.h"

namespace hrisim {

struct WalkingHumanConfig {
  Vec2 goal_m = Vec2::Zero();
  double preferred_speed_mps = 1.5;  // §3.4.3: participants walked 1.5–1.7 m/s on average
  double speed_jitter = 0.0;         // per-trial preferred speed factor in [1 - j, 1 + j]
  double max_speed_factor = 1.3;     // may speed up to pass in front (Olivier et al. 2013)
  double max_accel_mps2 = 1.5;       // §3.3.2: speed changes happen within about 1 s
  double step_s = 0.1;               // prediction step of the safety check
  double start_delay_s = 0.0;
  double start_jitter_s = 0.0;
  // Speed at trial start, towards the goal (0: from rest, as E5's participants); a person scored
  // against a recorded one starts at the recorded first speed (docs/human-validation.md).
  double initial_speed_mps = 0.0;
  // -- conflict detection
  // Interactions start when the predicted minimum distance falls below ≈ 1 m centre to centre
  // between walkers, i.e. ≈ 0.5 m beyond contact (Olivier et al. 2012); against a robot the
  // same 0.5 m beyond contact of the two discs.
  double conflict_margin_m = 0.5;
  // Karamouzas et al. (2014): the interaction energy is cut off at a time to collision of
  // τ0 ≈ 3 s; walkers do not react to conflicts further ahead.
  double decision_horizon_s = 3.0;
  // -- decision
  // Against a robot a person goes first only if, at its own pace, it would pass in front of it
  // by at least contact + this margin, drawn per trial ~ N(mean, sd). Between walkers the
  // one who would pass first does (Olivier et al. 2012: the sign of the minimal predicted
  // distance); walkers give way to a robot even when they would pass first (Vassallo et al.
  // 2017), so against a robot the bar is at least not touching it: mean 0. sd: people differ
  // in the gaps they accept (gap-acceptance models draw a critical gap per person).
  double margin_mean_m = 0.0;
  double margin_sd_m = 0.2;
  double hysteresis_m = 0.3;  // how far the passing distance must cross the bar the other way
  // Heading range a person allows a robot that drives straight (perception of a heading is
  // about this precise); a robot's observed heading changes over rotation_window_s add to it.
  double heading_uncertainty_deg = 5.0;
  double rotation_window_s = 2.0;
  // A robot whose observed deceleration would stop it before my lane gives way; decelerations
  // below this are not read as braking (speed noise).
  double min_braking_mps2 = 0.1;
  // -- steering and clearances
  double behind_gap_m = 0.1;  // §3.4.4: participants passed behind "almost touching"
  double front_gap_m = 0.2;   // extra body gap kept when crossing in front
  // Lateral offset of the aim point at the crossing against a robot, per trial
  // max_offset_m · u², u ~ U[0, 1): §3.4.4 most participants walked straight, very few
  // consistently curved away from the robot's approach.
  double max_offset_m = 0.6;
  // Fajen & Warren (2003) goal component: ψ̈ = −b ψ̇ − k_g (ψ − ψ_g)(e^{−c1 d_g} + c2).
  double steer_b = 3.25;
  double steer_kg = 7.5;
  double steer_c1 = 0.4;
  double steer_c2 = 0.4;
  double goal_tolerance_m = 0.05;
  // -- passing side by side (head-on, overtaking, standing in my way)
  // Head-on, step to this side ("right" or "left"); overtaking or passing a standing agent, go
  // by on the other side. Walkers in France and Germany prefer the right (Moussaïd et al. 2009's
  // head-on avoidance experiments; Helbing 1991 models it as an asymmetric avoidance).
  std::string passing_side = "right";
  // Paths within this angle of parallel (or antiparallel) are passed side by side: there is no
  // crossing point to decide an order on. Not measured: between head-on (0°) and the 45°
  // crossings that are crossed in order (docs/human-model.md).
  double pass_angle_deg = 30.0;
  // Sideways body gap kept passing beside an agent (§3.4.4: people dislike being passed close).
  double pass_gap_m = 0.2;
  // When neither side has pass_gap_m free (e.g. between two people standing side by side), the
  // smaller gap a person accepts to get through. Not measured: 5 cm, more than the last-resort
  // check's 2 cm so that the steering, not that check, keeps the bodies apart.
  double squeeze_gap_m = 0.05;
};

class WalkingHuman : public HumanBehaviour {
 public:
  enum class Role { kNone, kFirst, kBehind };
  // The side of me an agent passed side by side is on (kNoPass: none).
  static constexpr int kNoPass = 0, kOnMyLeft = 1, kOnMyRight = -1;

  // walls: the world's static geometry, for the sideways space passing beside an agent (may be
  // null: no walls).
  WalkingHuman(Pose2 start, double radius_m, int self, WalkingHumanConfig config,
               std::shared_ptr<const ObstacleSegments> walls = nullptr);
  void Reset(Rng& rng) override;
  void Observe(const Perception& perception) override;
  Pose2 PoseAt(double t_s, double dt_s) override;
  AgentStatus Status() const override;
  void AppendMetrics(AgentMetrics* out) const override;

  Role role() const { return role_; }
  int pass_side() const { return pass_side_; }  // kOnMyLeft / kOnMyRight while passing, else kNoPass
  double accepted_margin_m() const { return margin_m_; }
  double last_pass_m() const { return pass_m_; }
  Pose2 pose() const { return {pos_.x(), pos_.y(), yaw_}; }

 private:
  struct Seen {  // what this person remembers of the other agent it is resolving a crossing with
    double t_s;
    Vec2 p;
    double yaw;
  };
  struct Conflict {  // the other agent's crossing of my line, from my current position
    bool exists = false;
    bool passed = false;    // committed: the crossing is over
    Vec2 c = Vec2::Zero();  // crossing point on my line
    Vec2 u = Vec2::Zero();  // the other's unit direction of motion
    double clear_m = 0;     // contact distance of the two discs
    double along_c_m = 0;   // c along my line from my start
    double t_me_s = 0;      // I reach c (centre) at my preferred speed
    double t_in_s = 0;      // its earliest arrival within clear_m of my line (∞: gives way)
    double lead_s = 0;      // its earliest arrival at c minus mine (∞: it gives way)
    double pass_m = 0;      // signed predicted passing distance, > 0 in front of it (∞: gives way)
    double t_out_s = 0;     // its centre has left my lane by clear_m + behind_gap_m
    bool robot = false;
  };
  struct Beside {  // another agent passed side by side, in my line's frame
    bool exists = false;
    bool head_on = false;  // it comes towards me (else it goes my way slower, or stands)
    double along_m = 0;    // its position along my line, from my start
    double lateral_m = 0;  // its position across my line (+: left of my direction)
    double t_level_s = std::numeric_limits<double>::infinity();  // until its body and mine overlap along my line
    double need_m = 0;       // centre distance to keep sideways: contact + pass_gap_m
    double ahead_m = 0;      // its position along my line ahead of mine
    double closing_mps = 0;  // the rate I gain on it along my line
  };
  struct SideSpace {    // who, if anyone, is in the way on one side over the pass
    bool wall = false;  // my body would be in a wall
    int agent = -1;     // the agent within contact + pass_gap_m of my path first, -1 none
    double t_s = std::numeric_limits<double>::infinity();  // when
    bool Free() const { return !wall && agent < 0; }
  };
  // The velocity of agent j over the last moments seen.
  Vec2 SeenVelocity(const Perception& p, int j) const;
  // committed: about the agent already decided on (no distance test; standing = giving way).
  Conflict Assess(const Perception& p, int j, bool committed) const;
  // committed: about the agent being passed (no conflict test, only whether it is behind me).
  Beside AssessBeside(const Perception& p, int j, bool committed) const;
  // My lateral position passing on `side` with gap_m between our bodies.
  double BesideTarget(const Beside& b, int side, double gap_m) const;
  // The space on `side` while I pass b at my preferred speed, everyone else at constant velocity.
  SideSpace Space(const Perception& p, int passed, const Beside& b, int side, double gap_m) const;
  // The side to pass b on, the space there and the body gap it leaves (pass_gap_m, or
  // squeeze_gap_m where only that is free).
  int ChooseSide(const Perception& p, int passed, const Beside& b, SideSpace* space, double* gap_m) const;
  // Falling into line on a side another agent walks on: the speed that puts me need behind it
  // (it is ahead) or need in front of it (behind) when I come level with the one passed.
  double LineSpeed(const Perception& p, int k, const Beside& b) const;
  double StoppingM() const;                  // my stopping distance from my preferred speed
  void PassBeside(const Perception& p);      // the nearest side-by-side encounter steers the aim
  double Required(const Conflict& k) const;  // passing distance needed to go first
  // The agent (not `skip` while a decision stands) I would reach the crossing with first
  // within the decision horizon, and its conflict; -1 without one.
  int NearestConflict(const Perception& p, int skip, Conflict* best) const;
  void Decide(const Perception& p, int j, const Conflict& k);  // my role against j, from k
  double SafeSpeed(const Perception& p, double v_wanted) const;

  Pose2 start_;
  double radius_m_;
  int self_;
  WalkingHumanConfig config_;
  std::shared_ptr<const ObstacleSegments> walls_;
  Vec2 dir_ = Vec2::UnitX();  // my line, start → goal
  double preferred_mps_ = 1.5;
  double start_s_ = 0.0;
  double margin_m_ = 0.0;
  double offset_m_ = 0.0;
  // state
  Vec2 pos_ = Vec2::Zero();
  double yaw_ = 0.0, yaw_rate_ = 0.0;
  double v_mps_ = 0.0, target_mps_ = 0.0;
  Vec2 aim_ = Vec2::Zero();
  bool done_ = false;
  Role role_ = Role::kNone;
  int other_ = -1;     // the agent the decision is about
  Conflict last_;      // its last assessment
  double side_ = 1.0;  // the side of my line it came from
  double pass_m_ = std::numeric_limits<double>::quiet_NaN();
  int decisions_ = 0;              // 1 + changes of mind
  Role first_role_ = Role::kNone;  // the first decision of the trial (metrics)
  double first_pass_m_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::deque<Seen>> seen_;
  double min_speed_mps_ = 0.0;
  bool started_ = false;
  int pass_other_ = -1;      // the agent being passed side by side
  int pass_side_ = kNoPass;  // which side of me it is on
};

const ParamTable<WalkingHumanConfig>& WalkingHumanParamTable();
std::function<std::unique_ptr<HumanBehaviour>()> PrepareWalkingHuman(const ConfigNode& params,
                                                                     const AgentContext& context);

}  // namespace hrisim
