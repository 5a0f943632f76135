/* The C ABI of hrisim planner plugins (docs/external-planners.md, "The C plugin ABI").
 *
 *   controller: {type: plugin, library: path/to/libplanner.so, config: {...}}
 *
 * A plugin is a shared library exporting one function, hrisim_planner_get_api, that returns a
 * table of four functions: create, reset, step, destroy. hrisim loads it with dlopen once per
 * scenario configuration, creates one planner per trial's robot (create), tells it when its
 * trial starts (reset, with the trial's seed and the static map), asks it once per control
 * step (step) and destroys it at the trial's end. Instances may be created and used on several
 * threads at once (one per worker), each from one thread at a time: keep no mutable globals.
 *
 * Plain C structs, SI units (metres, seconds, radians), world frame. Every pointer hrisim
 * passes is valid for the duration of the call only, except the map and the goals given to
 * reset, which stay valid until the next reset or destroy. A function returns 0 on success;
 * anything else ends the trial as `error`, with the text the plugin wrote into `error`
 * (NUL-terminated, at most error_size bytes) in the message.
 *
 * This header is self-contained (C99 or C++) and versioned: HRISIM_PLANNER_ABI_VERSION changes
 * whenever a struct or a signature below does. hrisim loads plugins built against version 1 or
 * 2 (version 2 added the intent fields at the end of hrisim_command; hrisim zeroes them for a
 * version 1 plugin, which never writes them) and refuses any other.
 */
#ifndef HRISIM_PLANNER_H_
#define HRISIM_PLANNER_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HRISIM_PLANNER_ABI_VERSION 2
#define HRISIM_PLANNER_ABI_VERSION_MIN 1 /* the oldest version hrisim still loads */

typedef struct hrisim_pose {
  double x_m, y_m, yaw_rad;
} hrisim_pose;

typedef struct hrisim_limits {
  double max_speed_mps, max_accel_mps2, max_turn_rate_radps, max_turn_accel_radps2;
} hrisim_limits;

/* The static occupancy grid, row-major from the cell whose lower-left corner is origin:
 * cell (ix, iy) is index iy * width + ix and covers [origin + ix * cell, origin + (ix + 1) * cell).
 * occupied: 1 where the robot's centre may not be (obstacles inflated by the robot's radius);
 * obstacle: 1 where static geometry touches the cell (no inflation). */
typedef struct hrisim_map {
  double origin_x_m, origin_y_m, cell_size_m;
  int32_t width, height;
  const uint8_t* occupied;
  const uint8_t* obstacle;
} hrisim_map;

/* At each trial's start. */
typedef struct hrisim_trial {
  const char* scenario;
  const char* robot; /* the robot's name in the scenario */
  uint64_t seed;     /* the trial's seed: seed your own randomness from it */
  hrisim_pose start;
  const hrisim_pose* goals; /* visited in order */
  int32_t num_goals;
  double radius_m;
  double control_period_s;
  hrisim_limits limits;
  const hrisim_map* map; /* NULL when the scenario sends none (map_cell_size_m: 0) */
} hrisim_trial;

/* Another agent as the robot perceives it (velocity: a linear fit over recent positions). */
typedef struct hrisim_agent {
  const char* name;
  hrisim_pose pose;
  double vx_mps, vy_mps;
  double radius_m;
  int32_t is_human;
} hrisim_agent;

/* One control step. */
typedef struct hrisim_state {
  int64_t step; /* control steps since the trial started, from 0 */
  double t_s;
  hrisim_pose pose;
  double vx_mps, vy_mps;
  double speed_mps; /* along the heading */
  int32_t goal_index;
  hrisim_pose goal; /* goals[goal_index] */
  const hrisim_agent* others;
  int32_t num_others;
} hrisim_state;

enum hrisim_command_kind {
  HRISIM_COMMAND_VELOCITY = 0, /* drive with (v_mps, omega_radps); hrisim enforces the limits */
  HRISIM_COMMAND_PATH = 1      /* follow path_xy with hrisim's local planner */
};

/* The answer; hrisim zeroes it before each step. path_xy: num_path_points (x, y) pairs owned by
 * the plugin, valid until its next call.
 *
 * Since ABI version 2, optionally, what the planner intends (docs/external-planners.md#intent):
 * drawn by the results browser's replay and kept in the time series, never followed. Set
 * has_intent to 1 to declare one (all its parts may be empty: that clears the one shown); with
 * has_intent 0 the last intent declared stays shown. intent_path_xy: num_intent_path_points
 * (x, y) pairs; intent_predictions_xy: the points of num_intent_predictions tracks one after
 * the other, track k having intent_prediction_lengths[k] points; intent_text: NUL-terminated
 * UTF-8 (cut at 200 bytes) or NULL. All owned by the plugin, valid until its next call. */
typedef struct hrisim_command {
  int32_t kind;
  double v_mps, omega_radps;
  const double* path_xy;
  int32_t num_path_points;
  /* ABI version 2: */
  int32_t has_intent;
  const double* intent_path_xy;
  int32_t num_intent_path_points;
  const double* intent_predictions_xy;
  const int32_t* intent_prediction_lengths;
  int32_t num_intent_predictions;
  const char* intent_text;
} hrisim_command;

typedef struct hrisim_planner hrisim_planner; /* the plugin's own type */

typedef struct hrisim_planner_api {
  uint32_t abi_version; /* HRISIM_PLANNER_ABI_VERSION of the header the plugin was built with */
  const char* name;
  /* config_json: the scenario's `config` map as JSON text ("{}" without one). NULL on failure. */
  hrisim_planner* (*create)(const char* config_json, char* error, size_t error_size);
  int (*reset)(hrisim_planner* planner, const hrisim_trial* trial, char* error, size_t error_size);
  int (*step)(hrisim_planner* planner, const hrisim_state* state, hrisim_command* command, char* error,
              size_t error_size);
  void (*destroy)(hrisim_planner* planner);
} hrisim_planner_api;

/* The one symbol hrisim looks up. */
#define HRISIM_PLANNER_ENTRY "hrisim_planner_get_api"
typedef const hrisim_planner_api* (*hrisim_planner_get_api_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* HRISIM_PLANNER_H_ */
