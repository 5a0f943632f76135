// Fig 3.18 (§3.3.1) as `hrisim reproduce` draws it: three moments of one real E1 Static trial,
// chosen from the trial itself (analysis/plan_sequence.h), and the pictures written for REPORT.md.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <lodepng.h>

#include "analysis/plan_sequence.h"
#include "batch/sweep.h"
#include "fixture.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

Sweep E1(int trials) {
  SweepOverrides o;
  o.trials = trials;
  return LoadSweep(test::SourceDir() + "/scenarios/e1-crossing.yaml", o);
}

TEST(PlanSequence, E1StaticGoesFromFrontThroughALongerDetourToBehind) {
  const Sweep sweep = E1(5);
  const PlanSequence seq = FindPlanSequence(sweep, {});
  ASSERT_TRUE(seq.found) << seq.note;
  ASSERT_EQ(seq.moments.size(), 3u);
  const PlanMoment &a = seq.moments[0], &b = seq.moments[1], &c = seq.moments[2];
  EXPECT_LT(a.t_s, b.t_s);
  EXPECT_LT(b.t_s, c.t_s);
  EXPECT_EQ(a.side, PassingSide::kFront);
  EXPECT_EQ(b.side, PassingSide::kFront);
  EXPECT_EQ(c.side, PassingSide::kBehind);
  EXPECT_GT(b.path_length_m, a.path_length_m) << "the detour in front grows (Fig 3.18b)";
  EXPECT_DOUBLE_EQ(seq.period_s, 1.0);  // E1 replans at 1 Hz (§3.3.1)
  // The views replan from true poses; the trial's own executor (tracker estimates, ≈ 0.3 s plan
  // latency) switched behind at nearly the same time.
  ASSERT_TRUE(std::isfinite(seq.record_first_behind_s));
  EXPECT_NEAR(c.t_s, seq.record_first_behind_s, 2.0 * seq.period_s);
  EXPECT_EQ(seq.trial_id.rfind("static/", 0), 0u) << seq.trial_id;
}

TEST(PlanSequence, WritesThreeNonTrivialPicturesAndTheirTable) {
  const PlanSequence seq = FindPlanSequence(E1(5), {});
  ASSERT_TRUE(seq.found) << seq.note;
  const std::string dir = test::TempDir();
  WritePlanSequence(dir, seq);
  for (int m = 1; m <= 3; ++m) {
    const std::string png = dir + "/fig3_18_" + std::to_string(m) + ".png";
    std::vector<unsigned char> rgb;
    unsigned w = 0, h = 0;
    ASSERT_EQ(lodepng::decode(rgb, w, h, png, LCT_RGB, 8), 0u) << png;
    EXPECT_EQ(static_cast<int>(w), seq.moments[m - 1].image.width_px);
    EXPECT_GT(w * h, 100u * 100u);
    std::set<uint32_t> colours;
    bool path_blue = false;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
      colours.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
      path_blue |= rgb[i] == 0 && rgb[i + 1] == 90 && rgb[i + 2] == 255;
    }
    EXPECT_GT(colours.size(), 20u) << png << ": a cost field, not a blank picture";
    EXPECT_TRUE(path_blue) << png << ": the plan is drawn";
  }
  std::ifstream in(dir + "/fig3_18.csv");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string csv = ss.str();
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
  EXPECT_NE(csv.find(",front,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",behind,"), std::string::npos) << csv;

  // Not found: earlier pictures are removed, so a report never shows a stale sequence.
  WritePlanSequence(dir, PlanSequence{});
  EXPECT_FALSE(fs::exists(dir + "/fig3_18_1.png"));
  EXPECT_FALSE(fs::exists(dir + "/fig3_18.csv"));
}

TEST(PlanSequence, AnUnknownVariantOrAgentIsABadConfiguration) {
  const Sweep sweep = E1(1);
  PlanSequenceConfig c;
  c.variant = "nope";
  EXPECT_NE(test::ConfigErrorOf([&] { FindPlanSequence(sweep, c); }).find("nope"), std::string::npos);
  c = {};
  c.agent = "nobody";
  EXPECT_NE(test::ConfigErrorOf([&] { FindPlanSequence(sweep, c); }).find("agents: robot, interferer"),
            std::string::npos);
}

}  // namespace
}  // namespace hrisim
