#include "world/sleep.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hrisim {

ItemSleep::ItemSleep(const World& world, SleepConfig config) : world_(world), config_(config) {
  const mjModel* m = world.model();
  if (config_.copy_model || (config_.enabled && !world.items().empty())) model_ = mj_copyModel(nullptr, m);
  if (!config_.enabled || world.items().empty()) return;
  items_.resize(world.items().size());
  item_of_body_.assign(m->nbody, -1);
  for (std::size_t i = 0; i < world.items().size(); ++i) {
    const int root = world.items()[i].body_id;
    for (int b = 0; b < m->nbody; ++b)
      if (m->body_rootid[b] == root) item_of_body_[b] = static_cast<int>(i);
  }
  for (int g = 0; g < m->ngeom; ++g) {
    const int item = item_of_body_[m->geom_bodyid[g]];
    if (item >= 0) {
      items_[item].geoms.push_back(g);
      // Centre of mass to the geom's centre plus the geom's own bounding radius (model frame).
      const int b = m->geom_bodyid[g];
      const double dx = m->geom_pos[3 * g] - m->body_ipos[3 * b], dy = m->geom_pos[3 * g + 1] - m->body_ipos[3 * b + 1],
                   dz = m->geom_pos[3 * g + 2] - m->body_ipos[3 * b + 2];
      items_[item].radius_m =
          std::max(items_[item].radius_m, std::sqrt(dx * dx + dy * dy + dz * dz) + m->geom_rbound[g]);
    } else if (world.geom_agent()[g] >= 0 && (m->geom_contype[g] | m->geom_conaffinity[g]) != 0)
      movers_.push_back(g);
  }
}

ItemSleep::~ItemSleep() {
  if (model_) mj_deleteModel(model_);
}

bool ItemSleep::Written(const mjData* d, int item) const {
  const mjtNum* q = d->qpos + world_.items()[item].qpos_adr;
  for (int k = 0; k < 7; ++k)
    if (q[k] != items_[item].qpos[k]) return true;
  return false;
}

bool ItemSleep::InContactRange(const mjData* d, int item) const {
  const mjModel* m = world_.model();
  auto near = [&](int g, int h) {
    const mjtNum* a = d->geom_xpos + 3 * g;
    const mjtNum* b = d->geom_xpos + 3 * h;
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    const double reach = m->geom_rbound[g] + m->geom_rbound[h] + m->geom_margin[h] + config_.wake_margin_m;
    return dx * dx + dy * dy + dz * dz < reach * reach;
  };
  for (int g : items_[item].geoms) {
    for (int h : movers_)
      if (near(g, h)) return true;
    // Another item moving (carried, falling, settling); one at rest does not wake it.
    for (std::size_t j = 0; j < items_.size(); ++j) {
      if (static_cast<int>(j) == item || items_[j].asleep || items_[j].rest_s > 0) continue;
      for (int h : items_[j].geoms)
        if (near(g, h)) return true;
    }
  }
  return false;
}

void ItemSleep::Sleep(const mjData* d, int item) {
  State& s = items_[item];
  const ItemHandle& h = world_.items()[item];
  s.asleep = true;
  for (int k = 0; k < 7; ++k) s.qpos[k] = d->qpos[h.qpos_adr + k];
  s.support_items.clear();
  for (int c = 0; c < d->ncon; ++c) {
    const int i1 = item_of_body_[model_->geom_bodyid[d->contact[c].geom1]];
    const int i2 = item_of_body_[model_->geom_bodyid[d->contact[c].geom2]];
    if (i1 == item && i2 >= 0 && i2 != item) s.support_items.push_back(i2);
    if (i2 == item && i1 >= 0 && i1 != item) s.support_items.push_back(i1);
  }
  for (int g : s.geoms) {
    model_->geom_contype[g] = 0;
    model_->geom_conaffinity[g] = 0;
  }
  ++sleeps_;
}

