#include "results/timeseries.h"

#include <fmt/core.h>

#include "common/geometry.h"
#include "results/trials_csv.h"

namespace hrisim {
namespace {

// Waypoints for drawing: 1 cm is below what the replay can show and keeps a plan of a
// 10 m grid path to a few dozen points (the file stays within twice its size without plans).
constexpr double kPlanTolerance_m = 0.01;

void Simplify(const std::vector<Vec2>& p, std::size_t a, std::size_t b, double tol, std::vector<bool>* keep) {
  if (b <= a + 1) return;
  double worst = -1.0;
  std::size_t at = a;
  for (std::size_t i = a + 1; i < b; ++i) {
    const double d = DistanceToPath({p[a], p[b]}, p[i]);
    if (d > worst) worst = d, at = i;
  }
  if (worst <= tol) return;
  (*keep)[at] = true;
  Simplify(p, a, at, tol, keep);
  Simplify(p, at, b, tol, keep);
}

std::string FormatPoints(const std::vector<Vec2>& points) {
  std::string out;
  for (const Vec2& v : points) out += fmt::format("{}{:.2f} {:.2f}", out.empty() ? "" : " ", v.x(), v.y());
  return out;
}

std::string FormatPlan(const std::vector<Vec2>& plan) {
  return plan.empty() ? "-" : FormatPoints(SimplifyPolyline(plan, kPlanTolerance_m));
}

// An intent's three cells: its path (as a plan), its predictions (tracks separated by ";",
// each unsimplified: its points are moments) and its text; "-" for an empty part.
std::string FormatIntent(const AgentIntent& intent) {
  std::string tracks;
  for (const std::vector<Vec2>& t : intent.predictions_m) {
    if (!tracks.empty()) tracks += ';';
    tracks += FormatPoints(t);
  }
  return fmt::format(",{},{},{}", FormatPlan(intent.path_m), tracks.empty() ? "-" : tracks,
                     intent.text.empty() ? "-" : FormatCsvField(intent.text));
}

}  // namespace

std::vector<Vec2> SimplifyPolyline(const std::vector<Vec2>& points_m, double tolerance_m) {
  if (points_m.size() <= 2) return points_m;
  std::vector<bool> keep(points_m.size(), false);
  keep.front() = keep.back() = true;
  Simplify(points_m, 0, points_m.size() - 1, tolerance_m, &keep);
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < points_m.size(); ++i)
    if (keep[i]) out.push_back(points_m[i]);
  return out;
}

std::string FormatTimeseriesCsv(const Scenario& s, const TrialResult& r) {
  // Intent columns only for the agents that declared one (planners from outside).
  std::vector<bool> intents(s.agents.size(), false);
  for (const TrajectorySample& t : r.trajectory)
    for (const auto& [agent, intent] : t.new_intents)
      if (agent < intents.size()) intents[agent] = true;
  std::string out = "t_s";
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const std::string name = FormatCsvField(s.agents[i].name);
    out += fmt::format(",{0}.x_m,{0}.y_m,{0}.yaw_rad,{0}.speed_mps,{0}.plan_id,{0}.state,{0}.phase,{0}.plan", name);
    if (intents[i]) out += fmt::format(",{0}.intent_path,{0}.intent_predictions,{0}.intent_text", name);
  }
  out += "\n";
  std::vector<std::string> plans(s.agents.size()), intent_cells(s.agents.size());
  for (const TrajectorySample& t : r.trajectory) {
    for (std::string& p : plans) p.clear();
    for (std::string& c : intent_cells) c = ",,,";
    for (const auto& [agent, plan] : t.new_plans)
      if (agent < plans.size()) plans[agent] = FormatPlan(plan);
    for (const auto& [agent, intent] : t.new_intents)
      if (agent < intent_cells.size()) intent_cells[agent] = FormatIntent(intent);
    out += fmt::format("{:.9g}", t.t_s);
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
      const Pose2 p = i < t.poses.size() ? t.poses[i] : Pose2{};
      const double v = i < t.speeds_mps.size() ? t.speeds_mps[i] : 0.0;
      const int plan = i < t.plan_ids.size() ? t.plan_ids[i] : -1;
      const char* state = i < t.states.size() && t.states[i] ? t.states[i] : "";
      const char* phase = i < t.velocity_phases.size() && t.velocity_phases[i] ? t.velocity_phases[i] : "";
      out += fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{},{},{},{}", p.x_m, p.y_m, p.yaw_rad, v, plan, state, phase,
                         plans[i]);
      if (intents[i]) out += intent_cells[i];
    }
    out += "\n";
  }
  return out;
}

}  // namespace hrisim
