// One trial: perceive → control → actuate → step → record, until every agent with a goal has
// reached it, a timeout, or the deadlock rule (docs/architecture.md#trial-outcomes). The world is shared and read-only;
// the trial owns its mjData, its agents and its random generator.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crowd/spatial_grid.h"
#include "sim/freezing.h"
#include "sim/motion_metrics.h"
#include "sim/outcome.h"
#include "sim/scenario.h"
#include "world/integrator.h"
#include "world/person_culling.h"
#include "world/sleep.h"

namespace hrisim {

struct AgentResult {
  std::string name;
  AgentOutcome outcome = AgentOutcome::kNoGoal;
  double time_to_goal_s = std::numeric_limits<double>::quiet_NaN();
  double path_length_m = 0.0;
  double stopped_time_s = 0.0;         // speed below v_stop while its goal is still open
  int collisions = 0;                  // contact onsets with other agents or static obstacles
  int radius_overlaps = 0;             // onsets of a centre distance below the sum of the radii, with another agent
  std::vector<double> min_distance_m;  // centre to centre, per agent in world order (NaN for self)
  MotionSummary motion;
  // The standard set (docs/metrics.md), from the above, the motion summary and the reference path.
  double success = std::numeric_limits<double>::quiet_NaN();  // 1: reached its goal without collision; NaN: no goal
  double collision = 0.0;                                     // 1: a contact onset or a radius overlap
  double shortest_path_m = std::numeric_limits<double>::quiet_NaN();
  double path_efficiency = std::numeric_limits<double>::quiet_NaN();  // shortest / max(driven, shortest), when reached
  double spl = std::numeric_limits<double>::quiet_NaN();  // success × path efficiency (Anderson et al. 2018)
  double path_irregularity_rad = std::numeric_limits<double>::quiet_NaN();     // rotation beyond the reference's
  double min_distance_to_humans_m = std::numeric_limits<double>::quiet_NaN();  // robots: to the closest human
  // The freezing robot (docs/metrics.md#freezing), robots with goals: time standing although a
  // path existed; and, after a deadlock or a timeout, 1 when it stood at the end although a path
  // existed then (0 when none did or it did not stand).
  double freezing_s = std::numeric_limits<double>::quiet_NaN();
  double frozen_at_end = std::numeric_limits<double>::quiet_NaN();
  // Counterfactual cost (docs/metrics.md#counterfactual): this run minus the same seed's run
  // without the agents under study; NaN when not run or not applicable.
  double cf_extra_time_to_goal_s = std::numeric_limits<double>::quiet_NaN();
  double cf_extra_path_length_m = std::numeric_limits<double>::quiet_NaN();
  double cf_extra_rotation_rad = std::numeric_limits<double>::quiet_NaN();
  double cf_min_speed_drop_mps = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::pair<std::string, double>> extra;            // the controller's or behaviour's own metrics
  std::vector<std::pair<std::string, std::string>> extra_text;  // ... and its text ones
};

struct TrajectorySample {
  double t_s = 0.0;
  std::vector<Pose2> poses;
  std::vector<double> speeds_mps;            // mean speed since the previous sample (path length / time)
  std::vector<int> plan_ids;                 // -1 for agents without a plan
  std::vector<const char*> states;           // the agents' execution states (static strings)
  std::vector<const char*> velocity_phases;  // their velocity modes' phases ("" without one)
  // The plans adopted since the previous sample: (agent index, waypoints), each agent's first
  // plan at the first sample it has one (the replay draws the last plan at or before a time).
  std::vector<std::pair<std::size_t, std::vector<Vec2>>> new_plans;
  // The intents declared since the previous sample (agent index, intent), the same way.
  std::vector<std::pair<std::size_t, AgentIntent>> new_intents;
};

struct TrialResult {
  std::string scenario;
  uint64_t seed = 0;
  TrialOutcome outcome = TrialOutcome::kError;
  bool finished = false;  // false for a trial stopped before its end (renders at --at)
  std::string message;    // error text or MuJoCo warnings
  double sim_time_s = 0.0;
  long steps = 0;
  std::vector<AgentResult> agents;
  std::vector<TrajectorySample> trajectory;    // when TrialOptions::record_trajectory
  std::vector<std::vector<Vec2>> final_plans;  // per agent, the plan it followed last (may be empty)
  // After a deadlock or a timeout: the agents with an open goal that stood at the end (in a
  // failure-to-progress episode, docs/metrics.md#freezing), in the world's order.
  std::vector<std::string> standing_at_end;
};

struct TrialOptions {
  bool record_trajectory = false;
  // The store the trial's agents join (BuildAgents), when its runner shares something with them:
  // an in-process driver's slot (agents/robot_controllers/in_process.h, docs/python.md).
  SharedObjects* objects = nullptr;
};

class Trial {
 public:
  Trial(const Scenario& scenario, uint64_t seed, TrialOptions options = {});
  ~Trial();
  Trial(const Trial&) = delete;
  Trial& operator=(const Trial&) = delete;

