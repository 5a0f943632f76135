// The `hrisim._core` extension (pybind11): EnvCore and a vector of them as Python classes, the
// batch runner, and hrisim's errors as Python exceptions. The Python side (src/python/hrisim/)
// adds the Gymnasium calling pattern, spaces and rewards from a callable (docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstring>
#include <iterator>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fmt/core.h>

#include "agents/components.h"
#include "agents/robot_controllers/registry.h"
#include "batch/runner.h"
#include "batch/trial_drawing.h"
#include "common/config_error.h"
#include "python/env_core.h"
#include "python/step_pool.h"
#include "render/renderer.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hrisim {
namespace {

template <typename T>
py::array_t<T> Array(std::size_t batch, std::vector<py::ssize_t> shape) {
  if (batch > 0) shape.insert(shape.begin(), static_cast<py::ssize_t>(batch));
  return py::array_t<T>(shape);
}

// One observation's arrays (or a batch's, with a leading dimension), and where environment k writes.
struct ObsArrays {
  ObsArrays(std::size_t batch, int max_others) : batch(batch) {
    const py::ssize_t m = max_others;
    t_s = Array<double>(batch, {1});
    pose = Array<double>(batch, {3});
    velocity = Array<double>(batch, {2});
    speed = Array<double>(batch, {1});
    goal = Array<double>(batch, {3});
    goal_index = Array<int64_t>(batch, {1});
    others_pose = Array<double>(batch, {m, 3});
    others_velocity = Array<double>(batch, {m, 2});
    others_radius = Array<double>(batch, {m});
    others_is_human = Array<uint8_t>(batch, {m});
    others_mask = Array<uint8_t>(batch, {m});
    for (std::size_t k = 0; k < std::max<std::size_t>(batch, 1); ++k) {
      views.push_back({t_s.mutable_data() + k, pose.mutable_data() + 3 * k, velocity.mutable_data() + 2 * k,
                       speed.mutable_data() + k, goal.mutable_data() + 3 * k, goal_index.mutable_data() + k,
                       others_pose.mutable_data() + 3 * m * k, others_velocity.mutable_data() + 2 * m * k,
                       others_radius.mutable_data() + m * k, others_is_human.mutable_data() + m * k,
                       others_mask.mutable_data() + m * k});
    }
    max_others_ = static_cast<std::size_t>(m);
  }

  // Environment k's observation copied into slot k of `to` (a VectorEnv's final observations).
  void CopyTo(std::size_t k, const ObsArrays& to) const {
    const ObservationView &a = views[k], &b = to.views[k];
    const std::size_t m = max_others_;
    std::memcpy(b.t_s, a.t_s, sizeof(double));
    std::memcpy(b.pose, a.pose, 3 * sizeof(double));
    std::memcpy(b.velocity_mps, a.velocity_mps, 2 * sizeof(double));
    std::memcpy(b.speed_mps, a.speed_mps, sizeof(double));
    std::memcpy(b.goal, a.goal, 3 * sizeof(double));
    std::memcpy(b.goal_index, a.goal_index, sizeof(int64_t));
    std::memcpy(b.others_pose, a.others_pose, 3 * m * sizeof(double));
    std::memcpy(b.others_velocity_mps, a.others_velocity_mps, 2 * m * sizeof(double));
    std::memcpy(b.others_radius_m, a.others_radius_m, m * sizeof(double));
    std::memcpy(b.others_is_human, a.others_is_human, m);
    std::memcpy(b.others_mask, a.others_mask, m);
  }

  py::dict Dict(const py::dict& maps) const {
    py::dict d;
    d["t_s"] = t_s;
    d["pose"] = pose;
    d["velocity_mps"] = velocity;
    d["speed_mps"] = speed;
    d["goal"] = goal;
    d["goal_index"] = goal_index;
    d["others_pose"] = others_pose;
    d["others_velocity_mps"] = others_velocity;
    d["others_radius_m"] = others_radius;
    d["others_is_human"] = others_is_human;
    d["others_mask"] = others_mask;
    for (auto kv : maps) d[kv.first] = kv.second;
    return d;
  }

