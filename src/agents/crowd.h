// The pedestrians of one trial stepped together (docs/crowds.md): one Crowd per trial, shared
// by the behaviours of its members (joined through the trial's SharedObjects), so every step
// computes all members' new velocities from the same state, through one spatial grid rebuilt
// per step. Models: the social force model (Helbing, Farkas & Vicsek 2000, or Helbing & Molnár 1995) with group forces
// (Moussaïd et al. 2010), ORCA (van den Berg et al. 2011), or the anticipatory power law
// (Karamouzas et al. 2014) with the same group forces; over any of them, a HuNavSim reaction
// to robots (Pérez-Higueras et al. 2023). Members are kinematic: the crowd integrates their
// velocities, the trial places their mocap bodies at p_k + v_k (t − t_k), continuous in time.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "crowd/obstacle_segments.h"
#include "crowd/orca.h"
#include "crowd/power_law.h"
#include "crowd/social_force.h"
#include "crowd/spatial_grid.h"

namespace hrisim {

enum class CrowdModel { kSocialForce, kOrca, kPowerLaw };
// The human behaviours of the crowd models, in CrowdModel's order: the values of a scenario's
// `crowd_model:` (docs/scenario-format.md#top-level), which switches every member to one of them.
inline constexpr std::array<const char*, 3> kCrowdModelBehaviours = {"social_force", "orca", "power_law"};

// HuNavSim's reactions to a robot (Pérez-Higueras et al. 2023, §III-B).
enum class Reaction { kRegular, kImpassive, kSurprised, kCurious, kScared, kThreatening };
const char* ReactionName(Reaction r);

// Defaults are HuNavSim's own (robotics-upo/hunav_sim, hunav_agent_manager: the trigger
// distances and timers of behavior_trees/BT<Reaction>Nav.xml, the speeds and forces of
// AgentManager::lookAtTheRobot / approximateRobot / avoidRobot / blockRobot); each reaction's
// set is ReactionDefaults(kind), listed by `hrisim list human_behaviours` (docs/crowds.md).
struct ReactionParams {
  Reaction kind = Reaction::kRegular;
  // A reaction runs while a robot is within detection_range_m and inside the field of view
  // (HuNavSim's IsRobotVisible: distance, then |bearing from the heading| ≤ π/2 + 0.17 rad),
  // until the robot has been seen for duration_s in all (HuNavSim's TimeExpiredCondition,
  // accumulated while visible); once: never again after that, otherwise the timer restarts.
  double detection_range_m = 4.0;
  double fov_deg = 2.0 * (90.0 + 0.17 * 180.0 / kPi);
  double duration_s = 30.0;
  bool once = true;
  // surprised (and curious, threatening close by): the turn towards the robot, at most this
  // fast (HuNavSim's lookAtTheRobot: π rad/s).
  double turn_rate_radps = kPi;
  // scared: walks at speed_mps (HuNavSim's avoidRobot: desired velocity 0.6 m/s) and is pushed
  // from the robot by scared_force_m3ps2 / (d − r), d the centre distance, r its own radius
  // (HuNavSim: 20 · forceSigmaObstacle, lightsfm's 0.2 m: 4 m²/s² … per metre of gap);
  // threatening: walks at speed_mps (blockRobot: 2.0 m/s).
  double speed_mps = 0.6;
  double scared_force_m3ps2 = 4.0;
  // ORCA has no forces (and HuNavSim no ORCA people): a scared ORCA person keeps this extra gap
  // to the robot instead, the gap at which the push above equals a walking person's largest
  // driving acceleration v⁰/τ (1.34 / 0.5 ≈ 2.7 m/s²): closer than that the push wins.
  double orca_scared_gap_m = 1.5;
  // curious: walks towards the robot at curious_speed_gain_ps · d (HuNavSim's approximateRobot:
  // 1.8 · d / max_dist_view_ 10 m) and stops facing it within stop_distance_m (1.5 m);
  // threatening: faces it within stop_distance_m (1.2 m) of a point threat_distance_m (1.1 m)
  // ahead of the robot, which it walks to.
  double curious_speed_gain_ps = 0.18;
  double stop_distance_m = 1.5;
  double threat_distance_m = 1.1;
};

// HuNavSim's values for one reaction (docs/crowds.md#reactions-to-robots-hunavsim).
ReactionParams ReactionDefaults(Reaction kind);

struct OrcaParams {
  // CrowdNav's pedestrians (Chen et al. 2019): neighbour distance 10 m, 10 neighbours, time
  // horizon 5 s against agents.
  double neighbor_dist_m = 10.0;
  int max_neighbors = 10;
  double time_horizon_s = 5.0;
  // Against walls: CrowdNav's 5 s was never used on a wall (its worlds have none), and a hard
  // obstacle line of horizon τ_obst caps the speed towards a wall d away at (d − r)/τ_obst: with
  // 5 s a person slows from 6 m before a wall, and crawls into a goal by it (docs/crowds.md#orca).
  // 0.15 s: the ORCA default of FusionCrowd (a Menge derivative, its ORCAComponent).
  double time_horizon_obst_s = 0.15;
  double safety_space_m = 0.0;
  // Added to the radii against a robot only: ORCA passes a non-reciprocating neighbour at exactly
  // the two radii, and a robot seen through the 20 Hz perception and extrapolated at its
  // perceived velocity is millimetres off its true place (measured on the crowd crossing: median
  // 0.6 mm, 99th percentile 4 mm, largest 8 mm over a crowd step), so every close pass touched
  // it. 0.01 m: CrowdNav's ORCA policy, which adds 0.01 m to every agent's radius
  // (docs/crowds.md#orca, "The robot's contacts").
  double robot_clearance_m = 0.01;
  // The preferred velocity plus a random vector of at most this length, drawn per step from the
  // member's stream: perfectly symmetric situations (a circle swap) are equilibria of ORCA,
  // which RVO2's own examples break the same way (a perturbation of 1e-4).
  double perturbation_mps = 1e-4;
};

struct CrowdMemberConfig {
  CrowdModel model = CrowdModel::kSocialForce;
  SocialForceParams sf;
  GroupForceParams group_forces;
  OrcaParams orca;
  PowerLawParams power_law;
  ReactionParams reaction;
  // Preferred speed ~ N(mean, sd) per trial, truncated to [0.5, 2] m/s (Helbing & Molnár
  // 1995 / Weidmann 1993: 1.34 ± 0.26 m/s).
  double preferred_speed_mps = 1.34;
  double speed_sd_mps = 0.26;
  // Robots act on me with this V⁰ (Helbing & Molnár 1995; 0: I do not see robots, CrowdNav's
  // invisible robot). Helbing et al. 2000 and the power law: any value > 0 makes a robot act as
  // a person; ORCA: a non-reciprocating neighbour.
  double robot_strength_m2ps2 = 2.1;
  std::vector<Vec2> goals_m;
  bool cycle = false;                         // walk the goals forever (enter and leave, the pool)
  Vec2 goal_jitter_m = Vec2::Zero();          // each leg's target: goal + U[−j, j] per axis
  double wait_min_s = 0.0, wait_max_s = 0.0;  // at each goal before the next leg
  double start_delay_s = 0.0, start_jitter_s = 0.0;
  // The velocity at trial start (0: from rest); a person scored against a recorded one starts
  // with the recorded first velocity (docs/human-validation.md).
  Vec2 initial_velocity_mps = Vec2::Zero();
  double goal_tolerance_m = 0.3;     // HuNavSim's goal_radius
  std::string group;                 // members with the same name walk as a group
  double group_spacing_m = 0.7;      // lateral slots of the group's targets
  double step_s = 0.02;              // crowd integration step (the crowd uses the smallest)
  double interaction_range_m = 3.0;  // neighbours farther than this are ignored (social force)
  // Set by the factory:
  int agent_index = -1;
  Pose2 start;
  double radius_m = 0.25;
  std::shared_ptr<const ObstacleSegments> walls;   // social force: the wall term's segments
  std::shared_ptr<const OrcaObstacles> obstacles;  // ORCA: the static geometry as polygons
  PeriodicBand periodic;                           // the scenario's (the same for every member)
};

// The farthest a member of this configuration looks for others (its model's neighbour range,
// and the collision count's reach): a periodic band must be at least twice as long.
double CrowdReach(const CrowdMemberConfig& c);

class Crowd {
 public:
  int Join(const CrowdMemberConfig& config);
  void Reset(int member, Rng& rng);
  void Perceive(const Perception& p);
  Pose2 PoseAt(int member, double t_s);

