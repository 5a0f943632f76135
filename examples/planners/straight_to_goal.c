/* A planner plugin for hrisim's `plugin` controller (include/hrisim_planner.h,
 * docs/external-planners.md): the C twin of straight_to_goal.py, the same rule with the same
 * defaults. Straight to the goal (turn towards it, drive when aligned: hrisim's go_to_goal law),
 * slowing down linearly as the gap to the nearest person ahead shrinks from slow_gap_m to
 * stop_gap_m.
 *
 *   cc -shared -fPIC -O2 -I include examples/planners/straight_to_goal.c -o libstraight_to_goal.so -lm
 *   controller: {type: plugin, library: libstraight_to_goal.so, config: {slow_gap_m: 1.0}}
 *
 * Copy it as the starting point of your own plugin: replace decide(). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hrisim_planner.h"

struct hrisim_planner {
  double heading_gain, align_threshold_rad, approach_gain_per_s, slow_gap_m, stop_gap_m, ahead_rad;
  double radius_m;
  double max_speed_mps;
  /* The intent (ABI version 2), as the Python twin's: buffers owned here, valid until the next step. */
  int intent;
  double prediction_horizon_s;
  double intent_path[4];
  double* predictions;
  int32_t* lengths;
  int capacity; /* people the buffers hold */
  char text[80];
};

/* To (-pi, pi], as hrisim's WrapAngle and the Python twin. */
static double wrap(double a) {
  const double pi = 3.14159265358979323846;
  a = fmod(a + pi, 2.0 * pi);
  if (a < 0.0) a += 2.0 * pi;
  return a - pi;
}

/* Where the value of "key" starts in the config's JSON text (enough for a flat map): NULL when
 * the key is absent, "" when it has no value. */
static const char* find_value(const char* json, const char* key) {
  char quoted[64];
  snprintf(quoted, sizeof quoted, "\"%s\"", key);
  const char* at = strstr(json, quoted);
  if (!at) return NULL;
  at = strchr(at + strlen(quoted), ':');
  if (!at) return "";
  while (*++at == ' ') {
  }
  return at;
}

/* 1 with the number after "key":, 0 when absent, -1 when it is not a number. */
static int read_number(const char* json, const char* key, double* out) {
  const char* at = find_value(json, key);
  if (!at) return 0;
  char* end = NULL;
  const double v = strtod(at, &end);
  if (end == at) return -1;
  *out = v;
  return 1;
}

/* 1 with "key": true or false in *out, 0 when absent, -1 otherwise. */
static int read_bool(const char* json, const char* key, int* out) {
  const char* at = find_value(json, key);
  if (!at) return 0;
  if (strncmp(at, "true", 4) == 0) return *out = 1, 1;
  if (strncmp(at, "false", 5) == 0) return *out = 0, 1;
  return -1;
}

static hrisim_planner* create(const char* config_json, char* error, size_t error_size) {
  hrisim_planner* p = calloc(1, sizeof *p);
  if (!p) {
    snprintf(error, error_size, "out of memory");
    return NULL;
  }
  p->heading_gain = 2.0;
  p->align_threshold_rad = 0.2;
  p->approach_gain_per_s = 1.0;
  p->slow_gap_m = 1.0;
  p->stop_gap_m = 0.3;
  p->ahead_rad = 1.5708;
  p->prediction_horizon_s = 3.0;
  const struct {
    const char* key;
    double* value;
  } keys[] = {{"heading_gain", &p->heading_gain},
              {"align_threshold_rad", &p->align_threshold_rad},
              {"approach_gain_per_s", &p->approach_gain_per_s},
              {"slow_gap_m", &p->slow_gap_m},
              {"stop_gap_m", &p->stop_gap_m},
              {"ahead_rad", &p->ahead_rad},
              {"prediction_horizon_s", &p->prediction_horizon_s}};
  for (size_t k = 0; k < sizeof keys / sizeof keys[0]; ++k) {
    if (read_number(config_json, keys[k].key, keys[k].value) < 0) {
      snprintf(error, error_size, "config: %s must be a number", keys[k].key);
      free(p);
      return NULL;
    }
  }
  if (read_bool(config_json, "intent", &p->intent) < 0) {
    snprintf(error, error_size, "config: intent must be true or false");
    free(p);
    return NULL;
  }
  if (!(p->slow_gap_m > p->stop_gap_m)) {
    snprintf(error, error_size, "config: slow_gap_m must be larger than stop_gap_m");
    free(p);
    return NULL;
  }
  return p;
}

