// World loading and the agents' bodies in MuJoCo: B21 accuracy, scripted humans, contacts.
#include <cmath>

#include <gtest/gtest.h>

#include "sim/trial.h"
#include "fixture.h"

namespace hrisim {
namespace {

using test::ScenarioFromYaml;

std::string OneRobot(const std::string& model) { return test::OneRobotInTheLab(model); }

// Commands (v, omega) open loop for duration_s and returns the final pose.
Pose2 Drive(const Scenario& s, mjData* d, double v, double w, double duration_s) {
  const AgentHandle& h = s.world->agents()[0];
  const int steps = static_cast<int>(std::lround(duration_s / s.world->timestep_s()));
  for (int i = 0; i < steps; ++i) {
    CommandBaseVelocity(h, d, v, w);
    mj_step(s.world->model(), d);
  }
  return ReadAgentPose(h, d);
}

class BaseModels : public ::testing::TestWithParam<std::string> {};

// Accuracy is measured after a 1 s settling phase: the servos' start-up from a step command
// is a transient, not odometry error.
TEST_P(BaseModels, DrivesStraightWithoutDrift) {
  const Scenario s = ScenarioFromYaml(OneRobot(GetParam()));
  mjData* d = mj_makeData(s.world->model());
  const Pose2 settled = Drive(s, d, 0.2, 0.0, 1.0);
  const Pose2 p = Drive(s, d, 0.2, 0.0, 10.0);
  EXPECT_NEAR(p.x_m - settled.x_m, 2.0, 0.01);  // ≤ 0.5 % distance error
  EXPECT_LT(std::abs(p.y_m + 3.0), 0.001);      // < 1 mm sideways drift
  EXPECT_LT(std::abs(p.yaw_rad), 0.001);
  test::ExpectNoWarnings(d);
  mj_deleteData(d);
}

TEST_P(BaseModels, TurnsInPlaceWithLittleScrub) {
  const Scenario s = ScenarioFromYaml(OneRobot(GetParam()));
  mjData* d = mj_makeData(s.world->model());
  const Pose2 settled = Drive(s, d, 0.0, 0.5, 1.0);
  const Pose2 p = Drive(s, d, 0.0, 0.5, 2.0);           // 1 rad more
  EXPECT_NEAR(p.yaw_rad - settled.yaw_rad, 1.0, 0.01);  // ≤ 1 % scrub
  EXPECT_LT(std::hypot(p.x_m - 2.0, p.y_m + 3.0), 0.005);
  test::ExpectNoWarnings(d);
  mj_deleteData(d);
}

TEST_P(BaseModels, StartsAtItsStartPose) {
  const Scenario s =
      ScenarioFromYaml(R"(
world: $WORLDS/lab.xml
agents:
  - {name: robot, kind: robot, model: )" +
                       GetParam() + R"(, start: [3.0, -2.0, 90], goal: [3, 0], controller: {type: go_to_goal}}
)");
  mjData* d = mj_makeData(s.world->model());
  const Pose2 p = ReadAgentPose(s.world->agents()[0], d);
  EXPECT_NEAR(p.x_m, 3.0, 1e-9);
  EXPECT_NEAR(p.y_m, -2.0, 1e-9);
  EXPECT_NEAR(p.yaw_rad, kPi / 2, 1e-9);
  mj_deleteData(d);
}

INSTANTIATE_TEST_SUITE_P(B21, BaseModels, ::testing::Values("b21", "b21_planar"));

TEST(World, ResolvesWheelGeometryFromTheModel) {
  const Scenario s = ScenarioFromYaml(OneRobot("b21"));
  const AgentHandle& h = s.world->agents()[0];
  EXPECT_EQ(h.kind, BodyKind::kDiffDrive);
  EXPECT_DOUBLE_EQ(h.radius_m, 0.26);  // B21 base: 0.52 m diameter (docs/models.md#b21)
  EXPECT_DOUBLE_EQ(h.wheel_radius_m, 0.05);
  EXPECT_DOUBLE_EQ(h.wheel_track_m, 0.4);
}

TEST(World, HumanFollowsItsScriptExactly) {
  const Scenario s = ScenarioFromYaml(R"(
world: $WORLDS/crossing_room.xml
agents:
  - name: robot
    kind: robot
    start: [0, 1]
    goal: [3, 1]
    controller: {type: go_to_goal}
  - name: walker
    kind: human
    start: [1.5, 4.0]
    behaviour:
      type: script
      start_delay_s: 1.0
      steps:
        - {move_to: [1.5, 2.0], speed_mps: 0.5}
        - {wait_s: 2}
        - {move_to: [3.5, 2.0], speed_mps: 1.0}
)");
  Trial trial(s, 1);
  const AgentHandle& h = s.world->agents()[1];
  struct Check {
    double t, x, y;
  };
  // delay 1 s; 2 m at 0.5 m/s until t = 5; wait until 7; 2 m at 1 m/s until 9.
  for (const Check c :
       {Check{0.5, 1.5, 4.0}, Check{3.0, 1.5, 3.0}, Check{6.0, 1.5, 2.0}, Check{8.0, 2.5, 2.0}, Check{9.5, 3.5, 2.0}}) {
    trial.RunUntil(c.t);
    const Pose2 p = ReadAgentPose(h, trial.data());
    EXPECT_NEAR(p.x_m, c.x, 1e-9) << "t=" << c.t;
    EXPECT_NEAR(p.y_m, c.y, 1e-9) << "t=" << c.t;
  }
}

// A robot drives through a standing human: the contact is counted, the human is not moved.
TEST(World, RobotHumanContactIsCountedAndPushesNobody) {
  const Scenario s = ScenarioFromYaml(R"(
world: $WORLDS/crossing_room.xml
timing: {timeout_s: 30}
agents:
  - {name: robot, kind: robot, start: [0, 2.4], goal: [3.5, 2.4], controller: {type: go_to_goal}}
  - name: bystander
    kind: human
    start: [1.75, 2.4]
    behaviour: {type: script}
)");
  const TrialResult r = RunTrial(s, 1);
  EXPECT_EQ(r.outcome, TrialOutcome::kSuccess) << r.message;
  EXPECT_EQ(r.agents[0].collisions, 1);
  EXPECT_EQ(r.agents[1].collisions, 1);
  EXPECT_LT(r.agents[0].min_distance_m[1], 0.05);
  EXPECT_DOUBLE_EQ(r.agents[1].path_length_m, 0.0);
}

TEST(World, PhysicalHumanBlocksTheRobot) {
  const Scenario s = ScenarioFromYaml(R"(
world: $WORLDS/crossing_room.xml
timing: {timeout_s: 40, deadlock_window_s: 10}
agents:
  - {name: robot, kind: robot, start: [0, 2.4], goal: [3.5, 2.4], controller: {type: go_to_goal}}
  - {name: wall_of_a_man, kind: human, start: [1.75, 2.4], blocks_physically: true, behaviour: {type: script}}
)");
  const TrialResult r = RunTrial(s, 1);
  EXPECT_EQ(r.outcome, TrialOutcome::kDeadlock) << r.message;
  EXPECT_GE(r.agents[0].collisions, 1);
  EXPECT_GT(r.agents[0].min_distance_m[1], 0.45);  // radii 0.26 + 0.25, minus contact softness
}

TEST(World, WallContactCountsAsCollision) {
  const Scenario s = ScenarioFromYaml(R"(
world: $WORLDS/corridor.xml
timing: {timeout_s: 20, deadlock_window_s: 5}
agents:
  - {name: robot, kind: robot, start: [4, 0, 90], goal: [4, 3], controller: {type: go_to_goal}}
)");
  const TrialResult r = RunTrial(s, 1);
  EXPECT_EQ(r.outcome, TrialOutcome::kDeadlock);
  EXPECT_GE(r.agents[0].collisions, 1);
}

TEST(WorldErrors, MissingWorldFile) {
  const std::string msg = test::ConfigErrorOf([] {
    ScenarioFromYaml(
        "world: /nonexistent/room.xml\nagents: [{name: r, kind: robot, start: [0,0], controller: {type: "
        "go_to_goal}}]\n");
  });
  EXPECT_NE(msg.find("/nonexistent/room.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scenario.yaml:1:8:"), std::string::npos) << msg;  // names the YAML place
}

TEST(WorldErrors, MalformedMjcfNamesTheFile) {
  const std::string dir = test::TempDir();
  std::filesystem::create_directories(dir + "/worlds");
  test::WriteFile(dir + "/worlds", "bad.xml",
                  "<mujoco><worldbody><geom type=\"box\" size=\"1\"/></worldbody></mujoco>");
  std::filesystem::copy(test::SourceDir() + "/models/agents", dir + "/agents");
  const std::string path = test::WriteFile(dir, "s.yaml",
                                           "world: worlds/bad.xml\nagents: [{name: r, kind: robot, start: [0,0], goal: "
                                           "[1,0], controller: {type: go_to_goal}}]\n");
  const std::string msg = test::ConfigErrorOf([&] { LoadScenario(path); });
  EXPECT_NE(msg.find("bad.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("MJCF error"), std::string::npos) << msg;
}

TEST(WorldErrors, WorldWithoutWorldbody) {
  const std::string dir = test::TempDir();
  std::filesystem::create_directories(dir + "/worlds");
  test::WriteFile(dir + "/worlds", "empty.xml", "<mujoco/>");
  std::filesystem::copy(test::SourceDir() + "/models/agents", dir + "/agents");
  const std::string path = test::WriteFile(
      dir, "s.yaml",
      "world: worlds/empty.xml\nagents: [{name: r, kind: robot, start: [0,0], controller: {type: go_to_goal}}]\n");
  const std::string msg = test::ConfigErrorOf([&] { LoadScenario(path); });
  EXPECT_NE(msg.find("empty.xml: no <worldbody>"), std::string::npos) << msg;
}

TEST(WorldErrors, UnknownAgentModelListsTheKnownOnes) {
  const std::string msg = test::ConfigErrorOf([] {
    ScenarioFromYaml(
        "world: $WORLDS/lab.xml\nagents: [{name: r, kind: robot, model: pr3, start: [0,0], controller: {type: "
        "go_to_goal}}]\n");
  });
  EXPECT_NE(msg.find("pr3.xml: no such agent model"), std::string::npos) << msg;
  EXPECT_NE(msg.find("b21_planar"), std::string::npos) << msg;
}

TEST(WorldErrors, HumanWithRobotModel) {
  const std::string msg = test::ConfigErrorOf([] {
    ScenarioFromYaml(
        "world: $WORLDS/lab.xml\nagents: [{name: h, kind: human, model: b21, start: [0,0], behaviour: {type: "
        "script}}]\n");
  });
  EXPECT_NE(msg.find("needs a kinematic (mocap) model"), std::string::npos) << msg;
}

TEST(World, EveryWorldHasItsNamedSites) {
  struct Sites {
    const char* world;
    std::vector<const char*> names;
  };
  for (const Sites& s :
       {Sites{"crossing_room", {"robot_start", "robot_goal", "human_start", "human_goal"}},
        Sites{"corridor", {"west_end", "east_end"}},
        Sites{"curved_room", {"corner_sw", "corner_ne", "corner_nw", "corner_se"}},
        Sites{"kitchen", {"A", "B", "G", "P", "item_A", "item_B", "item_G", "robot_start", "human_start"}},
        Sites{"lab", {"robot_north", "robot_south", "human_start", "human_goal"}}}) {
    WorldConfig wc;
    wc.world_file = test::WorldFile(s.world);
    wc.models_dir = test::SourceDir() + "/models";
    const auto world = World::Load(wc);
    for (const char* n : s.names) EXPECT_TRUE(world->HasSite(n)) << s.world << " lacks site " << n;
  }
}

TEST(World, ItemsRestStillOnTheTable) {
  const Scenario s = ScenarioFromYaml(R"(
world: $WORLDS/kitchen.xml
agents:
  - {name: H, kind: human, start: P, behaviour: {type: script}}
items:
  - {name: knife, kind: knife, at: item_A}
  - {name: cup, kind: cup, at: item_G}
  - {name: plate, kind: plate, at: item_table_3}
)");
  const mjModel* m = s.world->model();
  mjData* d = mj_makeData(m);
  std::vector<Vec2> start;
  for (const ItemHandle& it : s.world->items()) start.push_back({d->qpos[it.qpos_adr], d->qpos[it.qpos_adr + 1]});
  while (d->time < 5.0) mj_step(m, d);
  for (std::size_t i = 0; i < s.world->items().size(); ++i) {
    const ItemHandle& it = s.world->items()[i];
    const Vec2 now{d->qpos[it.qpos_adr], d->qpos[it.qpos_adr + 1]};
    EXPECT_LT((now - start[i]).norm(), 0.001) << it.name;
    for (int k = 0; k < 6; ++k) EXPECT_LT(std::abs(d->qvel[it.qvel_adr + k]), 0.01) << it.name;
  }
  test::ExpectNoWarnings(d);
  mj_deleteData(d);
}

}  // namespace
}  // namespace hrisim
