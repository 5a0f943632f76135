#include "world/integrator.h"

#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace hrisim {

namespace {

struct NamedIntegrator {
  std::string_view name;
  Integrator integrator;
};
constexpr NamedIntegrator kIntegrators[] = {{"model", Integrator::kModel},
                                            {"euler", Integrator::kEuler},
                                            {"rk4", Integrator::kRk4},
                                            {"implicit", Integrator::kImplicit},
                                            {"implicitfast", Integrator::kImplicitFast}};

// The velocity derivative of actuator i's force on its own coordinate (N s/m or N m s/rad before
// the gear): kv of a velocity servo is -biasprm[2]; an affine gain's velocity term scales ctrl.
// mj_implicit's mjd_actuator_vel takes the same terms and, like it, ignores force clamping.
bool VelocityDependent(const mjModel* m, int i) {
  const mjtNum* gain = m->actuator_gainprm + mjNGAIN * i;
  const mjtNum* bias = m->actuator_biasprm + mjNBIAS * i;
  return (m->actuator_biastype[i] == mjBIAS_AFFINE && bias[2] != 0) ||
         (m->actuator_gaintype[i] == mjGAIN_AFFINE && gain[2] != 0) || m->actuator_gaintype[i] == mjGAIN_MUSCLE;
}

}  // namespace

std::optional<Integrator> ParseIntegrator(std::string_view name) {
  for (const NamedIntegrator& n : kIntegrators)
    if (n.name == name) return n.integrator;
  return std::nullopt;
}

std::string_view IntegratorName(Integrator integrator) {
  for (const NamedIntegrator& n : kIntegrators)
    if (n.integrator == integrator) return n.name;
  return "?";
}

std::string IntegratorNames() {
  std::string names;
  for (const NamedIntegrator& n : kIntegrators) names += (names.empty() ? "" : ", ") + std::string(n.name);
  return names;
}

std::optional<int> MujocoIntegrator(Integrator integrator) {
  switch (integrator) {
    case Integrator::kEuler:
      return mjINT_EULER;
    case Integrator::kRk4:
      return mjINT_RK4;
    case Integrator::kImplicit:
      return mjINT_IMPLICIT;
    case Integrator::kModel:
    case Integrator::kImplicitFast:
      break;
  }
  return std::nullopt;
}

std::string ImplicitFastUnsupported(const mjModel* m) {
  if (m->opt.density != 0 || m->opt.viscosity != 0)
    return "the model has fluid drag (option density or viscosity), whose velocity derivative implicitfast omits";
  for (int t = 0; t < m->ntendon; ++t)
    if (m->tendon_damping[t] != 0)
      return fmt::format("tendon '{}' has damping, whose velocity derivative implicitfast omits",
                         mj_id2name(m, mjOBJ_TENDON, t) ? mj_id2name(m, mjOBJ_TENDON, t) : "?");
  for (int i = 0; i < m->nu; ++i) {
    if (!VelocityDependent(m, i)) continue;
    const char* name = mj_id2name(m, mjOBJ_ACTUATOR, i);
    if (m->actuator_gaintype[i] == mjGAIN_MUSCLE)
      return fmt::format("actuator '{}' is a muscle; implicitfast supports velocity servos on hinge and slide joints",
                         name ? name : "?");
    if (m->actuator_dyntype[i] != mjDYN_NONE && m->actuator_gaintype[i] == mjGAIN_AFFINE)
      return fmt::format("actuator '{}' has activation dynamics and a velocity gain", name ? name : "?");
    const int trn = m->actuator_trntype[i];
    const int joint = m->actuator_trnid[2 * i];
    if ((trn != mjTRN_JOINT && trn != mjTRN_JOINTINPARENT) ||
        (m->jnt_type[joint] != mjJNT_HINGE && m->jnt_type[joint] != mjJNT_SLIDE))
      return fmt::format(
          "actuator '{}' has a velocity term on something other than a hinge or slide joint; implicitfast "
          "integrates only such servos implicitly",
          name ? name : "?");
  }
  return "";
}

