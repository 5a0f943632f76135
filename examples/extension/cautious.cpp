// Robot controller `cautious` (extension.h): no planner; turns towards its goal and drives,
// and stands still while a person is within stop_distance_m inside its forward half-angle.
#include <cmath>
#include <memory>

#include <hrisim/common/params.h>

#include "extension.h"

namespace lab {
namespace {

using namespace hrisim;

struct CautiousParams {
  double stop_distance_m = 1.2;  // Hall's personal zone: stop before entering it
  double half_angle_rad = 1.0;   // "ahead": within ±57° of the heading
  double goal_tolerance_m = 0.05;
  double heading_gain = 2.0;  // ω = gain · heading error [1/s]
};

class Cautious final : public RobotController {
 public:
  Cautious(const CautiousParams& p, std::vector<Pose2> goals) : p_(p), goals_(std::move(goals)) {}
  BaseCommand Compute(const Perception& perception) override {
    const Pose2& self = perception.agents[perception.self].pose;
    while (next_ < goals_.size() && (goals_[next_].position() - self.position()).norm() < p_.goal_tolerance_m) ++next_;
    if (done()) return {};
    const Vec2 to_goal = goals_[next_].position() - self.position();
    const double error = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - self.yaw_rad);
    BaseCommand c;
    c.omega_radps = p_.heading_gain * error;
    if (std::abs(error) < 0.2 && !PersonAhead(perception, self)) c.v_mps = to_goal.norm();  // RobotAgent caps it
    return c;
  }
  bool has_goal() const override { return !goals_.empty(); }
  bool done() const override { return next_ >= goals_.size(); }
  const char* state() const override { return "moving"; }

 private:
  bool PersonAhead(const Perception& perception, const Pose2& self) const {
    for (const AgentView& a : perception.agents) {
      if (!a.is_human) continue;
      const Vec2 rel = a.pose.position() - self.position();
      const double bearing = WrapAngle(std::atan2(rel.y(), rel.x()) - self.yaw_rad);
      if (rel.norm() - a.radius_m < p_.stop_distance_m && std::abs(bearing) < p_.half_angle_rad) return true;
    }
    return false;
  }

  CautiousParams p_;
  std::vector<Pose2> goals_;
  std::size_t next_ = 0;
};

}  // namespace

Registry<RobotControllerFactory>::Entry CautiousController() {
  using P = CautiousParams;
  const ParamTable<P> table{
      ParamField("stop_distance_m", &P::stop_distance_m, "m", "stand still while a person is this close ahead"),
      ParamField("half_angle_rad", &P::half_angle_rad, "rad", "ahead: within this of the heading"),
      ParamField("goal_tolerance_m", &P::goal_tolerance_m, "m", "a goal counts as reached within this"),
      ParamField("heading_gain", &P::heading_gain, "1/s", "ω = gain · heading error")};
  return {"cautious", "straight to the goal, stopping for people ahead (lab extension example)", table.Describe(),
          [table](const ConfigNode& params, const AgentContext& context) -> RobotControllerMaker {
            if (context.goals.empty()) params.Fail("controller cautious needs a 'goal' or 'goals'");
            P p;
            table.Parse(params, &p);
            if (p.stop_distance_m < 0) params.Fail("stop_distance_m must not be negative");
            return [p, goals = context.goals] { return std::make_unique<Cautious>(p, goals); };
          }};
}

}  // namespace lab