static int reset(hrisim_planner* p, const hrisim_trial* trial, char* error, size_t error_size) {
  (void)error;
  (void)error_size;
  /* Nothing carries over from an earlier trial. */
  p->radius_m = trial->radius_m;
  p->max_speed_mps = trial->limits.max_speed_mps;
  return 0;
}

/* What this planner means to do, for the replay: the straight line to the goal, where it expects
 * each person (constant velocity, every second up to the horizon), and why. */
static int declare_intent(hrisim_planner* p, const hrisim_state* s, const char* slowed_for, hrisim_command* c,
                          char* error, size_t error_size) {
  const int steps = (int)p->prediction_horizon_s;
  if (s->num_others > p->capacity) {
    double* predictions = realloc(p->predictions, sizeof(double) * 2 * (size_t)(steps + 1) * (size_t)s->num_others);
    int32_t* lengths = realloc(p->lengths, sizeof(int32_t) * (size_t)s->num_others);
    if (predictions) p->predictions = predictions;
    if (lengths) p->lengths = lengths;
    if (!predictions || !lengths) {
      snprintf(error, error_size, "out of memory");
      return -1;
    }
    p->capacity = s->num_others;
  }
  int32_t tracks = 0;
  double* at = p->predictions;
  for (int k = 0; k < s->num_others; ++k) {
    const hrisim_agent* o = &s->others[k];
    if (!o->is_human) continue;
    for (int i = 0; i <= steps; ++i) {
      *at++ = o->pose.x_m + o->vx_mps * i;
      *at++ = o->pose.y_m + o->vy_mps * i;
    }
    p->lengths[tracks++] = steps + 1;
  }
  p->intent_path[0] = s->pose.x_m, p->intent_path[1] = s->pose.y_m;
  p->intent_path[2] = s->goal.x_m, p->intent_path[3] = s->goal.y_m;
  if (slowed_for)
    snprintf(p->text, sizeof p->text, "slowing for %s", slowed_for);
  else
    snprintf(p->text, sizeof p->text, "to goal %d", (int)s->goal_index);
  c->has_intent = 1;
  c->intent_path_xy = p->intent_path;
  c->num_intent_path_points = 2;
  c->intent_predictions_xy = p->predictions;
  c->intent_prediction_lengths = p->lengths;
  c->num_intent_predictions = tracks;
  c->intent_text = p->text;
  return 0;
}

static int step(hrisim_planner* p, const hrisim_state* s, hrisim_command* c, char* error, size_t error_size) {
  const double dx = s->goal.x_m - s->pose.x_m, dy = s->goal.y_m - s->pose.y_m;
  const double err = wrap(atan2(dy, dx) - s->pose.yaw_rad);
  double v = 0.0;
  const char* slowed_for = NULL;
  if (fabs(err) < p->align_threshold_rad) v = fmin(p->approach_gain_per_s * sqrt(dx * dx + dy * dy), p->max_speed_mps);
  for (int k = 0; k < s->num_others; ++k) {
    const hrisim_agent* o = &s->others[k];
    if (!o->is_human) continue;
    const double ox = o->pose.x_m - s->pose.x_m, oy = o->pose.y_m - s->pose.y_m;
    if (fabs(wrap(atan2(oy, ox) - s->pose.yaw_rad)) > p->ahead_rad) continue;
    const double gap = sqrt(ox * ox + oy * oy) - p->radius_m - o->radius_m;
    const double scale = (gap - p->stop_gap_m) / (p->slow_gap_m - p->stop_gap_m);
    if (scale < 1.0) slowed_for = o->name;
    v *= fmin(1.0, fmax(0.0, scale));
  }
  c->kind = HRISIM_COMMAND_VELOCITY;
  c->v_mps = v;
  c->omega_radps = p->heading_gain * err;
  return p->intent ? declare_intent(p, s, slowed_for, c, error, error_size) : 0;
}

static void destroy(hrisim_planner* p) {
  if (!p) return;
  free(p->predictions);
  free(p->lengths);
  free(p);
}

static const hrisim_planner_api kApi = {HRISIM_PLANNER_ABI_VERSION, "straight_to_goal", create, reset, step, destroy};

__attribute__((visibility("default"))) const hrisim_planner_api* hrisim_planner_get_api(void) { return &kApi; }
