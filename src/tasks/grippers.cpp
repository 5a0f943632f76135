#include "tasks/grippers.h"

#include <cmath>
#include <utility>

#include <fmt/core.h>

namespace hrisim {

Grippers::Grippers(const std::vector<ItemHandle>* items, GripperConfig config) : items_(items), config_(config) {}

void Grippers::Reset() {
  hands_ = {};
  request_.reset();
  outcome_.reset();
  items_moved_ = 0;
}

void Grippers::RequestPick(int item, bool both_hands) { request_ = Request{true, item, both_hands, {}}; }

void Grippers::RequestPlace(int item, const PlacePoint& where) { request_ = Request{false, item, false, where}; }

std::optional<GripperOutcome> Grippers::TakeOutcome() { return std::exchange(outcome_, std::nullopt); }

void Grippers::Pin(mjData* d, int item, Vec2 xy_m, double z_m, double yaw_rad) const {
  const ItemHandle& h = (*items_)[item];
  mjtNum* q = d->qpos + h.qpos_adr;
  q[0] = xy_m.x();
  q[1] = xy_m.y();
  q[2] = z_m;
  q[3] = std::cos(0.5 * yaw_rad);  // yaw-only quaternion (w, x, y, z)
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(0.5 * yaw_rad);
  for (int k = 0; k < 6; ++k) d->qvel[h.qvel_adr + k] = 0.0;
}

void Grippers::Apply(mjData* d, const Pose2& base) {
  if (request_) {
    const Request r = *request_;
    request_.reset();
    if (r.item < 0 || r.item >= static_cast<int>(items_->size())) {
      outcome_ = GripperOutcome{false, fmt::format("no item {}", r.item)};
    } else if (r.pick) {
      const ItemHandle& h = (*items_)[r.item];
      const Vec2 at(d->qpos[h.qpos_adr], d->qpos[h.qpos_adr + 1]);
      const double reach = (at - base.position()).norm();
      if (hands_.Carries(r.item))
        outcome_ = GripperOutcome{false, fmt::format("{} is already held", h.name)};
      else if (reach > config_.reach_m)
        outcome_ = GripperOutcome{false, fmt::format("{} is {:.2f} m away, out of reach", h.name, reach)};
      else if (!hands_.Take(r.item, r.both_hands))
        outcome_ = GripperOutcome{false, fmt::format("no free hand for {}", h.name)};
      else
        outcome_ = GripperOutcome{};
    } else if (!hands_.Release(r.item)) {
      outcome_ = GripperOutcome{false, fmt::format("{} is not held", (*items_)[r.item].name)};
    } else {
      Pin(d, r.item, r.where.position_m, r.where.z_m + config_.place_lift_m, r.where.yaw_rad);
      ++items_moved_;
      outcome_ = GripperOutcome{};
    }
  }
  const Vec2 ahead = Heading(base.yaw_rad), left = Heading(base.yaw_rad + 0.5 * kPi);
  const Vec2 front = base.position() + config_.hold_forward_m * ahead;
  const double across = base.yaw_rad + 0.5 * kPi;  // long axis across the robot's front
  if (hands_.item[0] != Hands::kEmpty && hands_.item[0] == hands_.item[1]) {
    Pin(d, hands_.item[0], front, config_.hold_height_m, across);
    return;
  }
  for (int k = 0; k < 2; ++k)
    if (hands_.item[k] != Hands::kEmpty)
      Pin(d, hands_.item[k], front + (k == 0 ? 1.0 : -1.0) * config_.hold_side_m * left, config_.hold_height_m, across);
}

}  // namespace hrisim
