// The `none` velocity mode: always the maximum speed.
#include "execution/velocity_modes/prediction.h"

namespace hrisim {
namespace {

struct NoneConfig {};
struct NoneMode : VelocityMode {
  explicit NoneMode(NoneConfig) {}
  double SpeedLimit(const VelocityInput& in) override { return in.max_speed_mps; }
};

}  // namespace

Registry<VelocityModeFactory>::Entry NoneVelocityModeEntry() {
  return VelocityModeEntry<NoneMode>("none", "always the maximum speed", ParamTable<NoneConfig>{});
}

}  // namespace hrisim
