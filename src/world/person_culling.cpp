#include "world/person_culling.h"

#include <algorithm>
#include <cmath>

namespace hrisim {
namespace {

// How far a moving geom may travel in one step beyond its pose after the last one (d->geom_xpos
// is one step old when BeforeStep runs): a robot at 1 m/s moves 2 mm in a 2 ms step.
constexpr double kTravelSlackM = 1.0;
// Added to a moving body's bounding sphere so that rounding in the triangle inequality
// (|person − geom| ≥ |person − body| − |geom_pos|) cannot cull a person a geom's own test keeps.
constexpr double kSphereSlackM = 1e-6;

}  // namespace

PersonCulling::PersonCulling(const World& world, mjModel* model) : world_(world), model_(model) {
  const mjModel* m = world.model();
  std::vector<int> person_of_body(m->nbody, -1), mover_of_body(m->nbody, -1);
  for (const AgentHandle& a : world.agents()) {
    if (a.kind != BodyKind::kKinematic || a.mocap_id < 0) continue;
    person_of_body[a.body_id] = static_cast<int>(people_.size());
    Person p;
    p.mocap = a.mocap_id;
    people_.push_back(p);
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if ((m->geom_contype[g] | m->geom_conaffinity[g]) == 0) continue;
    const int b = m->geom_bodyid[g];
    if (person_of_body[b] >= 0) {
      Person& p = people_[person_of_body[b]];
      p.geoms.push_back(g);
      const double* at = m->geom_pos + 3 * g;
      p.radius_m = std::max(
          p.radius_m, std::sqrt(at[0] * at[0] + at[1] * at[1] + at[2] * at[2]) + m->geom_rbound[g] + m->geom_margin[g]);
    } else if (m->body_dofnum[m->body_weldid[b]] > 0 || m->body_weldid[b] != 0) {
      // On a body that moves in the physics (not welded to the world).
      if (mover_of_body[b] < 0) {
        mover_of_body[b] = static_cast<int>(movers_.size());
        movers_.push_back({.body = b, .radius_m = 0, .geoms = {}});
      }
      Mover& mover = movers_[mover_of_body[b]];
      mover.geoms.push_back(g);
      const double* at = m->geom_pos + 3 * g;
      mover.radius_m = std::max(mover.radius_m, std::sqrt(at[0] * at[0] + at[1] * at[1] + at[2] * at[2]) +
                                                    m->geom_rbound[g] + m->geom_margin[g]);
    }
  }
  // Rounding: the sphere's test must never call far what a geom's calls near.
  for (Mover& mover : movers_) mover.radius_m += kSphereSlackM;
}

void PersonCulling::BeforeStep(const mjData* d) {
  const mjModel* m = world_.model();
  culled_ = 0;
  for (Person& p : people_) {
    const mjtNum* at = d->mocap_pos + 3 * p.mocap;
    bool near = false;
    for (const Mover& mover : movers_) {
      const mjtNum* o = d->xpos + 3 * mover.body;
      const double ox = at[0] - o[0], oy = at[1] - o[1], oz = at[2] - o[2];
      const double sphere = p.radius_m + mover.radius_m + kTravelSlackM;
      if (ox * ox + oy * oy + oz * oz >= sphere * sphere) continue;  // beyond every geom's reach
      for (const int g : mover.geoms) {
        const mjtNum* b = d->geom_xpos + 3 * g;
        const double dx = at[0] - b[0], dy = at[1] - b[1], dz = at[2] - b[2];
        const double reach = p.radius_m + m->geom_rbound[g] + m->geom_margin[g] + kTravelSlackM;
        if (dx * dx + dy * dy + dz * dz < reach * reach) {
          near = true;
          break;
        }
      }
      if (near) break;
    }
    if (near == !p.off) {
      culled_ += p.off;
      continue;
    }
    p.off = !near;
    for (const int g : p.geoms) {
      model_->geom_contype[g] = p.off ? 0 : m->geom_contype[g];
      model_->geom_conaffinity[g] = p.off ? 0 : m->geom_conaffinity[g];
    }
    culled_ += p.off;
  }
}

}  // namespace hrisim
