// Shared test helpers: scenarios written inline next to the test, MuJoCo warnings fail tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/config_error.h"
#include "test_paths.h"
#include "sim/scenario.h"
#include "world/mujoco_errors.h"

namespace hrisim::test {

inline std::string SourceDir() { return HRISIM_SOURCE_DIR; }
inline std::string WorldFile(const std::string& name) { return SourceDir() + "/models/worlds/" + name + ".xml"; }

// A fresh temporary directory per call.
inline std::string TempDir() {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hrisim-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string WriteFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Writes `yaml` to a temporary scenario file and loads it; `$WORLDS` expands to models/worlds.
inline Scenario ScenarioFromYaml(std::string yaml) {
  const std::string token = "$WORLDS";
  for (std::size_t p = yaml.find(token); p != std::string::npos; p = yaml.find(token))
    yaml.replace(p, token.size(), SourceDir() + "/models/worlds");
  return LoadScenario(WriteFile(TempDir(), "scenario.yaml", yaml));
}

// One robot of `model` in the lab, driving east with go_to_goal; `timing` is the scenario's
// timing map ("{integrator: rk4}"), on line 3 of the file, or none when empty.
inline std::string OneRobotInTheLab(const std::string& model, const std::string& timing = "") {
  return "\nworld: $WORLDS/lab.xml\n" + (timing.empty() ? "" : "timing: " + timing + "\n") +
         "agents:\n"
         "  - name: robot\n"
         "    kind: robot\n"
         "    model: " +
         model +
         "\n"
         "    start: [2.0, -3.0, 0]\n"
         "    controller: {type: go_to_goal}\n"
         "    goal: [9, -3]\n";
}

// The message of the ConfigError that `f` throws ("" when it does not throw).
template <typename F>
std::string ConfigErrorOf(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Fails the current test when MuJoCo recorded any warning in d (the MuJoCo test-fixture rule).
inline void ExpectNoWarnings(const mjData* d) { EXPECT_EQ(DescribeWarnings(d), ""); }

}  // namespace hrisim::test
