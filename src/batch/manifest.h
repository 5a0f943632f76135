// manifest.yaml: what a run was (every resolved configuration, the configuration hash that
// --resume and merge compare) and where and when it ran (versions, git revision, host, times).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "batch/sweep.h"

namespace hrisim {

struct ManifestConfiguration {
  std::string variant;
  int point = 0;
  std::vector<std::pair<std::string, std::string>> parameters;
  std::string resolved_yaml;
};

struct Manifest {
  std::string scenario_file;
  std::string configuration_hash;
  int trials = 1;  // repetitions per configuration
  std::vector<std::string> parameter_names;
  std::vector<ManifestConfiguration> configurations;
  std::string shard = "0/1";  // I/N, 0-based; "merged" for merge output
  int jobs = 1;
  std::size_t trials_total = 0;    // in this shard
  std::size_t trials_resumed = 0;  // kept from an earlier run (--resume)
  std::size_t trials_run = 0;      // run by this invocation
  std::size_t errors = 0;          // rows with outcome "error"
  bool complete = false;           // every trial of the shard is in trials.csv
  std::string hrisim_version, git_revision, mujoco_version, host, start_utc, end_utc;
  std::vector<std::string> merged_from;  // merge: the shard directories, in the order given
};

// The configuration part from `sweep`, the environment part (versions, git, host) from here.
Manifest MakeManifest(const Sweep& sweep);
std::string FormatManifest(const Manifest& manifest);
// Throws ConfigError naming the file when it is missing or malformed.
Manifest ReadManifest(const std::string& path);

// Now, UTC, ISO 8601 to the second ("2024-05-01T12:00:00Z").
std::string UtcNow();
std::string HostName();

}  // namespace hrisim
