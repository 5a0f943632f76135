// timing.control_phase_jitter (docs/models.md#dithering): every agent's control loop starts at
// its own phase. The trial stays a function of its seed, the phases change what happens, and a
// value that is not a boolean is refused with its place.
#include <string>

#include <gtest/gtest.h>

#include "batch/sweep.h"
#include "fixture.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

double TimeToGoal(const TrialResult& r) {
  for (const AgentResult& a : r.agents)
    if (a.name == "robot") return a.time_to_goal_s;
  return -1.0;
}

TEST(ControlPhase, SameSeedSameTrialAndThePhasesMatter) {
  const Sweep sweep = LoadSweep(test::SourceDir() + "/scenarios/e1-crossing.yaml");
  Scenario phased = sweep.configurations.back().scenario;  // context
  ASSERT_TRUE(phased.timing.control_phase_jitter);         // E1 sets it
  Scenario aligned = phased;
  aligned.timing.control_phase_jitter = false;
  int differ = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const TrialResult a = RunTrial(phased, seed), b = RunTrial(phased, seed);
    ASSERT_EQ(a.outcome, b.outcome);
    EXPECT_EQ(TimeToGoal(a), TimeToGoal(b)) << "seed " << seed;
    const TrialResult c = RunTrial(aligned, seed);
    EXPECT_EQ(c.outcome, TrialOutcome::kSuccess);
    if (TimeToGoal(a) != TimeToGoal(c)) ++differ;
  }
  EXPECT_GT(differ, 0) << "the phases changed no trial";
}

TEST(ControlPhase, NotABooleanIsRefusedWithItsPlace) {
  const std::string dir = test::TempDir();
  const std::string file =
      test::WriteFile(dir, "phase.yaml",
                      "world: " + test::SourceDir() +
                          "/models/worlds/crossing_room.xml\n"
                          "timing: {control_phase_jitter: often}\n"
                          "agents:\n"
                          "  - {name: robot, kind: robot, start: robot_start, goal: robot_goal}\n");
  try {
    LoadSweep(file);
    FAIL() << "accepted control_phase_jitter: often";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("phase.yaml:2:"), std::string::npos) << what;
    EXPECT_NE(what.find("control_phase_jitter"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace hrisim