  std::size_t batch;
  py::array_t<double> t_s, pose, velocity, speed, goal;
  py::array_t<int64_t> goal_index;
  py::array_t<double> others_pose, others_velocity, others_radius;
  py::array_t<uint8_t> others_is_human, others_mask;
  std::vector<ObservationView> views;
  std::size_t max_others_ = 0;
};

// The static map as read-only arrays (H, W), row iy = y cell, made once per reset.
py::dict MapArrays(const EnvCore& env) {
  py::dict d;
  const OccupancyGrid* g = env.map();
  if (!g) return d;
  for (const auto& [key, cells] : {std::pair{"map_occupied", &g->occupied}, std::pair{"map_obstacle", &g->obstacle}}) {
    py::array_t<uint8_t> a({g->height, g->width});
    std::memcpy(a.mutable_data(), cells->data(), cells->size());
    a.attr("flags").attr("writeable") = false;
    d[key] = a;
  }
  return d;
}

py::object MetricsDict(const std::vector<MetricValue>& metrics) {
  py::dict d;
  for (const MetricValue& m : metrics) {
    if (m.is_text)
      d[py::str(m.name)] = m.text;
    else
      d[py::str(m.name)] = m.value;
  }
  return d;
}

py::dict TermsDict(const RewardTerms& t) {
  py::dict d;
  d["progress_m"] = t.progress_m;
  d["collision_onsets"] = t.collision_onsets;
  d["min_gap_to_humans_m"] = t.min_gap_to_humans_m;
  d["reached_goal"] = t.reached_goal;
  d["timeout"] = t.timeout;
  d["dt_s"] = t.dt_s;
  return d;
}

// The end of an episode in info: trials.csv's outcome, message, seed and metric columns.
void AddEnd(const EnvCore& env, py::dict& info) {
  const TrialResult& r = env.result();
  info["outcome"] = std::string(TrialOutcomeName(r.outcome));
  info["message"] = r.message;
  info["seed"] = r.seed;
  info["metrics"] = MetricsDict(env.metrics());
}

// The reward's weights by name (docs/python.md#reward), for reading and listing them.
constexpr std::pair<const char*, double RewardConfig::*> kRewardWeights[] = {
    {"success_reward", &RewardConfig::success_reward},
    {"collision_penalty", &RewardConfig::collision_penalty},
    {"discomfort_dist_m", &RewardConfig::discomfort_dist_m},
    {"discomfort_penalty_factor", &RewardConfig::discomfort_penalty_factor},
    {"timeout_penalty", &RewardConfig::timeout_penalty},
    {"progress_reward_per_m", &RewardConfig::progress_reward_per_m},
};

py::dict RewardDict(const RewardConfig& c) {
  py::dict d;
  for (const auto& [name, member] : kRewardWeights) d[name] = c.*member;
  return d;
}

RewardConfig ParseReward(const py::dict& d) {
  RewardConfig c;
  for (auto kv : d) {
    const std::string key = py::str(kv.first);
    const auto* w = std::find_if(std::begin(kRewardWeights), std::end(kRewardWeights),
                                 [&](const auto& e) { return key == e.first; });
    if (w == std::end(kRewardWeights))
      throw py::value_error(fmt::format("reward: unknown weight '{}' (known: {})", key,
                                        py::str(", ").attr("join")(RewardDict(c)).cast<std::string>()));
    c.*(w->second) = kv.second.cast<double>();
  }
  return c;
}

// An action: (v_mps, omega_radps), or with path actions points (n, 2) or one point (2,).
struct Action {
  double v_mps = 0.0, omega_radps = 0.0;
  std::vector<Vec2> path;
};

Action ParseAction(const py::handle& a, bool path_actions) {
  const auto arr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!arr) throw py::value_error("action: expected numbers");
  Action out;
  if (!path_actions) {
    if (arr.size() != 2)
      throw py::value_error(fmt::format("action: expected [v_mps, omega_radps], got {} numbers", arr.size()));
    out.v_mps = arr.data()[0];
    out.omega_radps = arr.data()[1];
    return out;
  }
  if (arr.size() % 2 != 0 || (arr.ndim() == 2 && arr.shape(1) != 2) || arr.ndim() > 2)
    throw py::value_error("action: a path is an array of points (n, 2), or one point (2,)");
  for (py::ssize_t i = 0; i + 1 < arr.size(); i += 2) out.path.emplace_back(arr.data()[i], arr.data()[i + 1]);
  return out;
}

