#include "analysis/human_validation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include <fmt/core.h>

#include "agents/human_behaviours/replay.h"
#include "common/config.h"
#include "common/io.h"
#include "recordings/import.h"
#include "sim/scenario.h"
#include "sim/trial.h"

namespace hrisim {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Exact text for a double in YAML (round-trips).
std::string Exact(double v) { return fmt::format("{:.17g}", v); }

// The behaviour map of a model walking from the recorded person's start to `goal` at `speed`.
// It starts with the recorded first velocity (walking: the first speed, towards the goal).
// Social force and power law walk with the person's replayed mates: in their recorded group,
// `group` (Moussaïd et al. 2010's forces, docs/crowds.md#groups; "" alone).
std::string ModelBehaviour(const std::string& model, Vec2 goal, double speed_mps, Vec2 v0_mps,
                           const std::string& group) {
  const std::string g = fmt::format("[{}, {}]", Exact(goal.x()), Exact(goal.y()));
  const std::string v = Exact(speed_mps);
  const std::string v0 = fmt::format("[{}, {}]", Exact(v0_mps.x()), Exact(v0_mps.y()));
  const std::string in_group = group.empty() ? "" : fmt::format(", group: \"{}\"", group);
  if (model == "walking")
    return fmt::format("{{type: walking, goal: {}, preferred_speed_mps: {}, initial_speed_mps: {}}}", g, v,
                       Exact(v0_mps.norm()));
  if (model == "social_force")  // the behaviour's default: Helbing, Farkas & Vicsek (2000)
    return fmt::format(
        "{{type: social_force, goal: {}, preferred_speed_mps: {}, speed_sd_mps: 0, initial_velocity_mps: {}, "
        "force_model: helbing2000{}}}",
        g, v, v0, in_group);
  if (model == "social_force_surface" || model == "social_force_centre")
    return fmt::format(
        "{{type: social_force, goal: {}, preferred_speed_mps: {}, speed_sd_mps: 0, initial_velocity_mps: {}, "
        "from_body_surface: {}{}}}",
        g, v, v0, model == "social_force_surface" ? "true" : "false", in_group);
  if (model == "orca")  // no groups
    return fmt::format("{{type: orca, goal: {}, preferred_speed_mps: {}, speed_sd_mps: 0, initial_velocity_mps: {}}}",
                       g, v, v0);
  if (model == "power_law")
    return fmt::format(
        "{{type: power_law, goal: {}, preferred_speed_mps: {}, speed_sd_mps: 0, initial_velocity_mps: {}{}}}", g, v, v0,
        in_group);
  throw ConfigError(fmt::format("unknown human model '{}'", model));
}

double Median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (!std::isnan(x)) s += x, ++n;
  return n ? s / n : kNaN;
}

// The recorded person's mean speed: path length over duration, as StraightLineBaseline walks.
double MeanSpeed(const Track& t) { return t.duration_s() > 0 ? PathLength(t) / t.duration_s() : 0.0; }

// `who`'s closest approach (simulated track `sim`, read linearly) at its recorded sample
// times to everyone else present then, as they were recorded (and replayed).
Proximity ProximityOf(const Track& sim, const Track& who, const std::vector<const Track*>& others) {
  Proximity p{who.id, kInf, kInf, kInf};
  for (const TrackSample& s : who.samples) {
    const Vec2 at = SimulatedPositionAt(sim, s.t_s);
    for (const Track* o : others) {
      const TrackState st = TrackAt(*o, s.t_s);
      if (!st.present) continue;
      const double d = (st.pos_m - at).norm();
      p.min_any_m = std::min(p.min_any_m, d);
      if (who.group >= 0 && o->group == who.group)
        p.min_group_mate_m = std::min(p.min_group_mate_m, d);
      else
        p.min_stranger_m = std::min(p.min_stranger_m, d);
    }
  }
  return p;
}

// The people present at some time of [t0, t1], but `self`.
std::vector<const Track*> PresentDuring(const Recording& rec, const Track& self) {
  std::vector<const Track*> out;
  for (const Track& t : rec.tracks)
    if (t.id != self.id && t.end_s() >= self.start_s() && t.start_s() <= self.end_s()) out.push_back(&t);
  return out;
}

// Those of `present` who replay around the subject in its trial.
std::vector<const Track*> Replayed(const std::vector<const Track*>& present, const Track& self, ReplayOthers who) {
  std::vector<const Track*> out;
  for (const Track* t : present) {
    const bool mate = self.group >= 0 && t->group == self.group;
    if (who == ReplayOthers::kEveryone || (who == ReplayOthers::kStrangers && !mate)) out.push_back(t);
  }
  return out;
}

