// Scoring hrisim's human models against recorded people (issue 25 part 4;
// docs/human-validation.md): for every recorded person with enough track, a real hrisim trial
// in which everyone else present during that person's span replays (behaviour replay) and the
// model under test walks that person from its first recorded position and heading to its last
// recorded position at its recorded mean speed; the constant-velocity and straight-line
// baselines need no trial. The scores are recordings/scores.h's.
#pragma once

#include <string>
#include <vector>

#include "recordings/recording.h"
#include "recordings/scores.h"

namespace hrisim {

// The models under test, by name: `walking` (E5's walking person, docs/human-model.md),
// `social_force_surface` and `social_force_centre` (the social force with the pedestrian
// potential at the bodies' gap, Helbing et al. 2000, or centre to centre, Helbing & Molnár
// 1995), `orca`, `power_law` (Karamouzas, Skinner & Guy 2014); the baselines
// `constant_velocity` and `straight_line`.
const std::vector<std::string>& HumanModelNames();
const std::vector<std::string>& BaselineNames();
bool IsBaseline(const std::string& model);

// Who replays around the scored person. The protocol replays everyone; the other two are
// diagnostics that take the others' influence apart: the model alone (its locomotion: start,
// speed, arrival) and without its recorded group mates (the models have no group forces
// towards people who are not crowd members). The scores still measure closeness to everyone
// as recorded.
enum class ReplayOthers { kEveryone, kStrangers, kNobody };

struct HumanValidationOptions {
  std::vector<std::string> models;  // empty: every model and baseline
  int jobs = 1;
  // Issue 25: people with at least 8 s of track are scored (shorter ones are mostly at the
  // scene's edge and say little about walking among others).
  double min_track_s = 8.0;
  // Stuck: not within kArrivalRadius_m of its recorded last position by this many times its
  // recorded duration after its first sample (the trial's timeout).
  double stuck_factor = 2.0;
  std::string work_dir;    // where each scene's world.xml is written
  std::string models_dir;  // hrisim's models/ (the human template)
  // The trials' physics step. There is no robot: physics only places the kinematic people and
  // counts contacts; the crowd models integrate at their own 20 ms step (docs/crowds.md) and the
  // walking model's Fajen–Warren steering at this one, stable far beyond it (b = 3.25/s,
  // k_g = 7.5/s²). 10 ms instead of the scenarios' 2 ms (kept for the robot's wheel servos)
  // makes a scene 5× cheaper to score.
  double physics_dt_s = 0.01;
  ReplayOthers replay_others = ReplayOthers::kEveryone;
};

struct PersonScore {
  int id = 0;
  int group = -1;
  double duration_s = 0, speed_mps = 0;
  double ade_m = 0, fde_m = 0;
  double arrival_error_s = 0;  // NaN: never within the arrival radius
  double path_ratio = 0;
  Proximity proximity;  // its closest approach at its recorded sample times
  bool stuck = false;
  std::string outcome;  // the trial's (baselines: "baseline")
};

struct ModelScores {
  std::string model;
  std::vector<PersonScore> people;  // the scene's scored people, ascending by id
};

struct SceneScores {
  std::string scene;
  int people = 0;                     // scored (≥ min_track_s)
  int left_out_at_obstacles = 0;      // ≥ min_track_s, but starting or ending without room for a body
  std::vector<PersonScore> recorded;  // the recorded people themselves (proximity only)
  std::vector<ModelScores> models;
  double wall_s = 0;  // measured, not part of any result file
};

// One scene: every scored person under every model. `recording_dir` is the scene's folder as
// the trials' scenarios name it. Results depend only on the recording and the options' models,
// min_track_s, stuck_factor, physics_dt_s and replay_others, never on jobs.
SceneScores ScoreScene(const Recording& recording, const std::string& recording_dir,
                       const HumanValidationOptions& options);

// The aggregate of one model on one scene, as in the table.
struct ModelSummary {
  std::string scene, model;
  int people = 0;
  double ade_mean_m = 0, ade_median_m = 0, fde_mean_m = 0;
  double arrival_error_mean_s = 0, arrival_error_abs_median_s = 0;  // over the people who arrived
  double path_ratio_median = 0;
  double min_distance_ks = 0;  // against the recorded people's closest approaches
  double collision_share = 0, collision_share_mates = 0, collision_share_strangers = 0;
  double stuck_share = 0;
};
ModelSummary Summarize(const SceneScores& scene, const ModelScores& model);
ModelSummary SummarizeRecorded(const SceneScores& scene);

// scores.csv (one row per scene and model, the recorded people first), scores.md (the same as a
// Markdown table) and people.csv (one row per scene, model and person: the plots' input).
std::string ScoresCsv(const std::vector<SceneScores>& scenes);
std::string ScoresMarkdown(const std::vector<SceneScores>& scenes);
std::string PeopleCsv(const std::vector<SceneScores>& scenes);

}  // namespace hrisim