py::dict LimitsDict(const RobotLimits& l) {
  py::dict d;
  d["max_speed_mps"] = l.max_speed_mps;
  d["max_accel_mps2"] = l.max_accel_mps2;
  d["max_turn_rate_radps"] = l.max_turn_rate_radps;
  d["max_turn_accel_radps2"] = l.max_turn_accel_radps2;
  return d;
}

EnvOptions MakeOptions(const std::string& scenario, const std::string& variant, const std::string& agent,
                       const std::string& action, const std::vector<std::string>& sets, int max_others) {
  if (action != "velocity" && action != "path")
    throw py::value_error(fmt::format("action: 'velocity' or 'path', got '{}'", action));
  EnvOptions o;
  o.scenario_file = scenario;
  o.variant = variant;
  o.agent = agent;
  o.path_actions = action == "path";
  o.sets = sets;
  o.max_others = max_others;
  return o;
}

// What both the single and the vector environment tell about the scenario.
void Describe(const EnvCore& env, py::dict& d) {
  const Scenario& s = env.scenario();
  const LoadedScenario& l = env.loaded();
  const AgentConfig& a = s.agents[l.agent];
  d["scenario"] = s.name;
  d["variant"] = l.configuration->variant;
  d["agent"] = a.name;
  d["control_period_s"] = 1.0 / a.control_rate_hz;
  d["max_others"] = env.max_others();
  d["timeout_s"] = s.timing.timeout_s;
  std::vector<std::string> others;
  for (std::size_t j = 0; j < s.agents.size(); ++j)
    if (j != l.agent) others.push_back(s.agents[j].name);
  d["others"] = others;
  std::vector<std::vector<double>> goals;
  for (const Pose2& g : a.goals) goals.push_back({g.x_m, g.y_m, g.yaw_rad});
  d["goals"] = goals;
  d["limits"] = LimitsDict(env.limits());
  if (const OccupancyGrid* g = env.map()) {
    d["map_origin_m"] = std::vector<double>{g->origin_m.x(), g->origin_m.y()};
    d["map_cell_size_m"] = g->cell_size_m;
    d["map_shape"] = std::vector<int>{g->height, g->width};
  }
}

class PyEnv {
 public:
  PyEnv(const std::string& scenario, const std::string& variant, const std::string& agent, const std::string& action,
        const std::vector<std::string>& sets, int max_others, const py::dict& reward)
      : core_(LoadEnvScenario(MakeOptions(scenario, variant, agent, action, sets, max_others)), ParseReward(reward)) {}

  py::tuple Reset(std::optional<uint64_t> seed) {
    ObsArrays obs(0, core_.max_others());
    {
      py::gil_scoped_release release;
      core_.Reset(seed, obs.views[0]);
    }
    maps_ = MapArrays(core_);
    py::dict info;
    info["seed"] = core_.seed();
    if (core_.finished()) AddEnd(core_, info);
    return py::make_tuple(obs.Dict(maps_), info);
  }

  py::tuple Step(const py::handle& action) {
    const Action a = ParseAction(action, core_.loaded().path_actions);
    ObsArrays obs(0, core_.max_others());
    StepReport r;
    {
      py::gil_scoped_release release;
      r = core_.Step(a.v_mps, a.omega_radps, a.path, obs.views[0]);
    }
    py::dict info;
    info["reward_terms"] = TermsDict(r.terms);
    if (r.terminated || r.truncated) AddEnd(core_, info);
    return py::make_tuple(obs.Dict(maps_), r.reward, r.terminated, r.truncated, info);
  }