// The scenario of one scored trial: the subject first, then everyone else present replaying
// their tracks, trial time 0 at the subject's first sample.
std::string TrialYaml(const Recording& rec, const std::string& recording_dir, const Track& self,
                      const std::string& model, const HumanValidationOptions& o) {
  const TrackState first = TrackAt(self, self.start_s());
  const Vec2 goal = self.samples.back().pos_m;
  std::string y = fmt::format(
      "name: score-{}-p{:03d}-{}\nworld: world.xml\nmodels_dir: {}\nseed: 1\n"
      "timing: {{physics_dt_s: {}, timeout_s: {}, deadlock_window_s: 1000000}}\nagents:\n",
      rec.name, self.id, model, o.models_dir, Exact(o.physics_dt_s), Exact(o.stuck_factor * self.duration_s()));
  y += fmt::format("  - name: subject\n    kind: human\n    start: [{}, {}, {}]\n    radius_m: {}\n    behaviour: {}\n",
                   Exact(first.pos_m.x()), Exact(first.pos_m.y()), Exact(first.heading_rad * 180.0 / M_PI),
                   Exact(kScoringRadius_m),
                   ModelBehaviour(model, goal, std::max(MeanSpeed(self), 0.05), self.samples.front().vel_mps,
                                  ReplayGroupName(recording_dir, self.group)));
  for (const Track* t : Replayed(PresentDuring(rec, self), self, o.replay_others)) {
    const TrackState s = TrackAt(*t, t->start_s());
    y += fmt::format(
        "  - name: p{:03d}\n    kind: human\n    start: [{}, {}, 0]\n    radius_m: {}\n"
        "    behaviour: {{type: replay, recording: {}, track: {}, t0_s: {}}}\n",
        t->id, Exact(s.pos_m.x()), Exact(s.pos_m.y()), Exact(kScoringRadius_m), recording_dir, t->id,
        Exact(self.start_s()));
  }
  return y;
}

// A model's start and goal must leave room for its body (scenario placement checks,
// docs/crowds.md#placement); a recorded person who starts or ends closer than that to the
// imported walls or pillars (the obstacle lines are the annotators' approximations) cannot be
// walked by a model and is left out of every model's and baseline's score alike.
bool RoomForABody(const Recording& rec, const Track& t) {
  // The import's walls are boxes half a thickness longer than their line at each end; the
  // clearance from the line's capsule is up to 0.021 m more than from the box's corner.
  constexpr double kCornerSlack_m = 0.025;
  const double half_wall_m = ImportOptions{}.wall_thickness_m / 2;
  for (const Vec2& p : {t.samples.front().pos_m, t.samples.back().pos_m})
    if (ObstacleClearance(rec, p, half_wall_m) < kScoringRadius_m + kCornerSlack_m) return false;
  return true;
}

PersonScore Score(const Track& sim, const Track& self, const std::vector<const Track*>& others,
                  const std::string& outcome, double stuck_factor) {
  PersonScore p;
  p.id = self.id;
  p.group = self.group;
  p.duration_s = self.duration_s();
  p.speed_mps = MeanSpeed(self);
  p.ade_m = AverageDisplacementError(sim, self);
  p.fde_m = FinalDisplacementError(sim, self);
  p.arrival_error_s = ArrivalTimeError(sim, self);
  p.path_ratio = PathLengthRatio(sim, self);
  p.proximity = ProximityOf(sim, self, others);
  // Arrival error is measured from the recorded end, the limit from the recorded start.
  p.stuck = std::isnan(p.arrival_error_s) || p.arrival_error_s > (stuck_factor - 1.0) * p.duration_s + 1e-9;
  p.outcome = outcome;
  return p;
}

// The subject's track from a trial's recorded trajectory (agent 0), in the recording's time.
Track SimulatedTrack(const TrialResult& r, const Track& self) {
  Track t;
  t.id = self.id;
  t.group = self.group;
  for (const TrajectorySample& s : r.trajectory)
    t.samples.push_back({s.t_s + self.start_s(), s.poses[0].position(), Vec2::Zero()});
  if (t.samples.empty()) t.samples.push_back({self.start_s(), self.samples.front().pos_m, Vec2::Zero()});
  return t;
}

}  // namespace

const std::vector<std::string>& HumanModelNames() {
  static const std::vector<std::string> names = {
      "walking", "social_force", "social_force_surface", "social_force_centre", "orca", "power_law"};
  return names;
}

const std::vector<std::string>& BaselineNames() {
  static const std::vector<std::string> names = {"constant_velocity", "straight_line"};
  return names;
}

bool IsBaseline(const std::string& model) {
  const auto& b = BaselineNames();
  return std::find(b.begin(), b.end(), model) != b.end();
}

