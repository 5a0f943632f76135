// The physics integrators (world/integrator.h): implicitfast against MuJoCo's implicit and Euler,
// and the scenario key that chooses them.
#include <cmath>

#include <gtest/gtest.h>

#include "world/integrator.h"
#include "world/world.h"
#include "fixture.h"

namespace hrisim {
namespace {

using test::ScenarioFromYaml;

std::string OneRobot(const std::string& model, const std::string& integrator) {
  return test::OneRobotInTheLab(model, "{integrator: " + integrator + "}");
}

// Drives the scenario's robot open loop through a start, a curve and a turn in place; returns
// the pose after each second.
std::vector<Pose2> DriveCurve(const Scenario& s, Integrator integrator) {
  const mjModel* m = s.world->model();
  PhysicsStepper stepper(m, integrator);
  mjData* d = mj_makeData(m);
  const AgentHandle& h = s.world->agents()[0];
  std::vector<Pose2> poses;
  const int per_second = static_cast<int>(std::lround(1.0 / m->opt.timestep));
  for (int second = 0; second < 12; ++second) {
    const double v = second < 8 ? 0.4 : 0.0;
    const double w = second < 4 ? 0.0 : 0.5;
    for (int i = 0; i < per_second; ++i) {
      CommandBaseVelocity(h, d, v, w);
      stepper.Step(d);
    }
    poses.push_back(ReadAgentPose(h, d));
  }
  test::ExpectNoWarnings(d);
  mj_deleteData(d);
  return poses;
}

// The planar B21 (slide x, slide y, hinge yaw, centre of mass on the yaw axis) has no Coriolis
// or centrifugal forces, so implicitfast leaves out nothing of implicit: the same trajectory up
// to the rounding of a different factorisation (measured: bit for bit the same).
TEST(ImplicitFast, EqualsImplicitWithoutCoriolisTerms) {
  const std::vector<Pose2> fast =
      DriveCurve(ScenarioFromYaml(OneRobot("b21_planar", "implicitfast")), Integrator::kImplicitFast);
  const std::vector<Pose2> full =
      DriveCurve(ScenarioFromYaml(OneRobot("b21_planar", "implicit")), Integrator::kImplicit);
  ASSERT_EQ(fast.size(), full.size());
  EXPECT_GT((fast.back().position() - fast.front().position()).norm(), 1.0);  // it did drive
  for (std::size_t i = 0; i < fast.size(); ++i) {
    EXPECT_NEAR(fast[i].x_m, full[i].x_m, 1e-9) << "second " << i + 1;
    EXPECT_NEAR(fast[i].y_m, full[i].y_m, 1e-9) << "second " << i + 1;
    EXPECT_NEAR(fast[i].yaw_rad, full[i].yaw_rad, 1e-9) << "second " << i + 1;
  }
}

// The wheeled B21: the wheels' and the free base's Coriolis derivatives are what implicitfast
// drops. Over 12 s of driving the base stays within 10 µm and 10 µrad of MuJoCo's implicit
// (measured: 0.09–0.26 µm, at most 0.96 µrad).
TEST(ImplicitFast, FollowsImplicitOnTheWheeledB21) {
  const std::vector<Pose2> fast =
      DriveCurve(ScenarioFromYaml(OneRobot("b21", "implicitfast")), Integrator::kImplicitFast);
  const std::vector<Pose2> full = DriveCurve(ScenarioFromYaml(OneRobot("b21", "implicit")), Integrator::kImplicit);
  ASSERT_EQ(fast.size(), full.size());
  EXPECT_GT((full.back().position() - full.front().position()).norm(), 1.0);
  for (std::size_t i = 0; i < fast.size(); ++i) {
    EXPECT_LT((fast[i].position() - full[i].position()).norm(), 1e-5) << "second " << i + 1;
    EXPECT_LT(std::abs(WrapAngle(fast[i].yaw_rad - full[i].yaw_rad)), 1e-5) << "second " << i + 1;
  }
}

// What implicitfast keeps: a stiff velocity servo on a light wheel (the B21's kv 10 N m s/rad on
// 0.001 kg m², h = 2 ms: h·kv/I = 20) is unstable explicitly, as MuJoCo's Euler integrates it,
// and settles at once implicitly.
TEST(ImplicitFast, KeepsAStiffServoStableWhereEulerIsNot) {
  const std::string xml = R"(
<mujoco>
  <option timestep="0.002" gravity="0 0 0"/>
  <worldbody>
    <body name="wheel">
      <joint name="axle" type="hinge" axis="0 1 0"/>
      <geom type="sphere" size="0.05" mass="1"/>
    </body>
  </worldbody>
  <actuator><velocity joint="axle" kv="10"/></actuator>
</mujoco>)";
  ModelPtr model = LoadMjcfString(xml, "wheel");
  const mjModel* m = model.get();
  auto spin = [&](Integrator integrator) {
    PhysicsStepper stepper(m, integrator);
    mjData* d = mj_makeData(m);
    d->ctrl[0] = 4.0;
    double worst_error = 0;
    for (int i = 0; i < 200; ++i) {
      stepper.Step(d);
      if (i >= 100) worst_error = std::max(worst_error, std::abs(d->qvel[0] - 4.0));
    }
    const bool diverged = d->warning[mjWARN_BADQACC].number > 0 || !std::isfinite(d->qvel[0]);
    mj_deleteData(d);
    return diverged ? INFINITY : worst_error;
  };
  EXPECT_LT(spin(Integrator::kImplicitFast), 1e-6);
  EXPECT_GT(spin(Integrator::kEuler), 1.0);
}

TEST(ImplicitFast, RefusesWhatItWouldIntegrateWrongly) {
  ModelPtr fluid = LoadMjcfString(R"(
<mujoco><option viscosity="0.1"/>
  <worldbody><body><freejoint/><geom type="sphere" size="0.1"/></body></worldbody>
</mujoco>)",
                                  "fluid");
  EXPECT_NE(ImplicitFastUnsupported(fluid.get()).find("fluid drag"), std::string::npos);
  ModelPtr ball = LoadMjcfString(R"(
<mujoco>
  <worldbody><body><joint name="j" type="ball"/><geom type="sphere" size="0.1"/></body></worldbody>
  <actuator><velocity name="spin" joint="j" kv="1"/></actuator>
</mujoco>)",
                                 "ball");
  const std::string why = ImplicitFastUnsupported(ball.get());
  EXPECT_NE(why.find("'spin'"), std::string::npos) << why;
  EXPECT_THROW(PhysicsStepper(ball.get(), Integrator::kImplicitFast), std::invalid_argument);
  EXPECT_NO_THROW(PhysicsStepper(ball.get(), Integrator::kImplicit));
}

