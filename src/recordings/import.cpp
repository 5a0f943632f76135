#include "recordings/import.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "common/config.h"
#include "common/config_error.h"

namespace hrisim {
namespace {

// Walking, not standing, for the main flow's direction (well above kStandingSpeed_mps).
constexpr double kFlowMinSpeed_mps = 0.3;

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(at);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (at - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double u = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + u * d)).norm();
}

// From p towards centre in 0.1 m steps until clear of every obstacle (at most to the centre).
Vec2 Clear(const Recording& rec, Vec2 p, const Vec2& centre, double half_thickness_m) {
  const double d = (centre - p).norm();
  for (int i = 0; i * 0.1 < d && ObstacleClearance(rec, p, half_thickness_m) < kRobotClearance_m; ++i)
    p += (centre - p).normalized() * std::min(0.1, (centre - p).norm());
  return p;
}

std::string Num(double v) {
  if (std::fabs(v) < 5e-5) v = 0.0;  // no "-0"
  return fmt::format("{:.4f}", v);
}

void BoundingBox(const Recording& rec, Vec2* lo, Vec2* hi) {
  *lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  *hi = -*lo;
  for (const Track& t : rec.tracks)
    for (const TrackSample& s : t.samples) *lo = lo->cwiseMin(s.pos_m), *hi = hi->cwiseMax(s.pos_m);
}

