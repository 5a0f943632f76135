// Robot controller `cautious` (extension.h): no planner; hrisim's go_to_goal, standing still
// while a person is within stop_distance_m inside its forward half-angle.
#include <cmath>
#include <memory>

#include <hrisim/agents/robot_controllers/go_to_goal.h>
#include <hrisim/common/params.h>

#include "extension.h"

namespace lab {
namespace {

using namespace hrisim;

struct CautiousParams {
  double stop_distance_m = 1.2;  // Hall's personal zone: stop before entering it
  double half_angle_rad = 1.0;   // "ahead": within ±57° of the heading
  GoToGoalConfig drive;          // hrisim's go_to_goal does the driving (agents/robot_controllers/go_to_goal.h)
};

// go_to_goal, with the forward speed held at zero while a person is ahead.
class Cautious final : public RobotController {
 public:
  Cautious(const CautiousParams& p, std::vector<Pose2> goals) : p_(p), drive_(p.drive, std::move(goals)) {}
  BaseCommand Compute(const Perception& perception) override {
    BaseCommand c = drive_.Compute(perception);
    if (PersonAhead(perception, perception.agents[perception.self].pose)) c.v_mps = 0.0;
    return c;
  }
  AgentStatus Status() const override { return drive_.Status(); }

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
  GoToGoal drive_;
};

}  // namespace

Registry<RobotControllerFactory>::Entry CautiousController() {
  using P = CautiousParams;
  const ParamTable<P> table{
      ParamField("stop_distance_m", &P::stop_distance_m, "m", "stand still while a person is this close ahead"),
      ParamField("half_angle_rad", &P::half_angle_rad, "rad", "ahead: within this of the heading")};
  return {"cautious", "straight to the goal, stopping for people ahead (lab extension example)", table.Describe(),
          [table](const ConfigNode& params, const AgentContext& context) -> RobotControllerMaker {
            if (context.goals.empty()) params.Fail("controller cautious needs a 'goal' or 'goals'");
            P p;
            table.Parse(params, &p);  // the driving keeps go_to_goal's defaults
            if (p.stop_distance_m < 0) params.Fail("stop_distance_m must not be negative");
            return [p, goals = context.goals] { return std::make_unique<Cautious>(p, goals); };
          }};
}

}  // namespace lab
