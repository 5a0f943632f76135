// Sleeping items (world/sleep.h): frozen at rest with their contacts off and their pose held;
// woken by a gripper's write, by something in contact range, or by their support waking. A
// task trial with and without sleeping: tests/test_tasks.cpp; across --jobs: test_runner.cpp.
#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "fixture.h"
#include "sim/trial.h"
#include "world/sleep.h"

namespace hrisim {
namespace {

// On the counter (top z = 0.9): a plate with a knife on it, and a cup 3 m away; a human in the room.
WorldConfig Counter() {
  WorldConfig c;
  c.world_file = test::WorldFile("kitchen");
  c.models_dir = test::SourceDir() + "/models";
  c.agents = {AgentPlacement{"H", "human", {2.0, 2.0, 0.0}, 0.3, false}};
  c.items = {ItemPlacement{"plate", "plate", {3.0, 4.6}, 0.9, 0.0},
             ItemPlacement{"knife", "knife", {3.0, 4.6}, 0.92, 0.0}, ItemPlacement{"cup", "cup", {6.0, 4.6}, 0.9, 0.0}};
  return c;
}

struct Stepper {
  explicit Stepper(const World& w, SleepConfig config = {}) : sleep(w, config), d(mj_makeData(sleep.model())) {
    mj_resetData(sleep.model(), d);
    mj_forward(sleep.model(), d);
  }
  ~Stepper() { mj_deleteData(d); }
  void Step() {
    sleep.BeforeStep(d);
    mj_step(sleep.model(), d);
    sleep.AfterStep(d);
  }
  void RunUntil(double t_s) {
    while (d->time < t_s) Step();
  }
  ItemSleep sleep;
  mjData* d;
};

TEST(SleepingItems, AStackSleepsHoldsItsPoseAndWakesWithItsSupport) {
  const auto w = World::Load(Counter());
  const int plate = w->FindItem("plate"), knife = w->FindItem("knife"), cup = w->FindItem("cup");
  Stepper s(*w);
  EXPECT_NE(s.sleep.model(), w->model());  // the trial's own copy; the shared model stays as compiled
  s.RunUntil(2.0);
  for (int i : {plate, knife, cup}) EXPECT_TRUE(s.sleep.asleep(i)) << w->items()[i].name;
  // Their contacts are off: none of the next steps' contacts involves an item.
  s.Step();
  for (int c = 0; c < s.d->ncon; ++c) {
    EXPECT_NE(w->geom_agent()[s.d->contact[c].geom1], -2);
    EXPECT_NE(w->geom_agent()[s.d->contact[c].geom2], -2);
  }
  // The knife still lies on the plate, which lies on the counter, and stays exactly there.
  const ItemHandle& k = w->items()[knife];
  EXPECT_NEAR(s.d->qpos[k.qpos_adr + 2], 0.92, 0.002);
  EXPECT_NEAR(s.d->qpos[w->items()[plate].qpos_adr + 2], 0.9, 0.002);
  std::vector<mjtNum> held(s.d->qpos, s.d->qpos + w->model()->nq);
  s.RunUntil(3.0);
  EXPECT_EQ(std::memcmp(held.data(), s.d->qpos, sizeof(mjtNum) * held.size()), 0);
  // A gripper pulls the plate from under the knife (it writes the free joint): the plate and the
  // knife on it wake, the cup sleeps on.
  const int wakes = s.sleep.wakes();
  s.d->qpos[w->items()[plate].qpos_adr] += 0.3;
  s.Step();
  EXPECT_FALSE(s.sleep.asleep(plate));
  EXPECT_FALSE(s.sleep.asleep(knife));
  EXPECT_TRUE(s.sleep.asleep(cup));
  EXPECT_EQ(s.sleep.wakes(), wakes + 2);
  // Handed back to physics, the knife drops onto the counter; both settle and sleep again.
  s.RunUntil(5.0);
  EXPECT_TRUE(s.sleep.asleep(plate));
  EXPECT_TRUE(s.sleep.asleep(knife));
  EXPECT_NEAR(s.d->qpos[k.qpos_adr + 2], 0.9, 0.003);
  test::ExpectNoWarnings(s.d);
}

TEST(SleepingItems, AHumanInContactRangeWakesAnItem) {
  const auto w = World::Load(Counter());
  const int cup = w->FindItem("cup");
  Stepper s(*w);
  s.RunUntil(1.5);
  ASSERT_TRUE(s.sleep.asleep(cup));
  const AgentHandle& h = w->agents()[w->FindAgent("H")];
  SetMocapPose(h, s.d, {6.0, 3.3, 0.0});  // 1.3 m in front of the cup: out of range
  for (int k = 0; k < 5; ++k) s.Step();
  EXPECT_TRUE(s.sleep.asleep(cup));
  SetMocapPose(h, s.d, {6.0, 4.25, 0.0});  // leaning on the counter's edge next to the cup
  s.Step();
  s.Step();
  EXPECT_FALSE(s.sleep.asleep(cup));
  // It stays awake while the human is there, and sleeps again once the human has left.
  s.RunUntil(3.0);
  EXPECT_FALSE(s.sleep.asleep(cup));
  SetMocapPose(h, s.d, {2.0, 2.0, 0.0});
  s.RunUntil(4.0);
  EXPECT_TRUE(s.sleep.asleep(cup));
}

TEST(SleepingItems, SwitchedOffNothingSleepsAndNothingIsCopied) {
  const auto w = World::Load(Counter());
  Stepper s(*w, SleepConfig{.enabled = false});
  EXPECT_EQ(s.sleep.model(), w->model());
  s.RunUntil(1.5);
  EXPECT_EQ(s.sleep.sleeps(), 0);
  EXPECT_FALSE(s.sleep.asleep(w->FindItem("cup")));
}

}  // namespace
}  // namespace hrisim