std::string WorldXml(const Recording& rec, const ImportOptions& o, const ImportedScene& scene) {
  Vec2 lo, hi;
  BoundingBox(rec, &lo, &hi);
  lo -= Vec2::Constant(o.floor_margin_m);
  hi += Vec2::Constant(o.floor_margin_m);
  const Vec2 c = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const double h = o.wall_height_m, t = o.wall_thickness_m;
  // MuJoCo's buffers: every person touches the floor and may touch others, listed as contacts
  // (nconmax) but excluded from the constraints (the human template's gap), so the constraint
  // rows (njmax) are the robot's, as in hrisim's own worlds; mjData holds njmax² numbers, so it
  // must not grow with the people.
  const int ncon = 300 + 2 * scene.people;
  std::string x = fmt::format(
      "<!-- Imported from the recorded scene '{0}' by hrisim import-recording (docs/recordings.md#import): the\n"
      "     recording's obstacle lines as walls {1} m high and {2} m thick centred on each line, its pillars as\n"
      "     cylinders; the floor covers the tracks' bounding box plus {3} m. Frame: the recording's metres. -->\n"
      "<mujoco model=\"recording_{0}\">\n"
      "  <compiler angle=\"radian\"/>\n"
      "  <option timestep=\"0.002\" integrator=\"implicit\"><flag multiccd=\"enable\"/></option>\n"
      "  <size njmax=\"{4}\" nconmax=\"{5}\" nstack=\"{6}\"/>\n"
      "  <visual><global offwidth=\"1280\" offheight=\"960\"/><quality shadowsize=\"0\"/></visual>\n"
      "  <asset>\n"
      "    <texture name=\"floor_tex\" type=\"2d\" builtin=\"checker\" rgb1=\"0.82 0.82 0.80\" rgb2=\"0.70 0.70 0.68\" "
      "width=\"64\" height=\"64\"/>\n"
      "    <material name=\"floor_mat\" texture=\"floor_tex\" texrepeat=\"1 1\" texuniform=\"true\"/>\n"
      "    <material name=\"wall_mat\" rgba=\"0.85 0.83 0.78 1\"/>\n"
      "  </asset>\n"
      "  <worldbody>\n",
      rec.name, Num(h), Num(t), Num(o.floor_margin_m), 600, ncon, 600000);
  x += fmt::format(
      "    <light name=\"sun\" directional=\"true\" castshadow=\"false\" pos=\"{} {} 10\" dir=\"0 0 -1\" "
      "diffuse=\"0.7 0.7 0.7\" ambient=\"0.3 0.3 0.3\"/>\n",
      Num(c.x()), Num(c.y()));
  x += fmt::format(
      "    <geom name=\"floor\" type=\"plane\" pos=\"{} {} 0\" size=\"{} {} 0.1\" material=\"floor_mat\" "
      "friction=\"1 0.005 0.0001\"/>\n",
      Num(c.x()), Num(c.y()), Num(half.x()), Num(half.y()));
  int wall = 0;
  for (const LineObstacle& l : rec.obstacles) {
    const Vec2 d = l.b_m - l.a_m;
    if (d.norm() < 1e-6) continue;
    const Vec2 m = 0.5 * (l.a_m + l.b_m);
    // Half a thickness longer at each end, so walls meeting at a corner close it.
    x += fmt::format(
        "    <geom name=\"wall_{:02d}\" type=\"box\" pos=\"{} {} {}\" euler=\"0 0 {}\" size=\"{} {} {}\" "
        "material=\"wall_mat\"/>\n",
        wall++, Num(m.x()), Num(m.y()), Num(h / 2), Num(std::atan2(d.y(), d.x())), Num(d.norm() / 2 + t / 2),
        Num(t / 2), Num(h / 2));
  }
  int pillar = 0;
  for (const CircleObstacle& p : rec.pillars)
    x += fmt::format(
        "    <geom name=\"pillar_{:02d}\" type=\"cylinder\" pos=\"{} {} {}\" size=\"{} {}\" material=\"wall_mat\"/>\n",
        pillar++, Num(p.centre_m.x()), Num(p.centre_m.y()), Num(h / 2), Num(p.radius_m), Num(h / 2));
  // hrisim's static map is the bounding box of the static geometry (planning/grid.h): in an open scene
  // four thin posts at the floor's corners make it cover the floor.
  int post = 0;
  for (const Vec2& corner : {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())})
    x += fmt::format(
        "    <geom name=\"corner_{}\" type=\"cylinder\" pos=\"{} {} {}\" size=\"0.05 {}\" material=\"wall_mat\"/>\n",
        post++, Num(corner.x()), Num(corner.y()), Num(h / 2), Num(h / 2));
  const Vec2 dir = scene.robot_goal_m - scene.robot_start_m;
  const double yaw = std::atan2(dir.y(), dir.x());
  x += "    <!-- locations: the robot's start and goal across the main flow -->\n";
  x += fmt::format(
      "    <site name=\"robot_start\" pos=\"{} {} 0\" euler=\"0 0 {}\" size=\"0.05\" group=\"3\" "
      "rgba=\"0.1 0.4 0.9 0.6\"/>\n",
      Num(scene.robot_start_m.x()), Num(scene.robot_start_m.y()), Num(yaw));
  x += fmt::format(
      "    <site name=\"robot_goal\" pos=\"{} {} 0\" euler=\"0 0 {}\" size=\"0.05\" group=\"3\" "
      "rgba=\"0.1 0.4 0.9 0.6\"/>\n",
      Num(scene.robot_goal_m.x()), Num(scene.robot_goal_m.y()), Num(yaw));
  x += "  </worldbody>\n</mujoco>\n";
  return x;
}

double Degrees(double rad) { return rad * 180.0 / kPi; }

// As Num writes it, so a script's step lengths are computed from the positions it reads.
Vec2 Rounded(const Vec2& p) { return (p * 1e4).array().round().matrix() / 1e4; }