SceneScores ScoreScene(const Recording& rec, const std::string& recording_dir, const HumanValidationOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  std::vector<std::string> models = o.models;
  if (models.empty()) {
    models = BaselineNames();
    for (const std::string& m : HumanModelNames()) models.push_back(m);
  }
  for (const std::string& m : models)
    if (!IsBaseline(m) && std::find(HumanModelNames().begin(), HumanModelNames().end(), m) == HumanModelNames().end())
      throw ConfigError(
          fmt::format("--models: unknown '{}'; expected constant_velocity, straight_line, walking, "
                      "social_force, social_force_surface, social_force_centre, orca or power_law",
                      m));
  SceneScores out;
  out.scene = rec.name;
  std::vector<const Track*> scored;
  for (const Track& t : rec.tracks) {
    if (t.duration_s() < o.min_track_s - 1e-9) continue;
    if (!RoomForABody(rec, t)) {
      ++out.left_out_at_obstacles;
      continue;
    }
    scored.push_back(&t);
  }
  out.people = static_cast<int>(scored.size());
  for (const Track* t : scored) {
    PersonScore p;
    p.id = t->id;
    p.group = t->group;
    p.duration_s = t->duration_s();
    p.speed_mps = MeanSpeed(*t);
    p.proximity = ProximityOf(*t, *t, PresentDuring(rec, *t));
    p.outcome = "recorded";
    out.recorded.push_back(p);
  }

  // The scene as a world, written once; each trial's scenario is text next to it.
  const fs::path dir = fs::path(o.work_dir) / rec.name;
  if (std::any_of(models.begin(), models.end(), [](const std::string& m) { return !IsBaseline(m); })) {
    ImportOptions io;
    io.models_dir = o.models_dir;
    io.recording_path = recording_dir;
    // No robot in these trials: its sites only have to exist (and be apart, as the import checks).
    io.robot_start_m = rec.tracks.front().samples.front().pos_m;
    io.robot_goal_m = *io.robot_start_m + Vec2(1.5, 0.0);
    MakeDirectories(dir.string());
    WriteFileAtomic((dir / "world.xml").string(), ImportRecording(rec, io).world_xml);
  }

  out.models.resize(models.size());
  for (std::size_t m = 0; m < models.size(); ++m) {
    out.models[m].model = models[m];
    out.models[m].people.resize(scored.size());
  }
  const std::size_t jobs_total = models.size() * scored.size();
  std::atomic<std::size_t> next{0};
  std::mutex parse_mutex;  // scenario parsing compiles MJCF: one at a time
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (std::size_t k = next++; k < jobs_total; k = next++) {
      const std::size_t m = k / scored.size(), i = k % scored.size();
      const Track& self = *scored[i];
      const std::vector<const Track*> others = PresentDuring(rec, self);
      try {
        if (models[m] == "constant_velocity") {
          out.models[m].people[i] = Score(ConstantVelocityBaseline(self), self, others, "baseline", o.stuck_factor);
          continue;
        }
        if (models[m] == "straight_line") {
          out.models[m].people[i] = Score(StraightLineBaseline(self), self, others, "baseline", o.stuck_factor);
          continue;
        }
        const std::string yaml = TrialYaml(rec, recording_dir, self, models[m], o);
        std::unique_ptr<Scenario> scenario;
        {
          std::lock_guard<std::mutex> lock(parse_mutex);
          const std::string file = (dir / fmt::format("p{:03d}-{}.yaml", self.id, models[m])).string();
          scenario = std::make_unique<Scenario>(ParseScenario(ParseYamlString(yaml, file), dir.string()));
        }
        TrialOptions to;
        to.record_trajectory = true;
        const TrialResult r = RunTrial(*scenario, 1, to);
        if (r.outcome == TrialOutcome::kError)
          throw std::runtime_error(fmt::format("{} p{:03d} {}: {}", rec.name, self.id, models[m], r.message));
        out.models[m].people[i] =
            Score(SimulatedTrack(r, self), self, others, std::string(TrialOutcomeName(r.outcome)), o.stuck_factor);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = jobs_total;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, o.jobs); ++j) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

namespace {

ModelSummary SummarizePeople(const SceneScores& scene, const std::string& model, const std::vector<PersonScore>& ps) {
  ModelSummary s;
  s.scene = scene.scene;
  s.model = model;
  s.people = static_cast<int>(ps.size());
  std::vector<double> ade, fde, arrival, arrival_abs, ratio;
  std::vector<Proximity> prox, recorded;
  int stuck = 0;
  for (const PersonScore& p : ps) {
    ade.push_back(p.ade_m);
    fde.push_back(p.fde_m);
    arrival.push_back(p.arrival_error_s);
    arrival_abs.push_back(std::fabs(p.arrival_error_s));
    ratio.push_back(p.path_ratio);
    prox.push_back(p.proximity);
    stuck += p.stuck;
  }
  for (const PersonScore& p : scene.recorded) recorded.push_back(p.proximity);
  s.ade_mean_m = Mean(ade);
  s.ade_median_m = Median(ade);
  s.fde_mean_m = Mean(fde);
  s.arrival_error_mean_s = Mean(arrival);
  s.arrival_error_abs_median_s = Median(arrival_abs);
  s.path_ratio_median = Median(ratio);
  s.min_distance_ks = KolmogorovSmirnov(MinDistances(prox), MinDistances(recorded));
  s.collision_share = CollisionShare(prox);
  s.collision_share_mates = CollisionShare(prox, kScoringRadius_m, Others::kGroupMates);
  s.collision_share_strangers = CollisionShare(prox, kScoringRadius_m, Others::kStrangers);
  s.stuck_share = ps.empty() ? kNaN : static_cast<double>(stuck) / ps.size();
  return s;
}

std::vector<ModelSummary> AllSummaries(const std::vector<SceneScores>& scenes) {
  std::vector<ModelSummary> out;
  for (const SceneScores& sc : scenes) {
    out.push_back(SummarizeRecorded(sc));
    for (const ModelScores& m : sc.models) out.push_back(Summarize(sc, m));
  }
  return out;
}

std::string F(double v, int digits = 3) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{:.{}f}", v, digits);
}

}  // namespace

