#include "batch/trial_drawing.h"

#include <algorithm>
#include <cmath>

#include "render/palette.h"
#include "world/world.h"

namespace hrisim {
namespace {

void SetRgba(Rgb8 c, float alpha, float out[4]) {
  out[0] = c.r / 255.0f;
  out[1] = c.g / 255.0f;
  out[2] = c.b / 255.0f;
  out[3] = alpha;
}

// Towards white by `f` (0: the colour, 1: white): plans, so they do not read as trails.
void Tint(const float in[4], float f, float alpha, float out[4]) {
  for (int i = 0; i < 3; ++i) out[i] = in[i] + (1.0f - in[i]) * f;
  out[3] = alpha;
}

// Faint trails of further trials (Fig 3.17b).
constexpr float kOtherTrialAlpha = 0.35f;
// Position marks of the plan style: this fraction of the agent's radius.
constexpr double kMarkRadiusFraction = 0.25;

}  // namespace

bool ParseRenderStyle(const std::string& name, RenderStyle* out) {
  if (name == "frame") {
    *out = RenderStyle::kFrame;
  } else if (name == "footprints") {
    *out = RenderStyle::kFootprints;
  } else if (name == "plan") {
    *out = RenderStyle::kPlan;
  } else {
    return false;
  }
  return true;
}

SceneLook TrialSceneLook(const Scenario& s, Background background, bool crop, int multisamples) {
  SceneLook look;
  look.background = background;
  look.crop = crop;
  look.multisamples = multisamples;
  std::size_t robots = 0, humans = 0;
  for (std::size_t i = 0; i < s.agents.size() && i < s.world->agents().size(); ++i) {
    const AgentHandle& h = s.world->agents()[i];
    AgentLook a;
    a.name = s.agents[i].name;
    a.body_id = h.body_id;
    a.human = s.agents[i].kind == AgentKind::kHuman;
    a.radius_m = h.radius_m > 0 ? h.radius_m : 0.25;
    SetRgba(a.human ? HumanColour(humans++) : RobotColour(robots++), 1.0f, a.rgba);
    look.agents.push_back(std::move(a));
  }
  for (const ItemHandle& item : s.world->items()) {
    ItemLook l;
    l.body_id = item.body_id;
    SetRgba(ItemKindColour(item.kind), 1.0f, l.rgba);
    look.items.push_back(l);
  }
  return look;
}

FrameOverlays TrialFrame(const Scenario& s, const TrialResult& r, const mjData* d, const TrialDrawing& drawing,
                         const std::vector<TrialResult>& others) {
  const SceneLook look = TrialSceneLook(s);
  FrameOverlays frame;
  frame.scale_bar = drawing.scale_bar;
  frame.legend = drawing.legend;
  frame.time_stamp = drawing.time_stamp;
  frame.time_s = d != nullptr ? d->time : r.sim_time_s;
  const std::size_t n = look.agents.size();

  for (const TrialResult& other : others) {
    for (std::size_t i = 0; i < n; ++i) {
      Polyline2 trail;
      std::copy(look.agents[i].rgba, look.agents[i].rgba + 3, trail.rgba);
      trail.rgba[3] = kOtherTrialAlpha;
      trail.width_scale = 0.6;
      for (const TrajectorySample& t : other.trajectory) {
        if (i < t.poses.size()) trail.points_m.push_back(t.poses[i].position());
      }
      frame.lines.push_back(std::move(trail));
    }
  }

  for (std::size_t i = 0; i < n; ++i) {
    const AgentLook& a = look.agents[i];
    Polyline2 trail;
    std::copy(a.rgba, a.rgba + 4, trail.rgba);
    if (drawing.style == RenderStyle::kFootprints) trail.width_scale = 0.5;
    FigureMotion motion;
    double next_mark_s = 0.0;
    const TrajectorySample* last = nullptr;
    for (const TrajectorySample& t : r.trajectory) {
      if (i >= t.poses.size()) continue;
      const Vec2 p = t.poses[i].position();
      if (!trail.points_m.empty()) motion.walked_m += (p - trail.points_m.back()).norm();
      trail.points_m.push_back(p);
      if (i < t.speeds_mps.size()) motion.speed_mps = t.speeds_mps[i];
      last = &t;
      if (drawing.style != RenderStyle::kFrame && t.t_s + 1e-9 >= next_mark_s) {
        next_mark_s += drawing.interval_s;
        Circle2 c;
        c.center_m = p;
        c.yaw_rad = t.poses[i].yaw_rad;
        std::copy(a.rgba, a.rgba + 4, c.rgba);
        if (drawing.style == RenderStyle::kFootprints) {
          c.radius_m = a.radius_m;
          c.dashed = true;  // earlier spots (Fig 3.11); the current one is drawn solid below
        } else {
          c.radius_m = kMarkRadiusFraction * a.radius_m;
          c.filled = true;
        }
        frame.circles.push_back(c);
      }
    }
    // Up to the body's pose now, so the gait moves between trajectory samples too.
    if (d != nullptr && a.body_id >= 0) {
      const Vec2 now(d->xpos[3 * a.body_id], d->xpos[3 * a.body_id + 1]);
      if (!trail.points_m.empty()) motion.walked_m += (now - trail.points_m.back()).norm();
      trail.points_m.push_back(now);
      if (drawing.style == RenderStyle::kFootprints) {
        Circle2 c;
        c.center_m = now;
        c.radius_m = a.radius_m;
        c.yaw_rad = std::atan2(d->xmat[9 * a.body_id + 3], d->xmat[9 * a.body_id]);
        std::copy(a.rgba, a.rgba + 4, c.rgba);
        frame.circles.push_back(c);
      }
    } else if (last != nullptr && drawing.style == RenderStyle::kFootprints && !frame.circles.empty()) {
      frame.circles.back().dashed = false;
    }
    frame.motion.push_back(motion);
    frame.lines.push_back(std::move(trail));
    if (drawing.style != RenderStyle::kFootprints && i < r.final_plans.size() && r.final_plans[i].size() >= 2) {
      Polyline2 plan;
      Tint(a.rgba, 0.3f, 1.0f, plan.rgba);
      plan.dashed = true;
      plan.width_scale = 0.8;
      plan.points_m = r.final_plans[i];
      frame.lines.push_back(std::move(plan));
    }
  }
  return frame;
}

}  // namespace hrisim
