// A recorded person replayed (issue 25 parts 2 and 3; docs/recordings.md#replay): it follows its
// recorded track (recordings/recording.h TrackAt: cubic Hermite through the samples, heading
// from the velocity), kinematic like a script, so nothing the robot does moves it. It exists
// from its first recorded sample to its last; outside that span it is absent (its
// AgentStatus::present is false): its body is parked out of the world and the trial leaves it out of the others'
// perception and of the metrics (sim/trial.cpp, docs/recordings.md#absent-people).
//
// Recorded people cannot react to a robot. With react_within_m > 0, once a robot comes that
// close (centre to centre, at a control tick) the person is handed, once, to a reactive crowd
// model (`react_as`, social_force or orca): from its current position and recorded velocity to
// its last recorded position, as a crowd of its own that sees everyone else as others; it leaves
// (absent) when it arrives there.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "agents/crowd.h"
#include "agents/human_behaviours/human_behaviour.h"
#include "common/params.h"
#include "recordings/recording.h"

namespace hrisim {

// Where an absent person's body waits: this far from the origin, each agent on its own spot
// kParkingSpacing_m apart so parked bodies never touch each other. Every shipped scene spans
// less than 30 m; 10 km is beyond any interaction range (social force 3 m, ORCA 10 m) and any
// robot's map.
inline constexpr double kParkingDistance_m = 1.0e4;
inline constexpr double kParkingSpacing_m = 2.0;
Vec2 ParkingSpot(int agent_index);
// Rounding of the trial's clock (a sum of 2 ms steps) is far below this; a recorded sample's
// time is a multiple of 0.4 s.
inline constexpr double kReplayTimeTolerance_s = 1e-6;

// A recorded group's scenario-level name, RECORDING#GROUP (the recording as written,
// docs/recordings.md#replay); "" for -1 (alone).
std::string ReplayGroupName(const std::string& recording, int group);

struct ReplayConfig {
  std::string recording;        // the scene folder (obsmat.txt, groups.txt, ...), relative to the scenario file
  int track = -1;               // obsmat's pedestrian id
  double t0_s = 0.0;            // the recording's time at trial time 0 (the window's start)
  int group = -1;               // the recorded group (index into the recording's groups); default: the recording's
  double react_within_m = 0.0;  // 0: never reacts
  // Set by the factory:
  std::shared_ptr<const Recording> loaded;  // shared read-only by every trial of the configuration
  const Track* person = nullptr;            // into `loaded`
  int agent_index = -1;
  std::optional<CrowdMemberConfig> react_as;  // the reactive model, its start and goal set at the switch
};

class ReplayHuman : public HumanBehaviour {
 public:
  explicit ReplayHuman(ReplayConfig config);
  ~ReplayHuman() override;
  void Reset(Rng& rng) override;
  void Observe(const Perception& perception) override;
  Pose2 PoseAt(double t_s, double dt_s) override;
  AgentStatus Status() const override;
  void AppendMetrics(AgentMetrics* out) const override;
  bool prescribed() const override { return true; }  // its recorded track (a reacting person too)

  // A crowd member in this group walks with the replayed mates (Agent::group_name).
  std::string group_name() const override { return ReplayGroupName(config_.recording, config_.group); }
  int group() const { return config_.group; }
  const Track& track() const { return *config_.person; }
  bool reacted() const { return reactive_ != nullptr; }

 private:
  ReplayConfig config_;
  Vec2 parked_m_;
  Rng rng_{0};
  bool present_ = false;
  bool left_ = false;
  double present_s_ = 0.0;
  double last_t_s_ = 0.0;
  Pose2 pose_;
  Vec2 velocity_mps_ = Vec2::Zero();
  // After the switch:
  std::unique_ptr<HumanBehaviour> reactive_;
  Perception shifted_;  // what it perceives, on its own clock
  double react_t_s_ = 0.0, react_distance_m_ = 0.0, reacted_s_ = 0.0;
};

const ParamTable<ReplayConfig>& ReplayParamTable();
HumanBehaviourMaker PrepareReplayHuman(const ConfigNode& params, const AgentContext& context);

}  // namespace hrisim
