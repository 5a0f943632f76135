// A human behaviour of one's own: walks from its start to `to` and back, `laps` times, at
// `speed_mps`, ignoring everyone (a person pacing in a corridor).
#include <cmath>

#include "common/params.h"
#include "plugins.h"

namespace hrisim::test {
namespace {

struct PacingParams {
  Vec2 to_m = Vec2::Zero();
  double speed_mps = 0.5;
  int laps = 1;
};

class Pacing final : public HumanBehaviour {
 public:
  Pacing(Pose2 start, PacingParams p) : start_(start.position()), p_(p) {}
  Pose2 PoseAt(double t_s, double) override {
    const Vec2 d = p_.to_m - start_;
    const double leg_s = d.norm() / p_.speed_mps;
    const double total_s = 2.0 * leg_s * p_.laps;
    done_ = t_s >= total_s;
    const double t = std::min(t_s, total_s);
    const double u = std::fmod(t, 2.0 * leg_s) / leg_s;  // 0..2: out, then back
    const bool back = u > 1.0 && !done_;
    const Vec2 p = start_ + d * (back ? 2.0 - u : (done_ ? 0.0 : u));
    const Vec2 dir = back ? -d : d;
    return {p.x(), p.y(), std::atan2(dir.y(), dir.x())};
  }
  AgentStatus Status() const override { return {.has_goal = false, .done = done_}; }

 private:
  Vec2 start_;
  PacingParams p_;
  bool done_ = false;
};

}  // namespace

Registry<HumanBehaviourFactory>::Entry PacingHuman() {
  using P = PacingParams;
  const ParamTable<P> table{ParamComponent<P>("to", "(required)", "the far end: a site or [x_m, y_m]"),
                            ParamField("speed_mps", &P::speed_mps, "m/s", "walking speed"),
                            ParamField("laps", &P::laps, "", "out-and-back laps")};
  return {"pacing", "walks out and back, ignoring others (a test plugin)", table.Describe(),
          [table](const ConfigNode& node, const AgentContext& context) -> HumanBehaviourMaker {
            P p;
            table.Parse(node, &p);
            p.to_m = context.resolve_point(node["to"]);
            if (p.speed_mps <= 0 || p.laps < 1) node.Fail("speed_mps must be positive and laps >= 1");
            return [start = context.start, p] { return std::make_unique<Pacing>(start, p); };
          }};
}

}  // namespace hrisim::test
