/* A planner plugin that misbehaves on purpose (tests/test_hostile.cpp, issue 30): it drives
 * nowhere, and at its `at_step`-th step counted over the whole process (so earlier trials
 * finish) it does what `mode` says: 1 exit(0), 2 _exit(5), 3 answers the path [[1e300, -1e300]].
 *   controller: {type: plugin, library: libhostile_plugin.so, config: {mode: 1, at_step: 30}} */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hrisim_planner.h"

struct hrisim_planner {
  int mode;
  long at_step;
};

static long steps_in_process = 0; /* across trials: the point is to end a later trial */

static long read_number(const char* json, const char* key, long fallback) {
  char quoted[64];
  snprintf(quoted, sizeof quoted, "\"%s\"", key);
  const char* at = strstr(json, quoted);
  if (!at || !(at = strchr(at + strlen(quoted), ':'))) return fallback;
  return strtol(at + 1, NULL, 10);
}

static hrisim_planner* create(const char* config_json, char* error, size_t error_size) {
  hrisim_planner* p = calloc(1, sizeof *p);
  if (!p) {
    snprintf(error, error_size, "out of memory");
    return NULL;
  }
  p->mode = (int)read_number(config_json, "mode", 0);
  p->at_step = read_number(config_json, "at_step", 0);
  return p;
}

static int reset(hrisim_planner* p, const hrisim_trial* trial, char* error, size_t error_size) {
  (void)p, (void)trial, (void)error, (void)error_size;
  return 0;
}

static const double kAbsurdPath[2] = {1e300, -1e300};

static int step(hrisim_planner* p, const hrisim_state* s, hrisim_command* c, char* error, size_t error_size) {
  (void)s, (void)error, (void)error_size;
  c->kind = HRISIM_COMMAND_VELOCITY;
  if (++steps_in_process < p->at_step) return 0;
  /* A moment first, so hrisim saves the trials finished so far (every 0.1 s to 1 s). */
  if (p->mode == 1 || p->mode == 2) usleep(1500000);
  if (p->mode == 1) exit(0);
  if (p->mode == 2) _exit(5);
  if (p->mode == 3) {
    c->kind = HRISIM_COMMAND_PATH;
    c->path_xy = kAbsurdPath;
    c->num_path_points = 1;
  }
  return 0;
}

static void destroy(hrisim_planner* p) { free(p); }

static const hrisim_planner_api kApi = {HRISIM_PLANNER_ABI_VERSION, "hostile", create, reset, step, destroy};

__attribute__((visibility("default"))) const hrisim_planner_api* hrisim_planner_get_api(void) { return &kApi; }
