// `controller: {type: plugin, library: path/to/libplanner.so, config: {...}}`: a planner in a
// shared library behind the C ABI of include/hrisim_planner.h (docs/external-planners.md), the
// one way to load outside code into the stock hrisim. Loaded with dlopen once per scenario
// configuration (its ABI version checked then); one planner instance per trial's robot, created
// at its first trial, reset at each, destroyed with the controller.
#include <dlfcn.h>

#include <cstring>
#include <filesystem>

#include <fmt/core.h>

#include "agents/robot_controllers/foreign_controller.h"
#include "common/io.h"
#include "hrisim_planner.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

struct PluginConfig {
  ForeignConfig foreign;
  std::string library;
};

const ParamTable<PluginConfig>& PluginParamTable() {
  using C = PluginConfig;
  static const ParamTable<C> table = [] {
    std::vector<Param<C>> p{
        ParamField("library", &C::library, "", "the plugin's shared library, relative to the scenario file (required)"),
        ParamComponent<C>("config", "{}", "any map, passed to the plugin's create as JSON text"),
    };
    for (const Param<ForeignConfig>& f : ForeignParams()) p.push_back(LiftForeignParam(f, &C::foreign));
    return ParamTable<C>(std::move(p));
  }();
  return table;
}

// The loaded library; dlclose when the last configuration's controllers are gone.
struct PluginLibrary {
  void* handle = nullptr;
  const hrisim_planner_api* api = nullptr;
  std::string path;
  std::string config_json;
  ~PluginLibrary() {
    if (handle) dlclose(handle);
  }
};

// A command's intent (ABI version 2, include/hrisim_planner.h) into `r`; counts and pointers are
// checked here, the points by CheckForeignReply as a process's.
void ReadIntent(const hrisim_command& c, int64_t step, const std::string& path, ForeignReply* r) {
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(fmt::format("plugin {} at step {}: intent: {}", path, step, what));
  };
  auto count = [&](int64_t n, const void* data, const char* what) {
    if (n < 0 || (n > 0 && !data)) fail(fmt::format("{} is {} with {} data", what, n, data ? "its" : "no"));
    if (static_cast<uint64_t>(n) > kMaxIntentPoints)
      fail(fmt::format("{} is {}; at most {}", what, n, kMaxIntentPoints));
    return static_cast<std::size_t>(n);
  };
  r->has_intent = true;
  const std::size_t np = count(c.num_intent_path_points, c.intent_path_xy, "num_intent_path_points");
  for (std::size_t k = 0; k < np; ++k)
    r->intent.path_m.emplace_back(c.intent_path_xy[2 * k], c.intent_path_xy[2 * k + 1]);
  const std::size_t tracks = count(c.num_intent_predictions, c.intent_prediction_lengths, "num_intent_predictions");
  if (tracks > 0 && !c.intent_predictions_xy) fail("intent_predictions_xy is NULL");
  std::size_t at = 0;
  for (std::size_t t = 0; t < tracks; ++t) {
    const std::size_t n = count(c.intent_prediction_lengths[t], c.intent_predictions_xy, "a prediction's length");
    if (at + n > kMaxIntentPoints) fail(fmt::format("more than {} prediction points", kMaxIntentPoints));
    std::vector<Vec2>& track = r->intent.predictions_m.emplace_back();
    for (std::size_t k = 0; k < n; ++k, ++at)
      track.emplace_back(c.intent_predictions_xy[2 * at], c.intent_predictions_xy[2 * at + 1]);
  }
  // A string without its NUL within reach is cut, not read past: at most twice the kept length.
  if (c.intent_text) r->intent.text.assign(c.intent_text, strnlen(c.intent_text, 2 * kMaxIntentTextBytes));
}

class PluginPlanner : public ForeignPlanner {
 public:
  explicit PluginPlanner(std::shared_ptr<const PluginLibrary> lib) : lib_(std::move(lib)) {}
  ~PluginPlanner() override {
    if (planner_) lib_->api->destroy(planner_);
  }

  void Begin(const ForeignTrial& t) override {
    if (!planner_) {
      error_[0] = '\0';
      planner_ = lib_->api->create(lib_->config_json.c_str(), error_, sizeof error_);
      if (!planner_) Throw("create");
    }
    goals_.clear();
    for (const Pose2& g : t.goals) goals_.push_back({g.x_m, g.y_m, g.yaw_rad});
    if (t.map) {
      map_ = {t.map->origin_m.x(), t.map->origin_m.y(),    t.map->cell_size_m,    t.map->width,
              t.map->height,       t.map->occupied.data(), t.map->obstacle.data()};
    }
    trial_ = {};
    trial_.scenario = t.scenario.c_str();
    trial_.robot = t.robot.c_str();
    trial_.seed = t.seed;
    trial_.start = {t.start.x_m, t.start.y_m, t.start.yaw_rad};
    trial_.goals = goals_.data();
    trial_.num_goals = static_cast<int32_t>(goals_.size());
    trial_.radius_m = t.radius_m;
    trial_.control_period_s = t.control_period_s;
    trial_.limits = {t.limits.max_speed_mps, t.limits.max_accel_mps2, t.limits.max_turn_rate_radps,
                     t.limits.max_turn_accel_radps2};
    trial_.map = t.map ? &map_ : nullptr;
    error_[0] = '\0';
    if (lib_->api->reset(planner_, &trial_, error_, sizeof error_) != 0) Throw("reset");
  }