  py::array_t<uint8_t> Render(int width_px, int height_px, const std::string& camera) {
    if (!core_.started()) throw std::logic_error("call reset() before render()");
    CameraView view;
    if (!ParseCameraView(camera, &view))
      throw py::value_error(fmt::format("camera: 'top' or 'perspective', got '{}'", camera));
    if (!renderer_ || renderer_->width_px() != width_px || renderer_->height_px() != height_px) {
      renderer_.reset();
      // The agents' figures in their palette colours, as `hrisim render` (docs/renders.md).
      renderer_ = std::make_unique<Renderer>(core_.scenario().world->model(), width_px, height_px,
                                             TrialSceneLook(core_.scenario()));
    }
    const Image image = renderer_->Render(core_.data(), view);
    py::array_t<uint8_t> out({image.height_px, image.width_px, 3});
    std::memcpy(out.mutable_data(), image.rgb.data(), image.rgb.size());
    return out;
  }

  py::dict Spec() {
    py::dict d;
    Describe(core_, d);
    d["action"] = core_.loaded().path_actions ? "path" : "velocity";
    return d;
  }

  EnvCore& core() { return core_; }

 private:
  EnvCore core_;
  py::dict maps_;
  std::unique_ptr<Renderer> renderer_;
};

class PyVectorEnv {
 public:
  PyVectorEnv(int n, const std::string& scenario, const std::string& variant, const std::string& agent,
              const std::string& action, const std::vector<std::string>& sets, int max_others, const py::dict& reward,
              int threads) {
    if (n < 1) throw py::value_error(fmt::format("n: at least one environment, got {}", n));
    const auto loaded = LoadEnvScenario(MakeOptions(scenario, variant, agent, action, sets, max_others));
    const RewardConfig r = ParseReward(reward);
    for (int k = 0; k < n; ++k) {
      envs_.push_back(std::make_unique<EnvCore>(loaded, r));
      envs_.back()->set_episode_order(k, n);
    }
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    pool_ = std::make_unique<StepPool>(n, threads > 0 ? static_cast<std::size_t>(threads) : cores);
  }

  py::tuple Reset(std::optional<uint64_t> seed) {
    ObsArrays obs(envs_.size(), envs_[0]->max_others());
    {
      py::gil_scoped_release release;
      pool_->Run([&](std::size_t k) {
        envs_[k]->Reset(seed ? std::optional<uint64_t>(*seed + k) : std::nullopt, obs.views[k]);
      });
    }
    py::dict info;
    std::vector<uint64_t> seeds;
    for (const auto& e : envs_) seeds.push_back(e->seed());
    info["seed"] = py::array_t<uint64_t>(static_cast<py::ssize_t>(seeds.size()), seeds.data());
    return py::make_tuple(obs.Dict(Maps()), info);
  }

