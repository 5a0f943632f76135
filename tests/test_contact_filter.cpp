// The box midphase (world/contact_filter.h): the same contacts as MuJoCo's own filter, so the
// same trials, with fewer narrow-phase calls.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "batch/sweep.h"
#include "results/trials_csv.h"
#include "sim/trial.h"
#include "world/contact_filter.h"
#include "world/world.h"
#include "fixture.h"

namespace hrisim {
namespace {

// Runs f with MuJoCo's built-in filter in place of hrisim's (the hook is process-wide; the
// tests run one at a time).
template <typename F>
auto WithoutMidphase(F&& f) {
  InstallMujocoHandlers();
  mjfConFilt saved = mjcb_contactfilter;
  mjcb_contactfilter = nullptr;
  auto result = f();
  mjcb_contactfilter = saved;
  return result;
}

TEST(BoxMidphase, IsInstalledWithTheMujocoHandlers) {
  InstallMujocoHandlers();
  EXPECT_EQ(mjcb_contactfilter, &BoxMidphaseFilter);
}

// A tilted long box (a wall) and free geoms of every kind hrisim uses, some with a margin,
// dropped at random poses around it, on the floor and in the air: after mj_forward the contact
// list is the same with and without the filter, contact for contact.
TEST(BoxMidphase, FindsExactlyTheContactsOfMujocosOwnFilter) {
  const std::string xml = R"(
<mujoco>
  <option><flag multiccd="enable"/></option>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <geom name="wall" type="box" pos="0 0 0.5" euler="0 0.2 0.4" size="2.5 0.05 0.5"/>
    <body name="cylinder"><freejoint/><geom type="cylinder" size="0.26 0.15"/></body>
    <body name="sphere"><freejoint/><geom type="sphere" size="0.05" margin="0.02"/></body>
    <body name="capsule"><freejoint/><geom type="capsule" size="0.25 0.6" margin="0.01"/></body>
    <body name="box"><freejoint/><geom type="box" size="0.1 0.05 0.02"/></body>
    <body name="ghost"><freejoint/><geom type="sphere" size="0.1" contype="0" conaffinity="0"/></body>
  </worldbody>
</mujoco>)";
  ModelPtr model = LoadMjcfString(xml, "midphase");
  const mjModel* m = model.get();
  // Two mjData given the same poses, one through each filter: mj_forward renormalises the free
  // joints' quaternions in qpos, so a second call on the same mjData sees poses a bit apart.
  mjData* d = mj_makeData(m);
  mjData* plain = mj_makeData(m);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int pairs_in_contact = 0, dropped = 0;
  for (int pose = 0; pose < 2000; ++pose) {
    for (int b = 1; b < m->nbody; ++b) {
      mjtNum* q = d->qpos + m->jnt_qposadr[m->body_jntadr[b]];
      // Near the wall: within ±0.6 m across it, anywhere along it and beyond its ends.
      q[0] = 3.0 * u(rng);
      q[1] = 0.6 * u(rng);
      q[2] = 0.6 + 0.6 * u(rng);
      mjtNum quat[4] = {1 + u(rng), u(rng), u(rng), u(rng)};
      mju_normalize4(quat);
      mju_copy4(q + 3, quat);
    }
    mju_copy(plain->qpos, d->qpos, m->nq);
    InstallMujocoHandlers();
    mj_forward(m, d);
    // Pairs with the wall that MuJoCo's bounding-sphere test keeps and the box test drops.
    for (int g = 2; g < m->ngeom; ++g) {
      const bool spheres_overlap = mju_dist3(d->geom_xpos + 3, d->geom_xpos + 3 * g) <=
                                   m->geom_rbound[1] + m->geom_rbound[g] + m->geom_margin[g];
      dropped += m->geom_contype[g] && spheres_overlap && BoxMidphaseFilter(m, d, 1, g);
    }
    WithoutMidphase([&] {
      mj_forward(m, plain);
      return 0;
    });
    ASSERT_EQ(d->ncon, plain->ncon) << "pose " << pose;
    for (int i = 0; i < d->ncon; ++i) {
      EXPECT_EQ(d->contact[i].geom1, plain->contact[i].geom1) << "pose " << pose;
      EXPECT_EQ(d->contact[i].geom2, plain->contact[i].geom2) << "pose " << pose;
      EXPECT_EQ(d->contact[i].dist, plain->contact[i].dist) << "pose " << pose;
      pairs_in_contact += d->contact[i].geom1 == 1 || d->contact[i].geom2 == 1;  // with the wall
    }
  }
  EXPECT_GT(pairs_in_contact, 100);  // the poses did test contacts with the wall
  EXPECT_GT(dropped, 1000);          // and the filter did drop pairs the narrow phase would have seen (3510)
  mj_deleteData(plain);
  mj_deleteData(d);
}

// Whole trials: E2a's strategy C robots squeeze past each other along the corridor walls; the
// kitchen has items on counters. Each trial's row is byte for byte the same with MuJoCo's own filter.
TEST(BoxMidphase, LeavesTrialsUnchanged) {
  for (const auto& [file, variant] : {std::pair{"e2a-corridor.yaml", "C"}, std::pair{"e3-kitchen.yaml", ""}}) {
    const Sweep sweep = LoadSweep(test::SourceDir() + "/scenarios/" + file);
    const Scenario& s = FindConfiguration(sweep, variant).scenario;
    auto row = [&] { return TrialsCsvLine(s, TrialRow{"t", "", {}, RunTrial(s, 11)}); };
    const std::string with = row();
    const std::string without = WithoutMidphase(row);
    EXPECT_EQ(with, without) << file;
  }
}

}  // namespace
}  // namespace hrisim