void ItemSleep::Wake(mjData* d, int item) {
  State& s = items_[item];
  s.asleep = false;
  s.rest_s = 0.0;
  const ItemHandle& h = world_.items()[item];
  for (int k = 0; k < 6; ++k) d->qvel[h.qvel_adr + k] = 0.0;
  for (int g : s.geoms) {
    model_->geom_contype[g] = world_.model()->geom_contype[g];
    model_->geom_conaffinity[g] = world_.model()->geom_conaffinity[g];
  }
  ++wakes_;
}

void ItemSleep::BeforeStep(mjData* d) {
  if (items_.empty()) return;
  for (std::size_t i = 0; i < items_.size(); ++i)
    if (items_[i].asleep && (Written(d, static_cast<int>(i)) || InContactRange(d, static_cast<int>(i))))
      Wake(d, static_cast<int>(i));
  // Whatever rests on a woken item wakes with it (and so on up a stack).
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < items_.size(); ++i) {
      if (!items_[i].asleep) continue;
      for (int s : items_[i].support_items)
        if (!items_[s].asleep) {
          Wake(d, static_cast<int>(i));
          changed = true;
          break;
        }
    }
  }
}

void ItemSleep::AfterStep(mjData* d) {
  if (items_.empty()) return;
  const std::vector<ItemHandle>& handles = world_.items();
  // Gravity moved the frozen items during the step (their contacts were off): back to the pose.
  for (std::size_t i = 0; i < items_.size(); ++i) {
    if (!items_[i].asleep) continue;
    for (int k = 0; k < 7; ++k) d->qpos[handles[i].qpos_adr + k] = items_[i].qpos[k];
    for (int k = 0; k < 6; ++k) d->qvel[handles[i].qvel_adr + k] = 0.0;
  }
  contacts_.assign(items_.size(), 0);
  touched_.assign(items_.size(), 0);
  const std::vector<int>& owner = world_.geom_agent();
  for (int c = 0; c < d->ncon; ++c) {
    const int g[2] = {d->contact[c].geom1, d->contact[c].geom2};
    for (int k = 0; k < 2; ++k) {
      const int item = item_of_body_[model_->geom_bodyid[g[k]]];
      if (item < 0) continue;
      if (owner[g[1 - k]] >= 0)
        touched_[item] = 1;
      else
        ++contacts_[item];
    }
  }
  const double dt = model_->opt.timestep;
  for (std::size_t i = 0; i < items_.size(); ++i) {
    State& s = items_[i];
    if (s.asleep) continue;
    const mjtNum* v = d->qvel + handles[i].qvel_adr;
    const double point_mps = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
                             std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]) * s.radius_m;
    const bool at_rest = contacts_[i] > 0 && !touched_[i] && point_mps < config_.point_speed_mps;
    s.rest_s = at_rest ? s.rest_s + dt : 0.0;
  }
  // Items at rest long enough and out of everything's contact range sleep; ones touching each
  // other (a stack, neighbours) only together, so waking one wakes the rest (support_items).
  eligible_.assign(items_.size(), 0);
  for (std::size_t i = 0; i < items_.size(); ++i)
    eligible_[i] = !items_[i].asleep && items_[i].rest_s + 0.5 * dt >= config_.rest_time_s &&
                   !InContactRange(d, static_cast<int>(i));
  for (bool changed = true; changed;) {
    changed = false;
    for (int c = 0; c < d->ncon; ++c) {
      const int i1 = item_of_body_[model_->geom_bodyid[d->contact[c].geom1]];
      const int i2 = item_of_body_[model_->geom_bodyid[d->contact[c].geom2]];
      if (i1 < 0 || i2 < 0 || i1 == i2) continue;
      const bool ok1 = items_[i1].asleep || eligible_[i1], ok2 = items_[i2].asleep || eligible_[i2];
      for (const auto& [a, b_ok] : {std::pair{i1, ok2}, std::pair{i2, ok1}})
        if (eligible_[a] && !b_ok) {
          eligible_[a] = 0;
          changed = true;
        }
    }
  }
  for (std::size_t i = 0; i < items_.size(); ++i) {
    if (!eligible_[i]) continue;
    Sleep(d, static_cast<int>(i));
    for (int k = 0; k < 6; ++k) d->qvel[handles[i].qvel_adr + k] = 0.0;
  }
}

}  // namespace hrisim
