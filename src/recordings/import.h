// A recorded scene as an hrisim world and scenario (`hrisim import-recording`,
// docs/recordings.md#import): the obstacle lines as walls, the floor sized to the tracks, a
// robot crossing the main flow, and the recorded people. Pure text; the command writes it.
#pragma once

#include <optional>
#include <string>

#include "recordings/recording.h"

namespace hrisim {

enum class ImportedPeople {
  kReplay,  // `behaviour: {type: replay, ...}`: the person follows its recorded track
  kScript,  // `behaviour: {type: script, ...}`: waypoints resampled from the track
};

struct ImportOptions {
  std::string name;            // the scenario's name; empty: the scene's, with the window
  std::optional<double> t0_s;  // the window of the recording (its own clock, from the first frame);
  std::optional<double> t1_s;  //   unset: the whole recording
  ImportedPeople people = ImportedPeople::kReplay;
  std::string controller = "hanp";    // the robot's: hanp (ContextCost, as crowd-crossing.yaml) or go_to_goal
  std::optional<Vec2> robot_start_m;  // unset: across the main flow (docs/recordings.md#the-robot)
  std::optional<Vec2> robot_goal_m;
  // Script waypoints every this many seconds along the track; 0.4 s, the annotation period,
  // puts every waypoint on a recorded sample.
  double resample_period_s = kRecordingSamplePeriod_s;
  double human_radius_m = 0.25;          // hrisim's human capsule (docs/scenario-format.md)
  double wall_height_m = 1.0;            // as hrisim's own worlds (models/worlds/*.xml)
  double wall_thickness_m = 0.1;         // as hrisim's own worlds; a line is the wall's centre line
  double floor_margin_m = 2.0;           // floor beyond the tracks' bounding box, each side
  std::string recording_path;            // the scene folder as the scenario names it (replay entries)
  std::string models_dir;                // hrisim's models/ as the scenario names it (models_dir:)
  std::string world_file = "world.xml";  // the world as the scenario names it
};

// The robot's clearance from walls and pillars when its start or goal is chosen: the B21's
// radius (0.26 m) and 0.24 m to spare, so the start is not inside static geometry.
inline constexpr double kRobotClearance_m = 0.5;
// The trial's timeout beyond the window's length: the robot may still be on its way when the
// last recorded person leaves.
inline constexpr double kImportTimeoutSlack_s = 120.0;

struct ImportedScene {
  std::string name;
  std::string world_xml;
  std::string scenario_yaml;
  double t0_s = 0.0, t1_s = 0.0;  // the window used
  int people = 0;
  Vec2 robot_start_m = Vec2::Zero(), robot_goal_m = Vec2::Zero();
  Vec2 main_flow = Vec2::UnitX();  // unit axis of the people's walking directions
};

// The walking direction's principal axis (undirected: both ways of a flow count alike) over
// every sample faster than 0.3 m/s, and the robot's start and goal on the perpendicular through
// the median position, at the 10th and 90th percentile of where people walk along it, moved
// towards the middle until kRobotClearance_m from every obstacle.
void ChooseCrossing(const Recording& recording, Vec2* main_flow, Vec2* start_m, Vec2* goal_m);

// The distance from p to the nearest obstacle surface as the import builds them: a line's wall
// (half its thickness either side of the line) or a pillar.
double ObstacleClearance(const Recording& recording, const Vec2& p, double wall_half_thickness_m);

// Throws ConfigError for a window without people, a bad option, or a start/goal too close.
ImportedScene ImportRecording(const Recording& recording, const ImportOptions& options);

}  // namespace hrisim
