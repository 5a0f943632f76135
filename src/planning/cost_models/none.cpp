// The `none` cost model: humans ignored (the baseline).
#include <algorithm>
#include <array>
#include <utility>

#include "planning/cost_models/builtin_params.h"
#include "planning/cost_models/layer_fill.h"

namespace hrisim {
namespace {

class NoneModel final : public CostModel {
 public:
  explicit NoneModel(const CostModelParams&) {}
  std::string_view name() const override { return "none"; }
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate>, CostLayer* out) const override {
    out->Reset(grid, false);
  }
};

}  // namespace

Registry<CostModelFactory>::Entry NoneCostModelEntry() {
  return CostModelEntry<NoneModel>("none", "humans ignored (baseline)", ParamTable<CostModelParams>{});
}

}  // namespace hrisim
