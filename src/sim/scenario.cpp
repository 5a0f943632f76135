#include "sim/scenario.h"

#include <filesystem>

#include <fmt/core.h>

#include "agents/registry.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

constexpr double kDegToRad = kPi / 180.0;

// A point: [x_m, y_m] or the name of a site in the world.
Vec2 ResolvePoint(const ConfigNode& n, const World& world) {
  if (n.IsScalar()) {
    const std::string site = n.AsString();
    if (!world.HasSite(site)) {
      std::string known;
      for (const auto& s : world.SiteNames()) known += (known.empty() ? "" : ", ") + s;
      n.Fail(fmt::format("no site '{}' in {}; sites: {}", site, world.config().world_file, known));
    }
    return world.SitePose(site).position();
  }
  const std::vector<double> v = n.AsDoubles();
  if (v.size() != 2) n.Fail(fmt::format("expected [x_m, y_m] or a site name, found a list of {}", v.size()));
  return {v[0], v[1]};
}

// A pose: a site name (with the site's yaw), [x_m, y_m] or [x_m, y_m, yaw_deg]. Sites are only
// known once the world is compiled, so the first pass reads coordinates and remembers names.
struct PoseSpec {
  Pose2 pose;
  std::string site;
};

PoseSpec ParsePoseSpec(const ConfigNode& n) {
  if (n.IsScalar()) return {{}, n.AsString()};
  const std::vector<double> v = n.AsDoubles();
  if (v.size() != 2 && v.size() != 3)
    n.Fail(fmt::format("expected [x_m, y_m], [x_m, y_m, yaw_deg] or a site name, found a list of {}", v.size()));
  return {{v[0], v[1], v.size() == 3 ? v[2] * kDegToRad : 0.0}, ""};
}

// Site names in the world file, read without compiling (agents are placed before compiling).
Pose2 SitePoseFromWorld(const World& world, const ConfigNode& at, const std::string& site) {
  if (!world.HasSite(site)) ResolvePoint(at, world);  // fails with the list of sites
  return world.SitePose(site);
}

TimingConfig ParseTiming(const ConfigNode& n) {
  n.CheckKeys({"physics_dt_s", "control_rate_hz", "timeout_s", "deadlock_window_s", "deadlock_progress_m",
               "stop_speed_mps", "record_period_s", "control_phase_jitter"});
  TimingConfig t;
  t.physics_dt_s = n.GetDouble("physics_dt_s", t.physics_dt_s);
  t.control_rate_hz = n.GetDouble("control_rate_hz", t.control_rate_hz);
  t.timeout_s = n.GetDouble("timeout_s", t.timeout_s);
  t.deadlock_window_s = n.GetDouble("deadlock_window_s", t.deadlock_window_s);
  t.deadlock_progress_m = n.GetDouble("deadlock_progress_m", t.deadlock_progress_m);
  t.stop_speed_mps = n.GetDouble("stop_speed_mps", t.stop_speed_mps);
  t.record_period_s = n.GetDouble("record_period_s", t.record_period_s);
  t.control_phase_jitter = n.GetBool("control_phase_jitter", t.control_phase_jitter);
  if (t.physics_dt_s <= 0 || t.physics_dt_s > 0.05) n["physics_dt_s"].Fail("physics_dt_s must be in (0, 0.05]");
  if (t.control_rate_hz <= 0 || t.control_rate_hz > 1.0 / t.physics_dt_s)
    n.Fail(fmt::format("control_rate_hz must be in (0, {}] (one control step per physics step at most)",
                       1.0 / t.physics_dt_s));
  if (t.timeout_s <= 0) n["timeout_s"].Fail("timeout_s must be positive");
  if (t.deadlock_window_s <= 0) n["deadlock_window_s"].Fail("deadlock_window_s must be positive");
  if (t.record_period_s <= 0) n["record_period_s"].Fail("record_period_s must be positive");
  return t;
}