  // One physics step; false once the trial has ended (then Step() does nothing).
  bool Step();
  // Steps until sim time reaches t_s or the trial ends.
  void RunUntil(double t_s);
  bool finished() const { return outcome_.has_value(); }
  // True when the next Step() runs agent i's Control (its control rate and phase): a driver
  // deciding for that agent pauses here (docs/python.md).
  bool ControlDue(std::size_t agent) const {
    return !finished() && steps_ % control_every_steps_[agent] == control_phase_steps_[agent];
  }
  // Agent i's metrics so far (collisions, radius overlaps, path length, minimum distances).
  const AgentResult& running_result(std::size_t agent) const { return results_[agent]; }
  const Scenario& scenario() const { return scenario_; }
  long steps() const { return steps_; }
  std::optional<TrialOutcome> outcome() const { return outcome_; }  // set once finished
  double time_s() const;
  const mjData* data() const { return d_; }
  const ItemSleep& item_sleep() const { return sleep_; }
  // What the agents perceive now: every agent's pose, velocity and radius (ground truth).
  const Perception& perception() {
    Perceive();
    return perception_;
  }
  TrialResult Result() const;

 private:
  void Perceive();
  void ReadStatus();  // status_ from every agent, after the agents have acted; state_since_s_
  void SampleMotion();
  void Record();
  void UpdateMetrics();
  void UpdateAllPairs();   // TimingConfig::PairDistances::kAll: every pair's distance and overlap
  void UpdateNearPairs();  // kRobots: the robots' pairs' distances; overlaps through the grid
  void CountContacts();
  void CheckEnd();
  // Who stood when a deadlock or a timeout ended the trial, and which robots were frozen then.
  void AttributeEnd();
  // A deadlock's or timeout's message: every agent that did not finish, where it is, its state
  // and for how long (docs/metrics.md#outcome-messages).
  std::string UnfinishedAgents() const;
  bool PathExistsNow(std::size_t robot);  // the freezing check for agent `robot` (it has a PathCheck)
  // Ends the trial as `error`, the message naming the trial, the step and the agent.
  void Fail(std::size_t agent, const std::string& what);
  void NotifyEnd();  // Agent::End with the outcome