TEST(Integrators, ChosenByNameInTheScenario) {
  EXPECT_EQ(ScenarioFromYaml(OneRobot("b21", "rk4")).world->model()->opt.integrator, mjINT_RK4);
  EXPECT_EQ(ScenarioFromYaml(OneRobot("b21", "euler")).world->model()->opt.integrator, mjINT_EULER);
  // model and implicitfast leave the world file's option (implicit in hrisim's worlds).
  EXPECT_EQ(ScenarioFromYaml(OneRobot("b21", "model")).world->model()->opt.integrator, mjINT_IMPLICIT);
  const Scenario fast = ScenarioFromYaml(OneRobot("b21", "implicitfast"));
  EXPECT_EQ(fast.timing.integrator, Integrator::kImplicitFast);
  EXPECT_EQ(fast.world->model()->opt.integrator, mjINT_IMPLICIT);
  const std::string error = test::ConfigErrorOf([] { ScenarioFromYaml(OneRobot("b21", "verlet")); });
  EXPECT_NE(error.find("scenario.yaml:3:"), std::string::npos) << error;
  EXPECT_NE(error.find("unknown integrator 'verlet'"), std::string::npos) << error;
  EXPECT_NE(error.find("implicitfast"), std::string::npos) << error;  // the list of names
  for (std::string_view name : {"model", "euler", "rk4", "implicit", "implicitfast"})
    EXPECT_EQ(IntegratorName(*ParseIntegrator(name)), name);
}

}  // namespace
}  // namespace hrisim