  bool done(int member) const { return members_[member].phase == Phase::kDone; }
  const char* state(int member) const;
  void AppendMetrics(int member, std::vector<std::pair<std::string, double>>* out) const;
  int size() const { return static_cast<int>(members_.size()); }

 private:
  enum class Phase { kWaiting, kWalking, kDone };
  struct Member {
    CrowdMemberConfig c;
    Rng rng{0};
    double v0_mps = 1.34;
    int group = -1;  // index into groups_
    int slot = 0;    // position within its group
    Phase phase = Phase::kWaiting;
    double wait_until_s = 0;
    std::size_t goal = 0;  // index of the goal walked to (or waited for)
    Vec2 target = Vec2::Zero();
    Vec2 p = Vec2::Zero(), v = Vec2::Zero();
    double yaw = 0;
    bool reacting = false;
    bool reaction_over = false;  // a `once` reaction that has run its duration
    double reacted_s = 0;
    // metrics
    int legs = 0;
    double leg_start_s = 0, leg_free_s = 0;
    double extra_sum_s = 0;
    double walked_m = 0, walking_s = 0;
    int collisions = 0;
  };
  struct Other {  // an agent of the trial that is not a member: robots, other humans
    int agent = -1;
    Vec2 p = Vec2::Zero(), v = Vec2::Zero();
    double yaw = 0, radius_m = 0;
    bool is_human = false;
    int group = -1;  // AgentView::group
  };
  void Step();
  void Transitions();
  void Depart(int i);
  Vec2 Desired(int i, const Other* robot, bool* face_robot);
  Vec2 SocialForceVelocity(int i, Vec2 desired, const std::vector<Other>& others);
  Vec2 BodyForces(int i, const std::vector<Other>& others);
  Vec2 MolnarForces(int i, Vec2 desired_dir, const std::vector<Other>& others);
  Vec2 ScaredPushes(int i, const std::vector<Other>& others, double range_m) const;
  Vec2 OrcaVelocity(int i, Vec2 desired, const std::vector<Other>& others);
  Vec2 PowerLawVelocity(int i, Vec2 desired, const std::vector<Other>& others);
  Vec2 GroupForces(int i, Vec2 walking_dir, const std::vector<Other>& others) const;
  void CountCollisions();
  // The periodic band's images (docs/crowds.md#periodic-corridor): ghosts of the members and
  // others within reach_m_ of an end, shifted by the band's length, appended to bodies_ and
  // others_ so every query finds each neighbour at its nearest image; a body's member.
  void AddImages();
  int MemberOf(int body) const {
    return body < static_cast<int>(members_.size()) ? body : image_of_[body - members_.size()];
  }

