// Recorded pedestrians as plain data (docs/recordings.md): the ETH and Hotel scenes (Pellegrini,
// Ess, Schindler, Van Gool, ICCV 2009) and UCY Zara01 (Lerner, Chrysanthou, Lischinski,
// Eurographics 2007) in models/recordings/, their tracks, groups, assumed destinations and
// obstacle lines, and a person's state at any time of the recording.
#pragma once

#include <string>
#include <vector>

#include "common/types.h"

namespace hrisim {

// One annotation every 0.4 s in every shipped scene (models/recordings/README.md; eth/info.txt:
// "annotation was done at 2.5 fps").
inline constexpr double kRecordingSamplePeriod_s = 0.4;

struct TrackSample {
  double t_s = 0.0;             // from the recording's first annotated frame
  Vec2 pos_m = Vec2::Zero();    // obsmat's pos_x, pos_y
  Vec2 vel_mps = Vec2::Zero();  // obsmat's v_x, v_y (the annotators' finite differences)
};

struct Track {
  int id = 0;                        // obsmat's pedestrian_ID
  std::vector<TrackSample> samples;  // ascending in time, at least one
  int group = -1;                    // index into Recording::groups, -1: walks alone

  double start_s() const { return samples.front().t_s; }
  double end_s() const { return samples.back().t_s; }
  double duration_s() const { return end_s() - start_s(); }
};

// map.xml's <Line x1 y1 x2 y2>: a wall, metres in the tracks' frame.
struct LineObstacle {
  Vec2 a_m = Vec2::Zero();
  Vec2 b_m = Vec2::Zero();
};

// map.xml's <Circle x y radius> (the hotel's pillars).
struct CircleObstacle {
  Vec2 centre_m = Vec2::Zero();
  double radius_m = 0.0;
};

struct Recording {
  std::string name;                      // the scene folder's name (eth, hotel, zara01)
  std::vector<Track> tracks;             // ascending by id
  std::vector<std::vector<int>> groups;  // person ids walking together (groups.txt; lines sharing a person merged)
  std::vector<Vec2> destinations;        // destinations.txt, as written (hotel's first two are far outliers)
  std::vector<LineObstacle> obstacles;   // map.xml <Line>s
  std::vector<CircleObstacle> pillars;   // map.xml <Circle>s
  double sample_period_s = kRecordingSamplePeriod_s;
  int frames_per_sample = 0;  // frame numbers per annotation: ETH 6, Hotel and Zara 10
  int first_frame = 0;        // t_s = (frame − first_frame) · sample_period_s / frames_per_sample

  // Nullptr when no track has that id.
  const Track* Find(int id) const;
  // [first sample, last sample] over all tracks.
  double start_s() const;
  double end_s() const;
};

struct RecordingOptions {
  double sample_period_s = kRecordingSamplePeriod_s;
  // 0: the scene's known value (KnownFramesPerSample) or, for another scene, the most common
  // frame-number step between a track's consecutive samples.
  int frames_per_sample = 0;
};

// The documented frame-number step of a shipped scene (models/recordings/README.md: "ETH: every
// 6th frame number; Hotel and UCY: every 10th"), 0 for any other name. UCY's video runs at 25 fps
// (UCY-README.md), so 10 frames are its 0.4 s; ETH's frame numbers step by 6 per 0.4 s.
int KnownFramesPerSample(const std::string& scene);

// Reads DIR/obsmat.txt, groups.txt, destinations.txt and map.xml (the last three optional:
// missing means none). Throws ConfigError "FILE:LINE: what was expected, got what" for a
// malformed line, naming the file for a missing obsmat.txt, and naming both values when the
// data's frame step contradicts the scene's known one.
Recording LoadRecording(const std::string& dir, const RecordingOptions& options = {});

enum class Interpolation {
  // Cubic Hermite through the samples with the recorded velocities as tangents (C1: no speed
  // jumps at the samples; the obsmat velocities are central differences, so this is the
  // Catmull-Rom curve through the positions). The default (docs/recordings.md#interpolation).
  kHermite,
  kLinear,  // straight between samples, velocity constant per interval
};

// Below this speed a person counts as standing and keeps the heading of the nearest sample
// where it walked (a standing person's velocity direction is annotation noise).
inline constexpr double kStandingSpeed_mps = 0.1;

struct TrackState {
  bool present = false;         // t within [first sample, last sample]
  Vec2 pos_m = Vec2::Zero();    // outside: the nearest end's position
  Vec2 vel_mps = Vec2::Zero();  // outside: zero
  double heading_rad = 0.0;     // from the velocity (see kStandingSpeed_mps)
};

TrackState TrackAt(const Track& track, double t_s, Interpolation interpolation = Interpolation::kHermite);

// The part of a recording within [t0_s, t1_s]: each track's samples in the window (times not
// shifted), tracks without any dropped, groups reduced to the kept people (and dropped below two).
Recording SelectWindow(const Recording& recording, double t0_s, double t1_s);

// Sum of the distances between consecutive samples.
double PathLength(const Track& track);

}  // namespace hrisim
