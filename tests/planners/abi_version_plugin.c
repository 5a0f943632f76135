/* A plugin that says it was built for ABI version PLUGIN_ABI (tests/test_external_planner.cpp):
 * 1, the version before the intent fields, loads and drives; any version hrisim does not know
 * is refused at load. It drives straight to the goal and, as garbage a version-1 plugin could
 * leave there, sets has_intent: hrisim must not read the intent of a version-1 plugin. */
#include <stddef.h>
#include <stdlib.h>

#include "hrisim_planner.h"

struct hrisim_planner {
  double goal_xy[2];
};

static hrisim_planner* create(const char* config_json, char* error, size_t error_size) {
  (void)config_json, (void)error, (void)error_size;
  return calloc(1, sizeof(hrisim_planner));
}

static int reset(hrisim_planner* p, const hrisim_trial* trial, char* error, size_t error_size) {
  (void)p, (void)trial, (void)error, (void)error_size;
  return 0;
}

static int step(hrisim_planner* p, const hrisim_state* s, hrisim_command* c, char* error, size_t error_size) {
  (void)error, (void)error_size;
  p->goal_xy[0] = s->goal.x_m;
  p->goal_xy[1] = s->goal.y_m;
  c->kind = HRISIM_COMMAND_PATH;
  c->path_xy = p->goal_xy; /* one point: go there */
  c->num_path_points = 1;
  c->has_intent = 1;
  return 0;
}

static void destroy(hrisim_planner* p) { free(p); }

static const hrisim_planner_api kApi = {PLUGIN_ABI, "abi_version", create, reset, step, destroy};

__attribute__((visibility("default"))) const hrisim_planner_api* hrisim_planner_get_api(void) { return &kApi; }