  const Scenario& scenario_;
  ItemSleep sleep_;  // before m_: it owns the model this trial steps
  const mjModel* m_;
  PhysicsStepper stepper_;  // TimingConfig::integrator over m_
  // Beyond kPairColumnsMaxHumans people: people far from anything that moves leave MuJoCo's
  // collision pass (world/person_culling.h); null otherwise.
  std::unique_ptr<PersonCulling> culling_;
  mjData* d_ = nullptr;
  uint64_t seed_;
  TrialOptions options_;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::vector<AgentStatus> status_;  // per agent, since its last Actuate (metrics, end checks, records)
  // Per agent, when its state (AgentStatus::state, velocity_phase, waiting_for) last changed.
  std::vector<double> state_since_s_;
  std::vector<long> control_every_steps_;
  std::vector<long> control_phase_steps_;  // TimingConfig::control_phase_jitter
  Perception perception_;
  std::vector<int> group_of_agent_;  // AgentView::group while present
  std::vector<Pose2> poses_;
  std::vector<uint8_t> present_;  // AgentStatus::present after the last step (absent: no motion, no distances)
  std::vector<Vec2> velocities_;
  std::vector<AgentResult> results_;
  std::vector<Vec2> progress_anchor_;
  std::vector<double> progress_anchor_t_;
  std::vector<std::size_t> in_contact_;  // pairs in contact after the last step (CountContacts)
  std::vector<std::size_t> touching_;    // this step's, then swapped in
  std::vector<uint8_t> overlapping_;     // n^2 pairs: centre distance below the sum of radii
  // Per pair i < j at i·n + j: the smallest squared centre distance so far. sqrt is monotonic
  // and correctly rounded, so the square root of the smallest square is the smallest distance
  // bit for bit; Result() writes it into each AgentResult::min_distance_m.
  std::vector<double> min_distance2_m2_;
  bool all_pair_distances_ = true;   // TimingConfig::pair_distances resolved
  std::vector<std::size_t> robots_;  // the agents that are not people (kRobots: their rows)
  // kRobots' radius overlaps: the pairs overlapping after the last step as sorted i·n + j (i < j),
  // tested among candidate pairs (a Verlet list): the pairs of present agents within
  // overlap_reach_m_ + kOverlapSkin_m of each other when the list was built, found through a
  // grid; rebuilt once an agent has moved half the skin since then, or the present set changed.
  std::vector<std::size_t> overlap_pairs_, overlap_now_;
  SpatialGrid overlap_grid_;
  std::vector<Vec2> grid_points_;
  std::vector<std::size_t> grid_agent_;
  std::vector<int> near_;
  double overlap_reach_m_ = 0.0;
  std::vector<std::size_t> overlap_candidates_;  // i·n + j, i < j
  std::vector<Vec2> candidates_at_;              // each agent's position when they were listed
  std::vector<uint8_t> candidates_present_;      // present_ then
  bool candidates_valid_ = false;
  std::vector<TrajectorySample> trajectory_;
  std::vector<int> recorded_plan_id_;    // per agent, the plan id of its last recorded plan
  std::vector<int> recorded_intent_id_;  // ... and the intent id of its last recorded intent
  std::vector<double> recorded_path_m_;  // per agent, its path length at the last sample
  MotionMetrics motion_;
  std::vector<std::unique_ptr<PathCheck>> path_checks_;  // per agent; null without a freezing check
  std::vector<FreezingMeter> freezing_;
  std::vector<HumanEstimate> others_;  // the other agents' discs, reused by every check
  std::vector<std::string> standing_at_end_;
  std::vector<AgentMotion> motion_sample_;
  long motion_every_steps_ = 1;
  double next_record_s_ = 0.0;
  long steps_ = 0;
  std::optional<TrialOutcome> outcome_;
  std::string message_;
};

// The standard set of agent i (docs/metrics.md): success, collision, path efficiency, SPL, path
// irregularity, distance to the closest human, from its result, motion and reference path.
void StandardMetrics(const Scenario& scenario, std::size_t i, AgentResult* agent);

// The counterfactual cost (docs/metrics.md#counterfactual) of every agent of `with` that is also
// in `without` (the same seed's trial of scenario.counterfactual): extra time to goal (both
// reached it), extra path length, extra rotation, drop in minimum walking speed (both trials
// finished without error).
void ApplyCounterfactual(const TrialResult& without, TrialResult* with);

// Runs a whole trial; exceptions and MuJoCo instabilities become outcome "error".
TrialResult RunTrial(const Scenario& scenario, uint64_t seed, TrialOptions options = {});

}  // namespace hrisim