PhysicsStepper::PhysicsStepper(const mjModel* m, Integrator integrator) : m_(m), integrator_(integrator) {
  if (integrator_ != Integrator::kImplicitFast) return;
  if (const std::string why = ImplicitFastUnsupported(m); !why.empty()) throw std::invalid_argument(why);
  // B = -d(qfrc_passive + qfrc_actuator)/d(qvel) on the diagonal, the terms mjd_passive_vel and
  // mjd_actuator_vel compute (mjd_rne_vel left out).
  constant_b_.assign(m->nv, 0.0);
  if (!mjDISABLED(mjDSBL_PASSIVE))
    for (int i = 0; i < m->nv; ++i) constant_b_[i] = m->dof_damping[i];
  if (!mjDISABLED(mjDSBL_ACTUATION))
    for (int i = 0; i < m->nu; ++i) {
      if (!VelocityDependent(m, i)) continue;
      const int dof = m->jnt_dofadr[m->actuator_trnid[2 * i]];
      const mjtNum gear2 = m->actuator_gear[6 * i] * m->actuator_gear[6 * i];
      if (m->actuator_biastype[i] == mjBIAS_AFFINE) constant_b_[dof] -= m->actuator_biasprm[mjNBIAS * i + 2] * gear2;
      if (m->actuator_gaintype[i] == mjGAIN_AFFINE) gain_servos_.push_back({i, dof, gear2});
    }
  for (mjtNum b : constant_b_) implicit_ = implicit_ || b != 0;
  implicit_ = implicit_ || !gain_servos_.empty();
  b_ = constant_b_;
  qfrc_.resize(m->nv);
  qacc_.resize(m->nv);
  saved_ld_.resize(m->nM);
  saved_diag_inv_.resize(m->nv);
  saved_diag_sqrt_inv_.resize(m->nv);
}

void PhysicsStepper::Step(mjData* d) {
  if (integrator_ == Integrator::kImplicitFast)
    StepImplicitFast(d);
  else
    mj_step(m_, d);
}

void PhysicsStepper::StepImplicitFast(mjData* d) {
  const mjModel* m = m_;
  const int nv = m->nv;
  const mjtNum h = m->opt.timestep;
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_forward(m, d);
  mj_checkAcc(m, d);

  // An affine gain's velocity term scales ctrl (two such servos may share a dof).
  for (const GainServo& s : gain_servos_) b_[s.dof] = constant_b_[s.dof];
  for (const GainServo& s : gain_servos_)
    b_[s.dof] -= m->actuator_gainprm[mjNGAIN * s.actuator + 2] * d->ctrl[s.actuator] * s.gear2;

  if (!implicit_) {
    mju_copy(qacc_.data(), d->qacc, nv);  // nothing stiff: explicit, as mj_Euler
  } else {
    // Factor M + h·B with MuJoCo's sparse L'DL (mj_factorM works on d->qM in place of d->qLD),
    // then put back the factor of M that mj_forward left, so d reads as after mj_step.
    for (int i = 0; i < nv; ++i) qfrc_[i] = d->qfrc_smooth[i] + d->qfrc_constraint[i];
    std::memcpy(saved_ld_.data(), d->qLD, sizeof(mjtNum) * m->nM);
    std::memcpy(saved_diag_inv_.data(), d->qLDiagInv, sizeof(mjtNum) * nv);
    std::memcpy(saved_diag_sqrt_inv_.data(), d->qLDiagSqrtInv, sizeof(mjtNum) * nv);
    for (int i = 0; i < nv; ++i) d->qM[m->dof_Madr[i]] += h * b_[i];
    mj_factorM(m, d);
    mj_solveM(m, d, qacc_.data(), qfrc_.data(), 1);
    for (int i = 0; i < nv; ++i) d->qM[m->dof_Madr[i]] -= h * b_[i];
    std::memcpy(d->qLD, saved_ld_.data(), sizeof(mjtNum) * m->nM);
    std::memcpy(d->qLDiagInv, saved_diag_inv_.data(), sizeof(mjtNum) * nv);
    std::memcpy(d->qLDiagSqrtInv, saved_diag_sqrt_inv_.data(), sizeof(mjtNum) * nv);
  }

  // Advance as mj_implicit's mj_advance: activations (clamped), velocities, then positions with the new velocities.
  for (int a = 0; a < m->na; ++a) {
    const int u = a + m->nu - m->na;
    d->act[a] += h * d->act_dot[a];
    if (m->actuator_actlimited[u])
      d->act[a] = mju_clip(d->act[a], m->actuator_actrange[2 * u], m->actuator_actrange[2 * u + 1]);
  }
  mju_addToScl(d->qvel, qacc_.data(), h, nv);
  mj_integratePos(m, d->qpos, d->qvel, h);
  d->time += h;
}

}  // namespace hrisim
