// The physics step, with a choice of integrator (docs/architecture.md "Integrators").
//
// MuJoCo 2.2.2 offers euler, rk4 and implicit. Its implicit integrator differentiates every
// velocity-dependent force, the Coriolis and centrifugal terms of the whole tree included
// (mjd_rne_vel, dense in nv): 28 % of a wheeled-B21 trial's time, for terms that matter little
// at a robot's speeds. implicitfast, MuJoCo 3.0's integrator of that name built here from 2.2.2's
// public API, keeps what makes implicit stable for stiff velocity servos and dampers — their
// derivatives, integrated implicitly — and drops the Coriolis derivatives:
//   (M + h·B) qacc = qfrc_smooth + qfrc_constraint,
//   B = diag(dof_damping) + Σ_actuators kv·gear² on the actuated dof,
// then qvel += h·qacc and qpos integrated with the new qvel, as mj_implicit does.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

namespace hrisim {

enum class Integrator {
  kModel,         // the world file's <option integrator>
  kEuler,         // MuJoCo's semi-implicit Euler (implicit in dof damping only)
  kRk4,           // MuJoCo's 4th-order Runge-Kutta
  kImplicit,      // MuJoCo's implicit in velocity, Coriolis derivatives included
  kImplicitFast,  // implicit in the actuators' and dampers' velocity terms only (above)
};

std::optional<Integrator> ParseIntegrator(std::string_view name);  // nullopt for an unknown name
std::string_view IntegratorName(Integrator integrator);
std::string IntegratorNames();  // "model, euler, ..." for error messages
// The mjtIntegrator a compiled model is given for `integrator`; nullopt for model and
// implicitfast, which keep the world file's (implicitfast is PhysicsStepper's own).
std::optional<int> MujocoIntegrator(Integrator integrator);

// Why implicitfast cannot integrate this model exactly as described above, or "" when it can:
// a velocity-dependent actuator on anything but a hinge or slide joint (its derivative is not
// diagonal), tendon damping, or fluid drag (opt.density, opt.viscosity).
std::string ImplicitFastUnsupported(const mjModel* m);

// Steps one mjData with one integrator. Holds the per-model constants and scratch, so the step
// allocates nothing; one per trial (not shared between threads).
class PhysicsStepper {
 public:
  // m must outlive the stepper. Throws std::invalid_argument when integrator is implicitfast and
  // ImplicitFastUnsupported(m) is not empty.
  PhysicsStepper(const mjModel* m, Integrator integrator);

  // One step of m->opt.timestep: mj_step for MuJoCo's own integrators (m->opt.integrator, which
  // World::Load sets from WorldConfig::integrator), or implicitfast with mj_step's position,
  // velocity and acceleration checks.
  void Step(mjData* d);

 private:
  void StepImplicitFast(mjData* d);

  const mjModel* m_;
  Integrator integrator_;
  // implicitfast. B's constant part (dof damping and the servos' kv·gear², fixed by the model)
  // is summed once here; only a servo with an affine gain adds a ctrl-dependent term per step.
  struct GainServo {
    int actuator;
    int dof;
    mjtNum gear2;
  };
  std::vector<mjtNum> constant_b_;
  std::vector<GainServo> gain_servos_;
  bool implicit_ = false;  // B has a non-zero entry (else the step is explicit, as mj_Euler's)
  std::vector<mjtNum> b_, qfrc_, qacc_, saved_ld_, saved_diag_inv_, saved_diag_sqrt_inv_;
};

}  // namespace hrisim
