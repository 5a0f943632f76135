#include "world/contact_filter.h"

#include <cmath>

namespace hrisim {
namespace {

// MuJoCo 2.2.2's built-in filter (engine_collision_driver.c, mj_contactFilter, not exported),
// which a user filter replaces: contype/conaffinity compatibility, same weld body, and a body
// against its parent unless that filter is disabled.
bool BuiltinRejects(const mjModel* m, int g1, int g2) {
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1])) return true;
  const int weld1 = m->body_weldid[m->geom_bodyid[g1]];
  const int weld2 = m->body_weldid[m->geom_bodyid[g2]];
  if (weld1 == weld2) return true;
  const int parent1 = m->body_weldid[m->body_parentid[weld1]];
  const int parent2 = m->body_weldid[m->body_parentid[weld2]];
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && weld1 && weld2;
  return filter_parent && (weld1 == parent2 || weld2 == parent1);
}

// The margin mj_collideGeoms uses for a dynamic pair (mj_assignMargin).
mjtNum PairMargin(const mjModel* m, int g1, int g2) {
  if (m->opt.enableflags & mjENBL_OVERRIDE) return m->opt.o_margin;
  return std::fmax(m->geom_margin[g1], m->geom_margin[g2]);
}

// Distance from point p to the box `box` (0 inside), in the box's frame.
mjtNum DistanceToBox(const mjModel* m, const mjData* d, int box, const mjtNum* p) {
  const mjtNum* c = d->geom_xpos + 3 * box;
  const mjtNum* r = d->geom_xmat + 9 * box;  // columns: the box's axes in the world
  const mjtNum* half = m->geom_size + 3 * box;
  const mjtNum delta[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  mjtNum sq = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const mjtNum along = delta[0] * r[axis] + delta[1] * r[3 + axis] + delta[2] * r[6 + axis];
    const mjtNum out = std::fabs(along) - half[axis];
    if (out > 0) sq += out * out;
  }
  return std::sqrt(sq);
}

// The other geom's bounding sphere is farther than the margin from the box: no contact possible.
bool Separated(const mjModel* m, const mjData* d, int box, int other, mjtNum margin) {
  const mjtNum radius = m->geom_rbound[other];
  if (radius <= 0) return false;  // planes and height fields have no bounding sphere
  // The slack keeps pairs that touch within rounding: only clearly separated ones are dropped.
  const mjtNum slack = 1e-9 * (1 + radius);
  return DistanceToBox(m, d, box, d->geom_xpos + 3 * other) > radius + margin + slack;
}

}  // namespace

int BoxMidphaseFilter(const mjModel* m, mjData* d, int g1, int g2) {
  if (BuiltinRejects(m, g1, g2)) return 1;
  const mjtNum margin = PairMargin(m, g1, g2);
  if (m->geom_type[g1] == mjGEOM_BOX && Separated(m, d, g1, g2, margin)) return 1;
  if (m->geom_type[g2] == mjGEOM_BOX && Separated(m, d, g2, g1, margin)) return 1;
  return 0;
}

}  // namespace hrisim
