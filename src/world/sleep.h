// Sleeping items (docs/architecture.md "Sleeping items"): an item at rest on its support, touched
// by nothing else, is frozen — its contacts excluded and its pose held — until a robot, a human,
// another item or a gripper comes into contact range, or its support moves: the rule of Box2D,
// PhysX and Bullet, which MuJoCo 2.2.2 lacks. A resting item otherwise costs its box/cylinder
// contacts (multiccd) and their constraint rows on every step although nothing touches it.
//
// Mechanism: a per-trial copy of the shared mjModel whose geom_contype/geom_conaffinity for a
// sleeping item are 0 (restored on waking). The shared model stays read-only; mjcb_contactfilter
// would avoid the copy but is process-wide and would need per-mjData state smuggled through it.
#pragma once

#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

#include "world/world.h"

namespace hrisim {

struct SleepConfig {
  bool enabled = true;
  // At rest: no point of the item faster than this (centre speed + angular speed × bounding
  // radius), for rest_time_s in a row (Box2D's b2_linearSleepTolerance 1 cm/s, b2_timeToSleep
  // 0.5 s). One point speed rather than Box2D's separate 2°/s: a light knife on a plate
  // chatters at up to 0.07 rad/s in its contacts, 7 mm/s at its tips.
  double point_speed_mps = 0.01;
  double rest_time_s = 0.5;
  // Contact range: bounding spheres of an item and another moving geom closer than this.
  double wake_margin_m = 0.05;
  // A per-trial model copy even with sleeping off or without items, for the trial's other
  // per-trial switches of the same arrays (world/person_culling.h).
  bool copy_model = false;
};

class ItemSleep {
 public:
  // With sleeping off or without items, model() is the world's own model and nothing is copied.
  ItemSleep(const World& world, SleepConfig config);
  ~ItemSleep();
  ItemSleep(const ItemSleep&) = delete;
  ItemSleep& operator=(const ItemSleep&) = delete;

  // The model every mj_step/mj_forward of this trial uses.
  const mjModel* model() const { return model_ ? model_ : world_.model(); }
  mjModel* own_model() { return model_; }  // the trial's copy, or null
  // Before mj_step: wakes items whose pose someone wrote (a gripper), that have a moving geom
  // in contact range, or whose support woke.
  void BeforeStep(mjData* d);
  // After mj_step: holds the sleeping items' poses; puts items at rest on a support to sleep.
  void AfterStep(mjData* d);

  bool asleep(int item) const { return !items_.empty() && items_[item].asleep; }
  // Counts for the trial's metrics and tests.
  int sleeps() const { return sleeps_; }
  int wakes() const { return wakes_; }

 private:
  struct State {
    bool asleep = false;
    double rest_s = 0.0;
    mjtNum qpos[7] = {};
    std::vector<int> geoms;          // the item's geoms
    double radius_m = 0.0;           // bounding radius about the body's centre of mass
    std::vector<int> support_items;  // items it rests on (it wakes with them)
  };
  void Sleep(const mjData* d, int item);
  void Wake(mjData* d, int item);
  bool InContactRange(const mjData* d, int item) const;
  bool Written(const mjData* d, int item) const;

  const World& world_;
  SleepConfig config_;
  mjModel* model_ = nullptr;  // the trial's copy when sleeping is on
  std::vector<State> items_;
  std::vector<int> item_of_body_;  // item index by body id, -1 for other bodies
  std::vector<int> movers_;        // collidable geoms of agents (never asleep)
  std::vector<int> contacts_;      // scratch: per item, contacts with a non-agent geom
  std::vector<uint8_t> touched_;   // scratch: per item, a contact with an agent geom
  std::vector<uint8_t> eligible_;  // scratch: per item, may fall asleep this step
  int sleeps_ = 0;
  int wakes_ = 0;
};

}  // namespace hrisim