  ForeignReply Step(const ForeignTrial& t, const ForeignState& s) override {
    others_.resize(s.others.size());
    for (std::size_t k = 0; k < s.others.size(); ++k) {
      const ForeignOther& o = s.others[k];
      others_[k] = {o.name.c_str(),     {o.position_m.x(), o.position_m.y(), o.yaw_rad},
                    o.velocity_mps.x(), o.velocity_mps.y(),
                    o.radius_m,         o.is_human ? 1 : 0};
    }
    const Pose2& g = t.goals[s.goal_index];
    const hrisim_state state{s.step,
                             s.t_s,
                             {s.pose.x_m, s.pose.y_m, s.pose.yaw_rad},
                             s.velocity_mps.x(),
                             s.velocity_mps.y(),
                             s.speed_mps,
                             static_cast<int32_t>(s.goal_index),
                             {g.x_m, g.y_m, g.yaw_rad},
                             others_.data(),
                             static_cast<int32_t>(others_.size())};
    hrisim_command c{};
    error_[0] = '\0';
    if (lib_->api->step(planner_, &state, &c, error_, sizeof error_) != 0) Throw(fmt::format("step {}", s.step));
    ForeignReply r;
    if (c.kind == HRISIM_COMMAND_VELOCITY) {
      r.v_mps = c.v_mps;
      r.omega_radps = c.omega_radps;
    } else if (c.kind == HRISIM_COMMAND_PATH) {
      if (c.num_path_points < 1 || !c.path_xy)
        throw std::runtime_error(
            fmt::format("plugin {} at step {}: a path command without points", lib_->path, s.step));
      r.has_path = true;
      for (int32_t k = 0; k < c.num_path_points; ++k) r.path_m.emplace_back(c.path_xy[2 * k], c.path_xy[2 * k + 1]);
    } else {
      throw std::runtime_error(
          fmt::format("plugin {} at step {}: unknown command kind {}", lib_->path, s.step, c.kind));
    }
    if (lib_->api->abi_version >= 2 && c.has_intent)
      ReadIntent(c, s.step, lib_->path, &r);  // a version-1 plugin has none
    return r;
  }

  void End(std::string_view /*outcome*/) override {}

 private:
  [[noreturn]] void Throw(const std::string& call) {
    error_[sizeof error_ - 1] = '\0';
    throw std::runtime_error(
        fmt::format("plugin {}: {} failed: {}", lib_->path, call, error_[0] ? error_ : "(no message)"));
  }

  std::shared_ptr<const PluginLibrary> lib_;
  hrisim_planner* planner_ = nullptr;
  hrisim_trial trial_{};
  hrisim_map map_{};
  std::vector<hrisim_pose> goals_;
  std::vector<hrisim_agent> others_;
  char error_[512] = {};
};

RobotControllerMaker PreparePlugin(const ConfigNode& params, const AgentContext& context) {
  PluginConfig c;
  PluginParamTable().Parse(params, &c);
  if (c.library.empty()) params.Fail("controller plugin needs 'library': the path of the plugin's shared library");
  fs::path path(c.library);
  std::error_code ec;
  if (path.is_relative() && params.file && fs::is_regular_file(*params.file, ec))
    path = fs::absolute(fs::path(*params.file), ec).parent_path() / path;
  auto lib = std::make_shared<PluginLibrary>();
  lib->path = path.lexically_normal().string();
  const ConfigNode where = params["library"];
  if (const std::string why = PathKindProblem(lib->path, PathKind::kRegularFile); !why.empty())
    where.Fail(!fs::exists(path, ec) ? fmt::format("plugin library {} not found", lib->path)
                                     : fmt::format("plugin library {}: {}", lib->path, why));
  lib->handle = dlopen(lib->path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib->handle) where.Fail(fmt::format("cannot load plugin {}: {}", lib->path, dlerror()));
  auto get = reinterpret_cast<hrisim_planner_get_api_fn>(dlsym(lib->handle, HRISIM_PLANNER_ENTRY));
  if (!get)
    where.Fail(fmt::format("plugin {} does not export {} (include/hrisim_planner.h)", lib->path, HRISIM_PLANNER_ENTRY));
  lib->api = get();
  if (!lib->api) where.Fail(fmt::format("plugin {}: {} returned NULL", lib->path, HRISIM_PLANNER_ENTRY));
  if (lib->api->abi_version < HRISIM_PLANNER_ABI_VERSION_MIN || lib->api->abi_version > HRISIM_PLANNER_ABI_VERSION)
    where.Fail(fmt::format("plugin {} was built for ABI version {}, hrisim loads versions {} to {}", lib->path,
                           lib->api->abi_version, HRISIM_PLANNER_ABI_VERSION_MIN, HRISIM_PLANNER_ABI_VERSION));
  if (!lib->api->create || !lib->api->reset || !lib->api->step || !lib->api->destroy)
    where.Fail(fmt::format("plugin {}: its API table lacks create, reset, step or destroy", lib->path));
  lib->config_json = ConfigJson(params);
  std::shared_ptr<const ForeignShared> shared = PrepareForeignShared(params, context, c.foreign, "plugin");
  return [shared, lib] { return std::make_unique<ForeignController>(shared, std::make_unique<PluginPlanner>(lib)); };
}

}  // namespace

Registry<RobotControllerFactory>::Entry PluginControllerEntry() {
  return {"plugin", "a planner in a shared library behind the C ABI of include/hrisim_planner.h (dlopen)",
          PluginParamTable().Describe(), PreparePlugin};
}

}  // namespace hrisim
