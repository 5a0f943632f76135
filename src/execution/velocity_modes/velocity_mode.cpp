#include "execution/velocity_modes/velocity_mode.h"

namespace hrisim {

const char* VelocityPhaseName(VelocityPhase p) {
  switch (p) {
    case VelocityPhase::kCruise:
      return "cruise";
    case VelocityPhase::kBrake:
      return "brake";
    case VelocityPhase::kWait:
      return "wait";
    case VelocityPhase::kRestart:
      return "restart";
  }
  return "?";
}

}  // namespace hrisim