AgentContext MakeContext(const Scenario& s, std::size_t i) {
  AgentContext c;
  c.world = s.world.get();
  c.index = static_cast<int>(i);
  c.start = s.world->config().agents[i].start;
  c.goals = s.agents[i].goals;
  c.control_rate_hz = s.agents[i].control_rate_hz;
  const World* world = s.world.get();
  c.resolve_point = [world](const ConfigNode& n) { return ResolvePoint(n, *world); };
  return c;
}

std::function<std::unique_ptr<Agent>()> PrepareAgent(const Scenario& s, std::size_t i) {
  const AgentConfig& ac = s.agents[i];
  const AgentHandle handle = s.world->agents()[i];
  AgentContext context = MakeContext(s, i);
  context.radius_m = handle.radius_m;
  const double period_s = 1.0 / ac.control_rate_hz;
  if (ac.kind == AgentKind::kRobot) {
    const RobotLimits limits = ac.node.Has("limits") ? ParseRobotLimits(ac.node["limits"]) : RobotLimits{};
    context.max_speed_mps = limits.max_speed_mps;
    context.max_accel_mps2 = limits.max_accel_mps2;
    RobotControllerMaker controller = PrepareRobotController(ac.node["controller"], context);
    return [handle, limits, period_s, controller]() -> std::unique_ptr<Agent> {
      return std::make_unique<RobotAgent>(handle, limits, period_s, controller());
    };
  }
  if (handle.kind != BodyKind::kKinematic)
    ac.node.Fail(fmt::format("human '{}' needs a kinematic (mocap) model such as 'human'", ac.name));
  HumanBehaviourMaker behaviour = PrepareHumanBehaviour(ac.node["behaviour"], context);
  return [handle, period_s, behaviour]() -> std::unique_ptr<Agent> {
    return std::make_unique<HumanAgent>(handle, period_s, behaviour());
  };
}

}  // namespace