  py::tuple Step(const py::handle& actions) {
    const std::size_t n = envs_.size();
    const bool path = envs_[0]->loaded().path_actions;
    std::vector<Action> a;
    if (path) {
      const py::sequence seq = py::reinterpret_borrow<py::sequence>(actions);
      if (seq.size() != n) throw py::value_error(fmt::format("actions: expected {} paths, got {}", n, seq.size()));
      for (std::size_t k = 0; k < n; ++k) a.push_back(ParseAction(seq[k], true));
    } else {
      const auto arr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(actions);
      if (!arr || arr.size() != static_cast<py::ssize_t>(2 * n))
        throw py::value_error(fmt::format("actions: expected an array ({}, 2) of [v_mps, omega_radps]", n));
      for (std::size_t k = 0; k < n; ++k) a.push_back({arr.data()[2 * k], arr.data()[2 * k + 1], {}});
    }
    ObsArrays obs(n, envs_[0]->max_others()), final_obs(n, envs_[0]->max_others());
    py::array_t<double> rewards(static_cast<py::ssize_t>(n));
    py::array_t<bool> terminated(static_cast<py::ssize_t>(n)), truncated(static_cast<py::ssize_t>(n));
    double* reward = rewards.mutable_data();
    bool *term = terminated.mutable_data(), *trunc = truncated.mutable_data();
    std::vector<RewardTerms> terms(n);
    std::vector<py::dict> ends(n);
    std::vector<std::vector<MetricValue>> end_metrics(n);
    struct End {
      std::string outcome, message;
      uint64_t seed = 0;
    };
    std::vector<End> end(n);
    {
      py::gil_scoped_release release;
      pool_->Run([&](std::size_t k) {
        EnvCore& e = *envs_[k];
        const StepReport r = e.Step(a[k].v_mps, a[k].omega_radps, a[k].path, obs.views[k]);
        reward[k] = r.reward;
        term[k] = r.terminated;
        trunc[k] = r.truncated;
        terms[k] = r.terms;
        if (r.terminated || r.truncated) {  // auto-reset, the final observation kept aside
          obs.CopyTo(k, final_obs);
          end_metrics[k] = e.metrics();
          end[k] = {std::string(TrialOutcomeName(e.result().outcome)), e.result().message, e.result().seed};
          e.Reset(std::nullopt, obs.views[k]);
        }
      });
    }
    py::dict info;
    py::list final_info, final_observation;
    py::array_t<bool> has_final(static_cast<py::ssize_t>(n));
    const py::dict maps = Maps();
    for (std::size_t k = 0; k < n; ++k) {
      const bool done = term[k] || trunc[k];
      has_final.mutable_data()[k] = done;
      if (!done) {
        final_info.append(py::none());
        final_observation.append(py::none());
        continue;
      }
      py::dict fi;
      fi["outcome"] = end[k].outcome;
      fi["message"] = end[k].message;
      fi["seed"] = end[k].seed;
      fi["metrics"] = MetricsDict(end_metrics[k]);
      fi["reward_terms"] = TermsDict(terms[k]);
      final_info.append(fi);
      py::dict fo = final_obs.Dict(maps);
      py::dict one;
      for (auto kv : fo) {
        py::array arr = py::reinterpret_borrow<py::array>(kv.second);
        one[kv.first] =
            kv.first.cast<std::string>().rfind("map_", 0) == 0 ? arr : py::array(arr[py::int_(k)]).attr("copy")();
      }
      final_observation.append(one);
    }
    py::object np = py::module_::import("numpy");
    info["final_observation"] = np.attr("array")(final_observation, "dtype"_a = "object");
    info["_final_observation"] = has_final;
    info["final_info"] = np.attr("array")(final_info, "dtype"_a = "object");
    info["_final_info"] = has_final;
    py::dict terms_out;
    for (const char* key : {"progress_m", "min_gap_to_humans_m", "dt_s"}) {
      py::array_t<double> col(static_cast<py::ssize_t>(n));
      for (std::size_t k = 0; k < n; ++k)
        col.mutable_data()[k] = std::string(key) == "progress_m"            ? terms[k].progress_m
                                : std::string(key) == "min_gap_to_humans_m" ? terms[k].min_gap_to_humans_m
                                                                            : terms[k].dt_s;
      terms_out[key] = col;
    }
    py::array_t<int64_t> onsets(static_cast<py::ssize_t>(n));
    for (std::size_t k = 0; k < n; ++k) onsets.mutable_data()[k] = terms[k].collision_onsets;
    terms_out["collision_onsets"] = onsets;
    info["reward_terms"] = terms_out;
    return py::make_tuple(obs.Dict(maps), rewards, terminated, truncated, info);
  }

  py::dict Spec() {
    py::dict d;
    Describe(*envs_[0], d);
    d["action"] = envs_[0]->loaded().path_actions ? "path" : "velocity";
    d["num_envs"] = envs_.size();
    d["threads"] = pool_->threads();
    return d;
  }

  std::size_t size() const { return envs_.size(); }

 private:
  // The map is the same for every environment: one read-only copy, without a batch dimension.
  py::dict Maps() {
    if (maps_.size() == 0) maps_ = MapArrays(*envs_[0]);
    return maps_;
  }

  std::vector<std::unique_ptr<EnvCore>> envs_;
  std::unique_ptr<StepPool> pool_;
  py::dict maps_;
};