  std::vector<Member> members_;
  std::vector<std::vector<int>> groups_;
  std::vector<std::string> group_names_;
  std::vector<int> group_ids_;  // per group: its AgentView::group in the trial (-1: unknown)
  std::vector<Other> seen_;     // non-members at their last perception
  double seen_t_s_ = -1;
  std::vector<int> member_of_agent_;
  double t_k_ = 0, h_ = 0.02, range_m_ = 3.0;
  PeriodicBand band_;
  double reach_m_ = 0;         // the members' largest CrowdReach
  std::vector<int> image_of_;  // per ghost body (bodies_[members_.size() + k]): its member
  bool computed_ = false;
  bool has_orca_ = false, has_forces_ = false;  // members of ORCA, of the social force or power law
  SpatialGrid grid_;                            // cells of range_m_: the social force's and power law's range queries
  SpatialGrid orca_grid_;                       // cells for ORCA's k nearest (Crowd::Step)
  // Per-step buffers, kept across steps.
  struct Body {  // a member as its neighbours see it during a step, packed for the cache
    Vec2 p = Vec2::Zero(), v = Vec2::Zero();
    double radius_m = 0;
    bool orca = false;
  };
  std::vector<Body> bodies_;
  std::vector<Vec2> positions_;
  std::vector<int> near_;
  std::vector<std::pair<double, int>> nearest_;  // ORCA's neighbours: (d², member), nearest first
  std::vector<Other> others_;                    // the non-members where they are at this step
  std::vector<Vec2> next_v_;                     // the members' new velocities
  std::vector<char> face_;                       // whether each member turns to face the robot
  std::vector<Vec2> wall_points_;
  std::vector<int> wall_segments_;
  std::vector<OrcaLine> lines_;
  std::vector<std::pair<double, int>> obstacle_edges_;
  std::vector<std::pair<int, int>> touching_, touching_next_;
};

}  // namespace hrisim
