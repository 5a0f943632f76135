// A midphase for MuJoCo 2.2.2's collision pipeline (docs/architecture.md "Contact filter").
// 2.2.2 sends every geom pair whose bounding spheres overlap to the narrow phase; a wall or a
// table, a long box, has a bounding sphere that covers most of a room, so each robot's
// cylinders went through libccd against it on every step (6–14 % of an E2b trial). The filter
// first applies MuJoCo's own contype/conaffinity and parent rules, then rejects a pair when
// one geom is a box and the other's bounding sphere lies farther than the contact margin from
// that box. The rejected pairs are exactly ones the narrow phase would return no contact for,
// so every trial stays bit for bit the same.
#pragma once

#include <mujoco/mujoco.h>

namespace hrisim {

// mjcb_contactfilter's contract: 1 rejects the pair (g1, g2), 0 lets it through to the narrow phase.
int BoxMidphaseFilter(const mjModel* m, mjData* d, int g1, int g2);

}  // namespace hrisim