// `hrisim run` without its printing: the runner's report (the files are in `out`).
py::dict Run(const std::string& scenario, std::optional<int> trials, int jobs, const std::vector<std::string>& sets,
             const std::string& out, bool overwrite) {
  if (jobs < 1) throw ConfigError(fmt::format("jobs: must be >= 1, got {}", jobs));
  RunnerReport r;
  {
    py::gil_scoped_release release;
    const Sweep sweep = LoadSweep(scenario, {sets, trials, std::nullopt, false});
    RunnerOptions ro;
    ro.out_dir = out;
    ro.jobs = jobs;
    ro.overwrite = overwrite;
    ro.progress = false;
    r = RunSweep(sweep, ro);
  }
  py::dict d;
  d["total"] = r.total;
  d["ran"] = r.ran;
  d["errors"] = r.errors;
  d["wall_s"] = r.wall_s;
  d["trial_wall_s"] = r.trial_wall_s;
  d["sim_s"] = r.sim_s;
  return d;
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// For scripts/bench-python.py: the first `trials` repetitions of a configuration as RunTrial
// runs them (the runner's trial), on this thread; their summed wall and CPU seconds.
py::dict TimeTrials(const std::string& scenario, const std::string& variant, const std::vector<std::string>& sets,
                    int trials) {
  py::gil_scoped_release release;
  const Sweep sweep = LoadSweep(scenario, {sets, std::nullopt, std::nullopt, false});
  const SweepConfiguration& c = FindConfiguration(sweep, variant);
  double wall_s = 0.0, cpu_s = 0.0, sim_s = 0.0;
  long steps = 0;
  for (int k = 0; k < trials; ++k) {
    const uint64_t seed = TrialSeed(c.scenario.seed, c.variant, c.point_text, k);
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuSeconds();
    const TrialResult r = RunTrial(c.scenario, seed);
    cpu_s += ThreadCpuSeconds() - c0;
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    sim_s += r.sim_time_s;
    steps += r.steps;
  }
  py::gil_scoped_acquire acquire;
  py::dict d;
  d["wall_s"] = wall_s;
  d["cpu_s"] = cpu_s;
  d["sim_s"] = sim_s;
  d["physics_steps"] = steps;
  return d;
}

}  // namespace
}  // namespace hrisim

PYBIND11_MODULE(_core, m) {
  using namespace hrisim;
  m.doc() = "hrisim's simulation core (docs/python.md); use the hrisim package, not this module";
  RegisterBuiltIns();
  RobotControllers().Add(InProcessControllerEntry());
  // A scenario's error, its message naming file:line:col, as hrisim.ConfigError (a ValueError).
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);

  py::class_<PyEnv>(m, "Env")
      .def(py::init<const std::string&, const std::string&, const std::string&, const std::string&,
                    const std::vector<std::string>&, int, const py::dict&>(),
           "scenario"_a, "variant"_a, "agent"_a, "action"_a, "sets"_a, "max_others"_a, "reward"_a)
      .def("reset", &PyEnv::Reset, "seed"_a = py::none())
      .def("step", &PyEnv::Step, "action"_a)
      .def("render", &PyEnv::Render, "width_px"_a = 640, "height_px"_a = 480, "camera"_a = "top")
      .def("spec", &PyEnv::Spec)
      .def("set_reward", [](PyEnv& e, const py::dict& d) { e.core().set_reward(ParseReward(d)); })
      .def_property_readonly("seed", [](PyEnv& e) { return e.core().seed(); })
      .def_property_readonly("time_s", [](PyEnv& e) { return e.core().time_s(); });

  py::class_<PyVectorEnv>(m, "VectorEnv")
      .def(py::init<int, const std::string&, const std::string&, const std::string&, const std::string&,
                    const std::vector<std::string>&, int, const py::dict&, int>(),
           "n"_a, "scenario"_a, "variant"_a, "agent"_a, "action"_a, "sets"_a, "max_others"_a, "reward"_a, "threads"_a)
      .def("reset", &PyVectorEnv::Reset, "seed"_a = py::none())
      .def("step", &PyVectorEnv::Step, "actions"_a)
      .def("spec", &PyVectorEnv::Spec)
      .def("__len__", &PyVectorEnv::size);

  m.def("run", &Run, "scenario"_a, "trials"_a, "jobs"_a, "sets"_a, "out"_a, "overwrite"_a);
  m.def("time_trials", &TimeTrials, "scenario"_a, "variant"_a, "sets"_a, "trials"_a);
  m.def("default_reward", [] { return RewardDict(RewardConfig{}); });
}
