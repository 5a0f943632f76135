// A cost model with a parameter of its own: a safety bubble only. Human collision discs are
// blocked (safe planning) and σ = scale · exp(−d² / 2 w²) with w = width_m, no visibility or
// hidden-zone costs, so the robot keeps a wider berth than Static (README "Add a cost model").
#include <algorithm>
#include <cmath>

#include "common/params.h"
#include "plugins.h"

namespace hrisim::test {
namespace {

struct WideBerthParams {
  double width_m = 1.0;  // σ of the bubble
  // Its own peak in σ units, not the built-in models' social_scale (Static's safety peak,
  // HANP's 2370 ≈ 355 σ, would make a bubble this wide a wall): about HANP's visibility peak
  // behind a person (≈ 24 σ), halved.
  double social_scale = 10.0;
  double robot_radius_m = kB21Radius_m;
};

class WideBerthModel final : public CostModel {
 public:
  explicit WideBerthModel(const WideBerthParams& p) : p_(p) {}
  std::string_view name() const override { return "wide_berth"; }
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, CostLayer* out) const override {
    out->Reset(grid, /*directional_layer=*/false, static_cast<float>(p_.social_scale));
    for (int i = 0; i < grid.num_cells(); ++i) {
      if (grid.occupied[i]) continue;
      const Vec2 c = CellCenter(grid, grid.CellOf(i));
      for (const HumanEstimate& h : humans) {
        const double d = (c - h.position_m).norm();
        if (d <= h.radius_m + p_.robot_radius_m) out->blocked[i] = 1;
        out->social[i] = std::max(
            out->social[i], static_cast<float>(p_.social_scale * std::exp(-d * d / (2 * p_.width_m * p_.width_m))));
      }
    }
  }

 private:
  WideBerthParams p_;
};

}  // namespace

Registry<CostModelFactory>::Entry WideBerthCostModel() {
  using P = WideBerthParams;
  const ParamTable<P> table{ParamField("width_m", &P::width_m, "m", "σ of the safety bubble"),
                            ParamField("social_scale", &P::social_scale, "", "σ's upper bound")};
  return {"wide_berth", "a wide safety bubble, humans' discs blocked (a test plugin)", table.Describe(),
          [table](const ConfigNode& node, const CostModelContext& context) -> CostModelMaker {
            P p;
            p.robot_radius_m = context.robot_radius_m;
            table.Parse(node, &p);
            if (p.width_m <= 0) node.Fail("width_m must be positive");
            return [p] { return std::make_unique<WideBerthModel>(p); };
          }};
}

}  // namespace hrisim::test