// A script person: stands at its first position until its first sample, then walks the
// resampled waypoints, each step timed to its interval (a standing interval is a wait).
std::string ScriptBehaviour(const Track& t, double t0_s, double period_s) {
  std::vector<double> times;
  for (double s = t.start_s(); s < t.end_s() - 1e-9; s += period_s) times.push_back(s);
  times.push_back(t.end_s());
  std::string steps;
  Vec2 prev = Rounded(TrackAt(t, times.front()).pos_m);
  for (std::size_t k = 1; k < times.size(); ++k) {
    const Vec2 p = Rounded(TrackAt(t, times[k]).pos_m);
    const double dt = times[k] - times[k - 1];
    const double dist = (p - prev).norm();
    if (!steps.empty()) steps += ", ";
    if (dist < 1e-4)
      steps += fmt::format("{{wait_s: {}}}", Num(dt));
    else
      steps +=
          fmt::format("{{move_to: [{}, {}], speed_mps: {}}}", Num(p.x()), Num(p.y()), fmt::format("{:.9g}", dist / dt));
    if (dist >= 1e-4) prev = p;
  }
  return fmt::format("{{type: script, start_delay_s: {}, steps: [{}]}}", Num(t.start_s() - t0_s), steps);
}

// `full`: the recording the replay entries name (its group indices; `rec` is its window, whose
// groups SelectWindow renumbers).
std::string ScenarioYaml(const Recording& full, const Recording& rec, const ImportOptions& o,
                         const ImportedScene& scene) {
  const bool script = o.people == ImportedPeople::kScript;
  std::string y = fmt::format(
      "# Imported from the recorded scene '{}' (window [{}, {}] s of the recording, {} people) by hrisim\n"
      "# import-recording (docs/recordings.md#import). Trial time 0 is the window's start. People: {}.\n"
      "name: {}\n"
      "world: {}\n"
      "models_dir: {}\n"
      "seed: 1\n"
      "timing: {{timeout_s: {}, deadlock_window_s: 30}}\n"
      "agents:\n",
      rec.name, Num(scene.t0_s), Num(scene.t1_s), scene.people,
      script ? fmt::format("script waypoints every {} s from the recorded tracks; each stands at its first\n"
                           "# position until it appears and at its last after it leaves",
                           Num(o.resample_period_s))
             : "replayed tracks (behaviour replay)",
      scene.name, o.world_file, o.models_dir, Num(scene.t1_s - scene.t0_s + kImportTimeoutSlack_s));
  // The robot as in scenarios/crowd-crossing.yaml (ContextCost with keep-distance, E5's §3.4).
  y += "  - name: robot\n    kind: robot\n    model: b21\n    start: robot_start\n    goal: robot_goal\n";
  y += "    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5, max_turn_rate_radps: 1.0}\n";
  if (o.controller == "go_to_goal")
    y += "    controller: {type: go_to_goal}\n";
  else
    y += "    controller: {type: hanp, cost_model: context, cell_size_m: 0.15, replan_rate_hz: 10, "
         "velocity_mode: {type: keep_distance, min_distance_m: 1.3}}\n";
  for (const Track& t : rec.tracks) {
    TrackState first = TrackAt(t, t.start_s());
    first.pos_m = Rounded(first.pos_m);
    y += fmt::format("  - name: p{:03d}\n    kind: human\n    start: [{}, {}, {}]\n    radius_m: {}\n", t.id,
                     Num(first.pos_m.x()), Num(first.pos_m.y()), fmt::format("{:.1f}", Degrees(first.heading_rad)),
                     Num(o.human_radius_m));
    if (script)
      y += "    behaviour: " + ScriptBehaviour(t, scene.t0_s, o.resample_period_s) + "\n";
    else
      y += fmt::format("    behaviour: {{type: replay, recording: {}, track: {}, t0_s: {}{}}}\n", o.recording_path,
                       t.id, Num(scene.t0_s),
                       full.Find(t.id)->group >= 0 ? fmt::format(", group: {}", full.Find(t.id)->group) : "");
  }
  return y;
}

}  // namespace

double ObstacleClearance(const Recording& rec, const Vec2& p, double wall_half_thickness_m) {
  double c = std::numeric_limits<double>::infinity();
  for (const LineObstacle& l : rec.obstacles)
    c = std::min(c, DistanceToSegment(p, l.a_m, l.b_m) - wall_half_thickness_m);
  for (const CircleObstacle& o : rec.pillars) c = std::min(c, (p - o.centre_m).norm() - o.radius_m);
  return c;
}

