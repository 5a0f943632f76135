// One environment of the Python module (docs/python.md): a scenario configuration whose robot is
// decided for by the caller, one trial per episode, stepped by the same Trial::Step as every
// trial of `hrisim run` (sim/trial.h). The caller's robot has the in_process controller
// (agents/robot_controllers/in_process.h): an episode's step answers one control tick, then the
// trial runs every other agent, the physics and the metrics until that robot's next control tick
// with its goal open, or the trial's end. Plain C++ (no Python), so the bindings (module.cpp)
// only convert.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/robot_controllers/in_process.h"
#include "batch/sweep.h"
#include "results/trials_csv.h"
#include "sim/trial.h"

namespace hrisim {

struct EnvOptions {
  std::string scenario_file;
  std::string variant;  // "" = the file's first (its first sweep point)
  std::string agent = "robot";
  bool path_actions = false;      // action "path": points followed by hanp's local planner
  std::vector<std::string> sets;  // "path=value", as `hrisim run --set`
  int max_others = -1;            // the others observed, padded or nearest first; -1: every other agent
};

// The terms a reward is made of (docs/python.md#reward), each over one step.
struct RewardTerms {
  double progress_m = 0.0;   // the distance to the decision's goal, before minus after
  int collision_onsets = 0;  // new contacts or radius overlaps of the robot (trials.csv's collision)
  double min_gap_to_humans_m =
      0.0;                    // centre distance minus both radii to the closest person at the end; inf without one
  bool reached_goal = false;  // reached its last goal in this step
  bool timeout = false;       // the trial timed out in this step
  double dt_s = 0.0;          // the simulated time of the step
};

// CrowdNav's reward (Chen et al. 2019, crowd_nav/configs/env.config) plus a progress term (0 by
// default, as there): timeout, else collision, else success, else discomfort; progress added.
struct RewardConfig {
  double success_reward = 1.0;
  double collision_penalty = -0.25;
  double discomfort_dist_m = 0.2;
  double discomfort_penalty_factor = 0.5;  // per metre of intrusion, per second
  double timeout_penalty = 0.0;
  double progress_reward_per_m = 0.0;
};

double Reward(const RewardConfig& config, const RewardTerms& terms);

// Where one observation is written (docs/python.md#observation); the sizes are EnvCore's.
struct ObservationView {
  double* t_s;                  // [1]
  double* pose;                 // [3] x_m, y_m, yaw_rad
  double* velocity_mps;         // [2]
  double* speed_mps;            // [1] along the heading
  double* goal;                 // [3] the current goal's pose
  int64_t* goal_index;          // [1]
  double* others_pose;          // [max_others * 3]
  double* others_velocity_mps;  // [max_others * 2]
  double* others_radius_m;      // [max_others]
  uint8_t* others_is_human;     // [max_others]
  uint8_t* others_mask;         // [max_others]: 1 for an observed agent, 0 for padding
};

struct StepReport {
  RewardTerms terms;
  double reward = 0.0;
  bool terminated = false;  // the trial ended: success, deadlock, no_path, error
  bool truncated = false;   // ... by its timeout
};

// Loaded once, shared read-only by every environment of a VectorEnv (its makers are thread-safe).
struct LoadedScenario {
  Sweep sweep;
  const SweepConfiguration* configuration = nullptr;
  std::size_t agent = 0;  // the decided-for robot's index
  bool path_actions = false;
  int max_others = 0;
  // From a fresh controller of the robot: what every trial's controller is given.
  RobotLimits limits;
  const OccupancyGrid* map = nullptr;  // owned by the configuration's controller maker; null without a map
};

std::shared_ptr<const LoadedScenario> LoadEnvScenario(const EnvOptions& options);

class EnvCore {
 public:
  explicit EnvCore(std::shared_ptr<const LoadedScenario> loaded, RewardConfig reward = {});
  ~EnvCore();

  // A new trial: with a seed, that seed (and the following episodes' seeds derived from it);
  // without, the next of the scenario's own trial seeds (as `hrisim run`'s repetitions).
  void Reset(std::optional<uint64_t> seed, const ObservationView& out);
  // Answers the current control tick: (v, ω) or, with path actions, `path` (points x, y).
  StepReport Step(double v_mps, double omega_radps, const std::vector<Vec2>& path, const ObservationView& out);

  bool started() const { return trial_ != nullptr; }
  bool finished() const { return trial_ && trial_->finished(); }
  uint64_t seed() const { return seed_; }
  double time_s() const { return trial_ ? trial_->time_s() : 0.0; }
  const LoadedScenario& loaded() const { return *loaded_; }
  const Scenario& scenario() const { return loaded_->configuration->scenario; }
  int max_others() const { return loaded_->max_others; }
  const OccupancyGrid* map() const { return loaded_->map; }  // the controller's static map; null with map_cell_size_m 0
  const RobotLimits& limits() const { return loaded_->limits; }
  // After the episode's end: the trial's result and trials.csv's columns of it.
  const TrialResult& result() const;
  const std::vector<MetricValue>& metrics() const { return metrics_; }
  const mjData* data() const { return trial_->data(); }
  void set_reward(RewardConfig reward) { reward_ = reward; }
  // Unseeded episode k is the scenario's repetition offset + k * stride (a VectorEnv's k-th
  // environment: offset k, stride n, so the n environments run the repetitions between them).
  void set_episode_order(long offset, long stride) {
    episode_offset_ = offset;
    episode_stride_ = stride;
  }

 private:
  void AdvanceToDecision();
  void Write(const ObservationView& out);
  double GapToHumans();
  void Finish();

  std::shared_ptr<const LoadedScenario> loaded_;
  RewardConfig reward_;
  std::unique_ptr<SharedObjects> objects_;
  std::shared_ptr<InProcessSlot> slot_;
  std::unique_ptr<Trial> trial_;
  uint64_t seed_ = 0;
  std::optional<uint64_t> seed_base_;  // reset(seed=s): the episodes after it are MixSeed(s, k)
  long episode_ = 0;                   // episodes since the last seeded reset (or the start)
  long episode_offset_ = 0, episode_stride_ = 1;
  ForeignState end_state_;          // the observation after the end (ground truth)
  std::vector<std::size_t> order_;  // the others written, nearest first when truncated
  TrialResult result_;
  std::vector<MetricValue> metrics_;
};

}  // namespace hrisim