Scenario ParseScenario(const ConfigNode& root, const std::string& base_dir) {
  root.CheckKeys({"name", "world", "models_dir", "seed", "timing", "agents", "items"});
  Scenario s;
  s.file = *root.file;
  s.name = root.GetString("name", fs::path(s.file).stem().string());
  const long long seed = root.Has("seed") ? root["seed"].AsInt() : 1;
  if (seed < 0) root["seed"].Fail("seed must be >= 0");
  s.seed = static_cast<uint64_t>(seed);
  if (root.Has("timing")) s.timing = ParseTiming(root["timing"]);

  WorldConfig wc;
  const ConfigNode world_node = root["world"];
  wc.world_file = (fs::path(base_dir) / world_node.AsString()).lexically_normal().string();
  if (!fs::exists(wc.world_file)) world_node.Fail(fmt::format("world file '{}' does not exist", wc.world_file));
  // models/worlds/x.xml → models/ holds the agents/ and items/ templates.
  wc.models_dir = root.Has("models_dir")
                      ? (fs::path(base_dir) / root["models_dir"].AsString()).lexically_normal().string()
                      : fs::path(wc.world_file).parent_path().parent_path().string();
  wc.timestep_s = s.timing.physics_dt_s;

  // First pass: placements. Starts given as site names are resolved against a world compiled
  // without agents, so that agents can be placed at sites before the full compile.
  const ConfigNode agents = root["agents"];
  if (!agents.IsSequence() || agents.size() == 0) agents.Fail("expected a non-empty list of agents");
  std::shared_ptr<const World> bare;
  auto bare_world = [&]() -> const World& {
    if (!bare) {
      WorldConfig empty = wc;
      empty.agents.clear();
      empty.items.clear();
      bare = World::Load(empty);
    }
    return *bare;
  };
  std::vector<ConfigNode> goal_nodes;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const ConfigNode a = agents.At(i);
    a.CheckKeys({"name", "kind", "model", "start", "goal", "goals", "controller", "behaviour", "limits",
                 "control_rate_hz", "radius_m", "blocks_physically"});
    AgentConfig ac;
    ac.name = a["name"].AsString();
    for (const AgentConfig& other : s.agents)
      if (other.name == ac.name) a["name"].Fail(fmt::format("duplicate agent name '{}'", ac.name));
    const std::string kind = a["kind"].AsString();
    if (kind == "robot") ac.kind = AgentKind::kRobot;
    else if (kind == "human") ac.kind = AgentKind::kHuman;
    else a["kind"].Fail(fmt::format("unknown kind '{}'; expected robot or human", kind));
    ac.control_rate_hz = a.GetDouble("control_rate_hz", s.timing.control_rate_hz);
    if (ac.control_rate_hz <= 0) a["control_rate_hz"].Fail("control_rate_hz must be positive");
    ac.node = a;

    AgentPlacement p;
    p.name = ac.name;
    p.model = a.GetString("model", ac.kind == AgentKind::kRobot ? "b21" : "human");
    const PoseSpec start = ParsePoseSpec(a["start"]);
    p.start = start.site.empty() ? start.pose : SitePoseFromWorld(bare_world(), a["start"], start.site);
    p.radius_m = a.GetDouble("radius_m", 0.25);
    if (p.radius_m <= 0) a["radius_m"].Fail("radius_m must be positive");
    p.blocks_physically = a.GetBool("blocks_physically", false);
    if (ac.kind == AgentKind::kRobot && !a.Has("controller")) a.Fail("a robot needs a 'controller' map with a 'type'");
    if (ac.kind == AgentKind::kHuman && !a.Has("behaviour")) a.Fail("a human needs a 'behaviour' map with a 'type'");
    wc.agents.push_back(p);
    s.agents.push_back(ac);
  }
  if (root.Has("items")) {
    const ConfigNode items = root["items"];
    if (!items.IsSequence()) items.Fail("expected a list of items");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const ConfigNode it = items.At(i);
      it.CheckKeys({"name", "kind", "at", "position", "yaw_deg"});
      ItemPlacement ip;
      ip.name = it["name"].AsString();
      ip.kind = it["kind"].AsString();
      ip.yaw_rad = it.GetDouble("yaw_deg", 0.0) * kDegToRad;
      if (it.Has("at")) {
        const std::string site = it["at"].AsString();
        const Pose2 pose = SitePoseFromWorld(bare_world(), it["at"], site);
        ip.position_m = pose.position();
        ip.z_m = bare_world().SiteHeight(site);
      } else {
        const std::vector<double> v = it["position"].AsDoubles();
        if (v.size() != 3) it["position"].Fail("expected [x_m, y_m, z_m]");
        ip.position_m = {v[0], v[1]};
        ip.z_m = v[2];
      }
      wc.items.push_back(ip);
    }
  }

  s.world = World::Load(wc);
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const ConfigNode& a = s.agents[i].node;
    if (a.Has("goal") && a.Has("goals")) a.Fail("give either 'goal' or 'goals', not both");
    if (a.Has("goal")) {
      const Vec2 g = ResolvePoint(a["goal"], *s.world);
      s.agents[i].goals.push_back({g.x(), g.y(), 0.0});
    }
    if (a.Has("goals")) {
      const ConfigNode gs = a["goals"];
      if (!gs.IsSequence()) gs.Fail("expected a list of points");
      for (std::size_t k = 0; k < gs.size(); ++k) {
        const Vec2 g = ResolvePoint(gs.At(k), *s.world);
        s.agents[i].goals.push_back({g.x(), g.y(), 0.0});
      }
    }
  }
  // Every controller/behaviour parameter error surfaces now, before anything runs.
  for (std::size_t i = 0; i < s.agents.size(); ++i) s.agents[i].make = PrepareAgent(s, i);
  return s;
}

Scenario LoadScenario(const std::string& path) {
  const ConfigNode root = LoadYamlFile(path);
  if (!root.IsMap()) root.Fail("expected a scenario map (world, agents, ...)");
  return ParseScenario(root, fs::path(path).parent_path().string());
}

std::vector<std::unique_ptr<Agent>> BuildAgents(const Scenario& s) {
  std::vector<std::unique_ptr<Agent>> out;
  for (const AgentConfig& a : s.agents) out.push_back(a.make());
  return out;
}

}  // namespace hrisim
