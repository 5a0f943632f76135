// People far from everything that moves leave MuJoCo's collision pass
// (docs/performance.md#crowds-at-scale-second-round). A person is a mocap body, welded to the world as MuJoCo sees it,
// and MuJoCo 2.2.2 never pairs two bodies welded to the world: a person's only contacts are with bodies that have
// degrees of freedom (robots, items). Yet every collidable body enters the broad phase's sort, and 1,000 people made it
// a fifth of a trial. A person whose bounding sphere is farther than its reach from every moving geom has no contact to
// find: its geoms' contype and conaffinity are 0 in the trial's own model copy (as world/sleep.h does for resting
// items) until something comes near, so the contacts, and every metric counted from them, are those of the full pass.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

#include "world/world.h"

namespace hrisim {

class PersonCulling {
 public:
  // model: the trial's own copy of world.model(), written before every step.
  PersonCulling(const World& world, mjModel* model);
  // After the people's mocap poses are set, before mj_step.
  void BeforeStep(const mjData* d);
  int culled() const { return culled_; }  // people out of the pass at the last step

 private:
  struct Person {
    int mocap = -1;
    double radius_m = 0;     // the body's collidable geoms: farthest reach from its origin
    std::vector<int> geoms;  // collidable
    bool off = false;
  };
  // A body with degrees of freedom and its collidable geoms, bounded by a sphere around its
  // origin: a person outside the sphere's reach is outside every geom's, so one test stands for
  // all of them (the geoms are tested one by one only when it fails).
  struct Mover {
    int body = -1;
    double radius_m = 0;     // max over geoms of |geom_pos| + rbound + margin
    std::vector<int> geoms;  // collidable
  };
  const World& world_;
  mjModel* model_;
  std::vector<Person> people_;
  std::vector<Mover> movers_;
  int culled_ = 0;
};

}  // namespace hrisim