ModelSummary Summarize(const SceneScores& scene, const ModelScores& model) {
  return SummarizePeople(scene, model.model, model.people);
}

ModelSummary SummarizeRecorded(const SceneScores& scene) {
  ModelSummary s = SummarizePeople(scene, "recorded", scene.recorded);
  s.ade_mean_m = s.ade_median_m = s.fde_mean_m = 0.0;
  s.arrival_error_mean_s = s.arrival_error_abs_median_s = 0.0;
  s.path_ratio_median = 1.0;
  s.stuck_share = 0.0;
  return s;
}

std::string ScoresCsv(const std::vector<SceneScores>& scenes) {
  std::string out =
      "scene,model,people,ade_mean_m,ade_median_m,fde_mean_m,arrival_error_mean_s,arrival_error_abs_median_s,"
      "path_ratio_median,min_distance_ks,collision_share,collision_share_mates,collision_share_strangers,stuck_share\n";
  for (const ModelSummary& s : AllSummaries(scenes))
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.scene, s.model, s.people, F(s.ade_mean_m, 4),
                       F(s.ade_median_m, 4), F(s.fde_mean_m, 4), F(s.arrival_error_mean_s, 4),
                       F(s.arrival_error_abs_median_s, 4), F(s.path_ratio_median, 4), F(s.min_distance_ks, 4),
                       F(s.collision_share, 4), F(s.collision_share_mates, 4), F(s.collision_share_strangers, 4),
                       F(s.stuck_share, 4));
  return out;
}

std::string ScoresMarkdown(const std::vector<SceneScores>& scenes) {
  std::string out =
      "| scene | model | people | ADE mean / median (m) | FDE mean (m) | arrival error mean, abs median (s) | "
      "path ratio median | min-distance KS | collision share (mates, strangers) | stuck share |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ModelSummary& s : AllSummaries(scenes))
    out += fmt::format("| {} | {} | {} | {} / {} | {} | {}, {} | {} | {} | {} ({}, {}) | {} |\n", s.scene, s.model,
                       s.people, F(s.ade_mean_m, 2), F(s.ade_median_m, 2), F(s.fde_mean_m, 2),
                       F(s.arrival_error_mean_s, 1), F(s.arrival_error_abs_median_s, 1), F(s.path_ratio_median, 2),
                       F(s.min_distance_ks, 2), F(s.collision_share, 3), F(s.collision_share_mates, 3),
                       F(s.collision_share_strangers, 3), F(s.stuck_share, 3));
  return out;
}

std::string PeopleCsv(const std::vector<SceneScores>& scenes) {
  std::string out =
      "scene,model,person,group,duration_s,speed_mps,ade_m,fde_m,arrival_error_s,path_ratio,min_any_m,"
      "min_group_mate_m,min_stranger_m,stuck,outcome\n";
  auto rows = [&](const std::string& scene, const std::string& model, const std::vector<PersonScore>& ps) {
    for (const PersonScore& p : ps)
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", scene, model, p.id, p.group,
                         F(p.duration_s, 2), F(p.speed_mps, 4), F(p.ade_m, 4), F(p.fde_m, 4), F(p.arrival_error_s, 3),
                         F(p.path_ratio, 4), F(p.proximity.min_any_m, 4), F(p.proximity.min_group_mate_m, 4),
                         F(p.proximity.min_stranger_m, 4), p.stuck ? 1 : 0, p.outcome);
  };
  for (const SceneScores& sc : scenes) {
    rows(sc.scene, "recorded", sc.recorded);
    for (const ModelScores& m : sc.models) rows(sc.scene, m.model, m.people);
  }
  return out;
}

}  // namespace hrisim
