// Cost model `keep_right` (extension.h). Written against hrisim's CostModel interface exactly
// like a built-in one (hrisim/planning/cost_models/cost_model.h): Evaluate fills the planner's cost layer.
#include <algorithm>
#include <cmath>
#include <memory>

#include <hrisim/common/params.h>

#include "extension.h"

namespace lab {
namespace {

using namespace hrisim;

struct KeepRightParams {
  double width_m = 0.8;      // σ of the cost's fall-off around a person
  double side_cost = 10.0;   // peak cost on a walking person's left, in σ units
  double bubble_cost = 3.0;  // peak cost all around (standing people get only this)
  double robot_radius_m = kB21Radius_m;
};

class KeepRight final : public CostModel {
 public:
  explicit KeepRight(const KeepRightParams& p) : p_(p) {}
  std::string_view name() const override { return "keep_right"; }
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, CostLayer* out) const override {
    out->Reset(grid, /*directional_layer=*/false, static_cast<float>(p_.side_cost + p_.bubble_cost));
    for (int i = 0; i < grid.num_cells(); ++i) {
      if (grid.occupied[i]) continue;
      const Vec2 c = CellCenter(grid, grid.CellOf(i));
      for (const HumanEstimate& h : humans) {
        const Vec2 rel = c - h.position_m;
        const double d = rel.norm();
        if (d <= h.radius_m + p_.robot_radius_m) out->blocked[i] = 1;
        double peak = p_.bubble_cost;
        if (h.moving()) {
          const Vec2 dir = h.velocity_mps.normalized();
          const double left = dir.x() * rel.y() - dir.y() * rel.x();  // > 0: on the person's left
          if (left > 0) peak += p_.side_cost;
        }
        out->social[i] =
            std::max(out->social[i], static_cast<float>(peak * std::exp(-d * d / (2 * p_.width_m * p_.width_m))));
      }
    }
  }

 private:
  KeepRightParams p_;
};

}  // namespace

Registry<CostModelFactory>::Entry KeepRightCostModel() {
  using P = KeepRightParams;
  const ParamTable<P> table{ParamField("width_m", &P::width_m, "m", "σ of the fall-off around a person"),
                            ParamField("side_cost", &P::side_cost, "", "extra peak on a walking person's left"),
                            ParamField("bubble_cost", &P::bubble_cost, "", "peak all around a person")};
  return {"keep_right", "pass walking people on their right (lab extension example)", table.Describe(),
          [table](const ConfigNode& node, const CostModelContext& context) -> CostModelMaker {
            P p;
            p.robot_radius_m = context.robot_radius_m;
            table.Parse(node, &p);
            if (p.width_m <= 0) node.Fail("width_m must be positive");
            if (p.side_cost < 0 || p.bubble_cost < 0) node.Fail("side_cost and bubble_cost must not be negative");
            return [p] { return std::make_unique<KeepRight>(p); };
          }};
}

}  // namespace lab