void ChooseCrossing(const Recording& rec, Vec2* main_flow, Vec2* start_m, Vec2* goal_m) {
  double sxx = 0, sxy = 0, syy = 0;
  std::vector<double> xs, ys;
  for (const Track& t : rec.tracks)
    for (const TrackSample& s : t.samples) {
      xs.push_back(s.pos_m.x());
      ys.push_back(s.pos_m.y());
      const double v = s.vel_mps.norm();
      if (v < kFlowMinSpeed_mps) continue;
      const Vec2 u = s.vel_mps / v;
      sxx += u.x() * u.x(), sxy += u.x() * u.y(), syy += u.y() * u.y();
    }
  if (xs.empty()) throw ConfigError(fmt::format("recording '{}': no samples to place a robot among", rec.name));
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  *main_flow = Vec2(std::cos(theta), std::sin(theta));
  const Vec2 n(-main_flow->y(), main_flow->x());
  const Vec2 centre(Quantile(xs, 0.5), Quantile(ys, 0.5));
  std::vector<double> across;
  for (std::size_t i = 0; i < xs.size(); ++i) across.push_back((Vec2(xs[i], ys[i]) - centre).dot(n));
  *start_m = centre + n * Quantile(across, 0.1);
  *goal_m = centre + n * Quantile(across, 0.9);
}

ImportedScene ImportRecording(const Recording& recording, const ImportOptions& o) {
  if (!(o.resample_period_s > 0))
    throw ConfigError(fmt::format("resample period must be positive, got {}", o.resample_period_s));
  if (o.controller != "hanp" && o.controller != "go_to_goal")
    throw ConfigError(fmt::format("robot controller '{}': expected hanp or go_to_goal", o.controller));
  ImportedScene scene;
  scene.t0_s = o.t0_s.value_or(recording.start_s());
  scene.t1_s = o.t1_s.value_or(recording.end_s());
  const Recording rec = SelectWindow(recording, scene.t0_s, scene.t1_s);
  if (rec.tracks.empty())
    throw ConfigError(
        fmt::format("recording '{}': nobody is present in the window [{}, {}] s (the recording spans "
                    "[{}, {}] s)",
                    recording.name, scene.t0_s, scene.t1_s, recording.start_s(), recording.end_s()));
  scene.people = static_cast<int>(rec.tracks.size());
  scene.name = o.name;
  if (scene.name.empty())
    scene.name = o.t0_s || o.t1_s ? fmt::format("{}-{:.0f}-{:.0f}s", rec.name, scene.t0_s, scene.t1_s) : rec.name;
  if (!IsValidName(scene.name))
    throw ConfigError(fmt::format("scenario name '{}': expected 1 to 64 of A-Z a-z 0-9 _ -", scene.name));
  Vec2 start, goal;
  ChooseCrossing(rec, &scene.main_flow, &start, &goal);
  const Vec2 centre = 0.5 * (start + goal);
  const double half_t = o.wall_thickness_m / 2;
  scene.robot_start_m = o.robot_start_m.value_or(Clear(rec, start, centre, half_t));
  scene.robot_goal_m = o.robot_goal_m.value_or(Clear(rec, goal, centre, half_t));
  if ((scene.robot_goal_m - scene.robot_start_m).norm() < 1.0)
    throw ConfigError(fmt::format(
        "recording '{}': the robot's start ({}, {}) and goal ({}, {}) are less than 1 m apart; "
        "give --robot-start and --robot-goal",
        rec.name, scene.robot_start_m.x(), scene.robot_start_m.y(), scene.robot_goal_m.x(), scene.robot_goal_m.y()));
  scene.world_xml = WorldXml(rec, o, scene);
  scene.scenario_yaml = ScenarioYaml(recording, rec, o, scene);
  return scene;
}

}  // namespace hrisim
