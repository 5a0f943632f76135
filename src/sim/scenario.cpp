#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_set>

#include <fmt/core.h>

#include "agents/crowd.h"
#include "agents/human_agent.h"
#include "agents/human_behaviours/registry.h"
#include "agents/robot_agent.h"
#include "agents/robot_controllers/registry.h"
#include "common/config_error.h"
#include "common/data_dir.h"
#include "planning/grid.h"
#include "sim/scenario_tree.h"
#include "sim/crowd_generator.h"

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
               "stop_speed_mps", "record_period_s", "control_phase_jitter", "sleeping_items", "integrator",
               "pair_distances", "cull_distant_people"});
  TimingConfig t;
  t.physics_dt_s = n.GetDouble("physics_dt_s", t.physics_dt_s);
  t.control_rate_hz = n.GetDouble("control_rate_hz", t.control_rate_hz);
  t.timeout_s = n.GetDouble("timeout_s", t.timeout_s);
  t.deadlock_window_s = n.GetDouble("deadlock_window_s", t.deadlock_window_s);
  t.deadlock_progress_m = n.GetDouble("deadlock_progress_m", t.deadlock_progress_m);
  t.stop_speed_mps = n.GetDouble("stop_speed_mps", t.stop_speed_mps);
  t.record_period_s = n.GetDouble("record_period_s", t.record_period_s);
  t.control_phase_jitter = n.GetBool("control_phase_jitter", t.control_phase_jitter);
  t.sleeping_items = n.GetBool("sleeping_items", t.sleeping_items);
  t.cull_distant_people = n.GetBool("cull_distant_people", t.cull_distant_people);
  if (n.Has("integrator")) {
    const std::string name = n["integrator"].AsString();
    const std::optional<Integrator> integrator = ParseIntegrator(name);
    if (!integrator)
      n["integrator"].Fail(fmt::format("unknown integrator '{}'; expected one of {}", name, IntegratorNames()));
    t.integrator = *integrator;
  }
  if (n.Has("pair_distances")) {
    const std::string mode = n["pair_distances"].AsString();
    if (mode == "auto")
      t.pair_distances = TimingConfig::PairDistances::kAuto;
    else if (mode == "all")
      t.pair_distances = TimingConfig::PairDistances::kAll;
    else if (mode == "robots")
      t.pair_distances = TimingConfig::PairDistances::kRobots;
    else
      n["pair_distances"].Fail(fmt::format("unknown pair_distances '{}'; expected one of auto, all, robots", mode));
  }
  if (t.physics_dt_s <= 0 || t.physics_dt_s > 0.05) n["physics_dt_s"].Fail("physics_dt_s must be in (0, 0.05]");
  if (t.control_rate_hz <= 0 || t.control_rate_hz > 1.0 / t.physics_dt_s)
    n.Fail(fmt::format("control_rate_hz must be in (0, {}] (one control step per physics step at most)",
                       1.0 / t.physics_dt_s));
  if (t.timeout_s <= 0) n["timeout_s"].Fail("timeout_s must be positive");
  if (t.deadlock_window_s <= 0) n["deadlock_window_s"].Fail("deadlock_window_s must be positive");
  if (t.record_period_s <= 0) n["record_period_s"].Fail("record_period_s must be positive");
  return t;
}

// `periodic: {axis: x|y, from_m: A, to_m: B}`: the crowd's periodic band (docs/crowds.md#periodic-corridor).
PeriodicBand ParsePeriodic(const ConfigNode& n) {
  if (!n.IsMap()) n.Fail("expected a map {axis: x|y, from_m: A, to_m: B}");
  n.CheckKeys({"axis", "from_m", "to_m"});
  PeriodicBand b;
  const std::string axis = n["axis"].AsString();
  if (axis != "x" && axis != "y") n["axis"].Fail(fmt::format("unknown axis '{}'; expected x or y", axis));
  b.axis = axis == "x" ? 0 : 1;
  b.from_m = n["from_m"].AsDouble();
  b.to_m = n["to_m"].AsDouble();
  if (!std::isfinite(b.from_m)) n["from_m"].Fail("from_m must be a finite number");
  if (!std::isfinite(b.to_m) || b.to_m <= b.from_m) n["to_m"].Fail("to_m must be a finite number above from_m");
  return b;
}

AgentContext MakeContext(const Scenario& s, std::size_t i, SharedObjects* prepared) {
  AgentContext c;
  c.periodic = s.periodic;
  c.world = s.world.get();
  c.index = static_cast<int>(i);
  c.start = s.world->config().agents[i].start;
  c.goals = s.agents[i].goals;
  c.control_rate_hz = s.agents[i].control_rate_hz;
  c.prepared = prepared;
  const World* world = s.world.get();
  c.resolve_point = [world](const ConfigNode& n) { return ResolvePoint(n, *world); };
  return c;
}

// The person's behaviour, with `crowd_model:` applied: a crowd model's `type` replaced by the
// scenario's (the other keys, and their places, as written).
ConfigNode CrowdBehaviour(const ConfigNode& behaviour, const std::string& model) {
  if (model.empty()) return behaviour;
  const bool is_map = behaviour.IsMap();
  if (!is_map && !behaviour.IsScalar()) return behaviour;  // the factory says what it expected
  const std::string type = is_map ? behaviour.GetString("type", "") : behaviour.AsString();
  if (type == model ||
      std::find(kCrowdModelBehaviours.begin(), kCrowdModelBehaviours.end(), type) == kCrowdModelBehaviours.end())
    return behaviour;
  YAML::Node switched(model);
  if (is_map) {
    switched = YAML::Node(YAML::NodeType::Map);
    for (const auto& kv : behaviour.node)
      switched.force_insert(kv.first, kv.first.Scalar() == "type" ? YAML::Node(model) : kv.second);
  }
  return {switched, behaviour.file, behaviour.path, behaviour.origins};
}

// Sets s->agents[i].make (and .prescribed for a person).
void PrepareAgent(std::size_t i, SharedObjects* prepared, Scenario* scenario) {
  const Scenario& s = *scenario;
  AgentConfig& ac = scenario->agents[i];
  const AgentHandle handle = s.world->agents()[i];
  AgentContext context = MakeContext(s, i, prepared);
  context.radius_m = handle.radius_m;
  const double period_s = 1.0 / ac.control_rate_hz;
  if (ac.kind == AgentKind::kRobot) {
    const RobotLimits limits = ac.node.Has("limits") ? ParseRobotLimits(ac.node["limits"]) : RobotLimits{};
    context.max_speed_mps = limits.max_speed_mps;
    context.max_accel_mps2 = limits.max_accel_mps2;
    context.max_turn_rate_radps = limits.max_turn_rate_radps;
    context.max_turn_accel_radps2 = limits.max_turn_accel_radps2;
    RobotControllerMaker controller = PrepareRobotController(ac.node["controller"], context);
    ac.make = [handle, limits, period_s, controller]() -> std::unique_ptr<Agent> {
      return std::make_unique<RobotAgent>(handle, limits, period_s, controller());
    };
    return;
  }
  if (handle.kind != BodyKind::kKinematic)
    ac.node.Fail(fmt::format("human '{}' needs a kinematic (mocap) model such as 'human'", ac.name));
  // Every point a behaviour walks to must leave room for the body (docs/crowds.md#placement),
  // unless the behaviour's positions are prescribed (HumanBehaviour::prescribed): the points are
  // noted while the factory resolves them and checked once it says which.
  auto points = std::make_shared<std::vector<std::pair<ConfigNode, Vec2>>>();
  context.resolve_point = [resolve = context.resolve_point, points](const ConfigNode& n) {
    const Vec2 p = resolve(n);
    points->emplace_back(n, p);
    return p;
  };
  HumanBehaviourMaker behaviour;
  try {
    behaviour = PrepareHumanBehaviour(CrowdBehaviour(ac.node["behaviour"], s.crowd_model), context);
  } catch (const ConfigError& e) {
    if (s.crowd_model.empty()) throw;
    throw ConfigError(fmt::format("{} (crowd_model: {} switched person '{}' to it)", e.what(), s.crowd_model, ac.name));
  }
  ac.prescribed = behaviour()->prescribed();
  if (!ac.prescribed) {
    const std::vector<StaticGeomFootprint> footprints = StaticFootprints(s.world->model());
    for (const auto& [node, p] : *points) {
      const double clearance = StaticClearance(footprints, p);
      if (clearance < handle.radius_m)
        node.Fail(
            fmt::format("the point ({:.2f}, {:.2f}) of person '{}' is {:.3f} m from static geometry of {}; its body "
                        "needs {:.2f} m (its radius)",
                        p.x(), p.y(), ac.name, clearance, s.world->config().world_file, handle.radius_m));
    }
  }
  ac.make = [handle, period_s, behaviour]() -> std::unique_ptr<Agent> {
    return std::make_unique<HumanAgent>(handle, period_s, behaviour());
  };
}

// Cells of 10 cm, each blocked where its centre is within (radius − half the cell diagonal) of
// static geometry. Any position the robot's centre can really take (clearance ≥ radius) lies
// in a cell whose centre has clearance ≥ that inflation, and a continuous path crosses cells
// that are 8-neighbours; so a goal cell outside the start's 8-connected component cannot be
// reached by any controller (docs/architecture.md#trial-outcomes, no_path). Free border cells
// are connected through the open floor beyond the map.
constexpr double kReachCell_m = 0.1;

OccupancyGrid ReachabilityGrid(const World& world, double radius_m) {
  GridConfig cfg;
  cfg.cell_size_m = kReachCell_m;
  cfg.inflation_m = std::max(0.0, radius_m - 0.5 * std::sqrt(2.0) * kReachCell_m);
  return RasterizeStatic(world.model(), cfg);
}

// The reference paths' grid is bounded: 4,000,000 cells of 10 cm (200 m × 200 m, 4 MB per
// layer, a shortest path over it in about a second). A start or goal so far off the map that
// the grid would be larger is refused at parse time (docs/scenario-format.md, `agents`: `start`) rather
// than searched for a minute in gigabytes.
constexpr double kMaxPathGridCells = 4e6;

// The reference paths' grids, shared by the agents that get the same one: a crowd's people have
// one radius and points on the map, so one raster serves them all (rasterizing per person was
// most of a large crowd's loading time).
struct PathGridCache {
  // The static geometry's raster extent per inflation radius; nullopt without static geometry.
  std::map<double, std::optional<Bounds2>> static_extent;
  std::map<std::tuple<double, double, double, double, double>, std::shared_ptr<const OccupancyGrid>> grids;
};

// The reference paths' grid: the reachability grid's cells and inflation, over the static
// geometry and every point of the paths with 1 m around them (the floor beyond the walls).
// `refuse` is called (and throws) with the reason when that grid would exceed kMaxPathGridCells.
std::shared_ptr<const OccupancyGrid> PathGrid(const World& world, double radius_m, const std::vector<Vec2>& points,
                                              const std::function<void(const std::string&)>& refuse,
                                              PathGridCache* cache) {
  GridConfig cfg;
  cfg.cell_size_m = kReachCell_m;
  cfg.inflation_m = std::max(0.0, radius_m - 0.5 * std::sqrt(2.0) * kReachCell_m);
  auto [extent, fresh] = cache->static_extent.try_emplace(cfg.inflation_m);
  if (fresh) {
    try {
      const OccupancyGrid g = RasterizeStatic(world.model(), cfg);
      extent->second = Bounds2{g.origin_m, g.origin_m + Vec2(g.width, g.height) * g.cell_size_m};
    } catch (const std::invalid_argument&) {
      // no static geometry: open floor
    }
  }
  Bounds2 b{points.front(), points.front()};
  if (extent->second) {
    b.min_m = b.min_m.cwiseMin(extent->second->min_m);
    b.max_m = b.max_m.cwiseMax(extent->second->max_m);
  }
  for (const Vec2& p : points) b.min_m = b.min_m.cwiseMin(p), b.max_m = b.max_m.cwiseMax(p);
  b.min_m -= Vec2(1.0, 1.0);
  b.max_m += Vec2(1.0, 1.0);
  const Vec2 extent_m = b.max_m - b.min_m;
  if (extent_m.x() / kReachCell_m * (extent_m.y() / kReachCell_m) > kMaxPathGridCells)
    refuse(
        fmt::format("its start and goals span {:.0f} m x {:.0f} m with the world's static geometry; they must fit "
                    "in {:.0f} cells of {} m (e.g. {:.0f} m x {:.0f} m): a point that far off the map is refused",
                    extent_m.x(), extent_m.y(), kMaxPathGridCells, kReachCell_m,
                    std::sqrt(kMaxPathGridCells) * kReachCell_m, std::sqrt(kMaxPathGridCells) * kReachCell_m));
  auto& grid = cache->grids[{cfg.inflation_m, b.min_m.x(), b.min_m.y(), b.max_m.x(), b.max_m.y()}];
  if (!grid) {
    cfg.bounds = b;
    try {
      grid = std::make_shared<const OccupancyGrid>(RasterizeStatic(world.model(), cfg));
    } catch (const std::invalid_argument&) {
      grid = std::make_shared<const OccupancyGrid>(MakeEmptyGrid(b.min_m, b.max_m, kReachCell_m));
    }
  }
  return grid;
}

// The cells reachable from `start` (which may itself be in the inflated zone: a robot parked
// close to a wall); empty when the start is off the map (then nothing is proven).
std::vector<uint8_t> ReachableCells(const OccupancyGrid& g, Vec2 start) {
  std::vector<uint8_t> seen;
  Cell s;
  if (!WorldToCell(g, start, &s)) return seen;
  seen.assign(g.num_cells(), 0);
  std::deque<Cell> queue{s};
  seen[g.Index(s)] = 1;
  bool border_done = false;
  auto on_border = [&](Cell c) { return c.x == 0 || c.y == 0 || c.x == g.width - 1 || c.y == g.height - 1; };
  auto visit = [&](Cell c) {
    if (!g.Contains(c) || seen[g.Index(c)] || g.occupied[g.Index(c)]) return;
    seen[g.Index(c)] = 1;
    queue.push_back(c);
  };
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) visit({c.x + dx, c.y + dy});
    if (on_border(c) && !border_done) {
      border_done = true;
      for (int x = 0; x < g.width; ++x) visit({x, 0}), visit({x, g.height - 1});
      for (int y = 0; y < g.height; ++y) visit({0, y}), visit({g.width - 1, y});
    }
  }
  return seen;
}

// `counterfactual: true` (remove every robot) or `counterfactual: {remove: [names]}`: the same
// configuration without those agents, parsed from the same nodes (errors keep their
// file:line:col), its world composed without their bodies.
void ParseCounterfactual(const ConfigNode& root, const std::string& base_dir, WorldCache* cache, Scenario* s) {
  const ConfigNode n = root["counterfactual"];
  std::vector<std::string> remove;
  if (n.IsScalar()) {
    if (!n.AsBool()) return;
    for (const AgentConfig& a : s->agents)
      if (a.kind == AgentKind::kRobot) remove.push_back(a.name);
    if (remove.empty())
      n.Fail("counterfactual: true removes every robot, and there is none; name the agents: {remove: [names]}");
  } else {
    if (!n.IsMap()) n.Fail("expected true, false or {remove: [agent names], enabled: true|false}");
    n.CheckKeys({"remove", "enabled"});
    const ConfigNode names = n["remove"];
    if (!names.IsSequence() || names.size() == 0) names.Fail("expected a non-empty list of agent names");
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string name = names.At(k).AsString();
      bool known = false;
      std::string all;
      for (const AgentConfig& a : s->agents) {
        known = known || a.name == name;
        all += (all.empty() ? "" : ", ") + a.name;
      }
      if (!known) names.At(k).Fail(fmt::format("no agent '{}' to remove; agents: {}", Printable(name), all));
      if (std::find(remove.begin(), remove.end(), name) != remove.end())
        names.At(k).Fail(fmt::format("agent '{}' is named twice", name));
      remove.push_back(name);
    }
  }
  if (remove.size() == s->agents.size()) n.Fail("counterfactual: removing every agent leaves nobody to measure");
  // `enabled: false` names who the counterfactual removes without running it (--counterfactual
  // switches it on).
  if (n.IsMap() && !n.GetBool("enabled", true)) return;
  YAML::Node without(YAML::NodeType::Map);
  for (const auto& kv : root.node) {
    const std::string key = kv.first.as<std::string>();
    if (key == "counterfactual") continue;
    if (key != "agents") {
      without.force_insert(kv.first, kv.second);
      continue;
    }
    YAML::Node agents(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < kv.second.size(); ++i)
      if (std::find(remove.begin(), remove.end(), s->agents[i].name) == remove.end()) agents.push_back(kv.second[i]);
    without.force_insert(kv.first, agents);
  }
  s->counterfactual_removed = remove;
  s->counterfactual = std::make_shared<const Scenario>(
      ParseScenario(ConfigNode{without, root.file, root.path, root.origins}, base_dir, cache));
}

// `world:` beside the scenario (or in hrisim's data), `models_dir:`, and the timing the world
// is compiled with; the agents and items come later.
WorldConfig ParseWorldFiles(const ConfigNode& root, const std::string& base_dir, const TimingConfig& timing) {
  WorldConfig wc;
  const ConfigNode world_node = root["world"];
  wc.world_file = (fs::path(base_dir) / world_node.AsString()).lexically_normal().string();
  // Non-throwing filesystem calls on every path from input: a name too long for the system is
  // bad input (exit 2), not an exception from std::filesystem.
  std::error_code ec;
  // `world: models/worlds/lab.xml` in a scenario outside the tree names hrisim's own worlds
  // (docs/scenario-format.md#world): a relative path found nowhere beside the file is looked
  // up in hrisim's data, the install prefix's share/hrisim (common/data_dir.h).
  if (!fs::exists(wc.world_file, ec) && !ec && fs::path(world_node.AsString()).is_relative()) {
    try {
      const std::string in_data = (fs::path(DataDir()) / world_node.AsString()).lexically_normal().string();
      if (fs::exists(in_data, ec) && !ec) wc.world_file = in_data;
    } catch (const ConfigError&) {
      // no data folder either: the error below names the path beside the scenario
    }
  }
  if (!fs::exists(wc.world_file, ec))
    world_node.Fail(fmt::format("world file '{}' {}", wc.world_file, ec ? ec.message() : "does not exist"));
  // models/worlds/x.xml → models/ holds the agents/ and items/ templates.
  wc.models_dir = root.Has("models_dir")
                      ? (fs::path(base_dir) / root["models_dir"].AsString()).lexically_normal().string()
                      : fs::path(wc.world_file).parent_path().parent_path().string();
  wc.timestep_s = timing.physics_dt_s;
  wc.integrator = timing.integrator;
  return wc;
}

// Starts and items given as site names are resolved against the world compiled without agents
// and items, so that they can be placed at sites before the full compile. Compiled on first use.
struct BareWorld {
  const WorldConfig* config;
  WorldCache* cache;
  std::shared_ptr<const World> world;
};

const World& LoadBareWorld(BareWorld* bare) {
  if (!bare->world) {
    WorldConfig empty = *bare->config;
    empty.agents.clear();
    empty.items.clear();
    bare->world = World::Load(empty, bare->cache);
  }
  return *bare->world;
}

// One agent of the first pass: its configuration and its placement in the world.
// `names` holds the names parsed so far (a set: crowds run to thousands of agents).
void ParseAgent(const ConfigNode& a, const TimingConfig& timing, BareWorld* bare,
                std::unordered_set<std::string>* names, Scenario* s, WorldConfig* wc) {
  a.CheckKeys({"name", "kind", "model", "start", "goal", "goals", "controller", "behaviour", "limits",
               "control_rate_hz", "radius_m", "blocks_physically"});
  AgentConfig ac;
  ac.name = a["name"].AsName("agent name");
  if (!names->insert(ac.name).second) a["name"].Fail(fmt::format("duplicate agent name '{}'", ac.name));
  const std::string kind = a["kind"].AsString();
  if (kind == "robot")
    ac.kind = AgentKind::kRobot;
  else if (kind == "human")
    ac.kind = AgentKind::kHuman;
  else
    a["kind"].Fail(fmt::format("unknown kind '{}'; expected robot or human", kind));
  ac.control_rate_hz = a.GetDouble("control_rate_hz", timing.control_rate_hz);
  if (ac.control_rate_hz <= 0) a["control_rate_hz"].Fail("control_rate_hz must be positive");
  ac.node = a;

  AgentPlacement p;
  p.name = ac.name;
  p.model = a.Has("model") ? a["model"].AsName("agent model") : ac.kind == AgentKind::kRobot ? "b21" : "human";
  const PoseSpec start = ParsePoseSpec(a["start"]);
  p.start = start.site.empty() ? start.pose : SitePoseFromWorld(LoadBareWorld(bare), a["start"], start.site);
  p.radius_m = a.GetDouble("radius_m", 0.25);
  if (p.radius_m <= 0) a["radius_m"].Fail("radius_m must be positive");
  p.blocks_physically = a.GetBool("blocks_physically", false);
  if (ac.kind == AgentKind::kRobot && !a.Has("controller")) a.Fail("a robot needs a 'controller' map with a 'type'");
  if (ac.kind == AgentKind::kHuman && !a.Has("behaviour")) a.Fail("a human needs a 'behaviour' map with a 'type'");
  wc->agents.push_back(p);
  s->agents.push_back(ac);
}

ItemPlacement ParseItem(const ConfigNode& it, const WorldConfig& wc, BareWorld* bare) {
  it.CheckKeys({"name", "kind", "at", "position", "yaw_deg"});
  ItemPlacement ip;
  ip.name = it["name"].AsName("item name");
  for (const ItemPlacement& other : wc.items)
    if (other.name == ip.name) it["name"].Fail(fmt::format("duplicate item name '{}'", ip.name));
  for (const AgentPlacement& other : wc.agents)
    if (other.name == ip.name) it["name"].Fail(fmt::format("item name '{}' is also an agent's name", ip.name));
  ip.kind = it["kind"].AsName("item kind");
  ip.yaw_rad = it.GetDouble("yaw_deg", 0.0) * kDegToRad;
  if (it.Has("at")) {
    const std::string site = it["at"].AsString();
    const Pose2 pose = SitePoseFromWorld(LoadBareWorld(bare), it["at"], site);
    ip.position_m = pose.position();
    ip.z_m = LoadBareWorld(bare).SiteHeight(site);
  } else {
    const std::vector<double> v = it["position"].AsDoubles();
    if (v.size() != 3) it["position"].Fail("expected [x_m, y_m, z_m]");
    ip.position_m = {v[0], v[1]};
    ip.z_m = v[2];
  }
  return ip;
}

// Goals as points or site names of the compiled world.
void ResolveGoals(Scenario* s) {
  for (AgentConfig& ac : s->agents) {
    const ConfigNode& a = ac.node;
    if (a.Has("goal") && a.Has("goals")) a.Fail("give either 'goal' or 'goals', not both");
    if (a.Has("goal")) {
      const Vec2 g = ResolvePoint(a["goal"], *s->world);
      ac.goals.push_back({g.x(), g.y(), 0.0});
    }
    if (a.Has("goals")) {
      const ConfigNode gs = a["goals"];
      if (!gs.IsSequence()) gs.Fail("expected a list of points");
      for (std::size_t k = 0; k < gs.size(); ++k) {
        const Vec2 g = ResolvePoint(gs.At(k), *s->world);
        ac.goals.push_back({g.x(), g.y(), 0.0});
      }
    }
  }
}

// Goals the static map proves unreachable: the trial's outcome, not a wait for the timeout.
// A robot's start inside static geometry is an error.
void FindUnreachableGoals(const WorldConfig& wc, Scenario* s) {
  std::map<double, OccupancyGrid> grids;  // by robot radius
  for (std::size_t i = 0; i < s->agents.size(); ++i) {
    AgentConfig& ac = s->agents[i];
    if (ac.kind != AgentKind::kRobot) continue;
    const double radius_m = s->world->agents()[i].radius_m;
    auto it = grids.find(radius_m);
    if (it == grids.end()) {
      try {
        it = grids.emplace(radius_m, ReachabilityGrid(*s->world, radius_m)).first;
      } catch (const std::invalid_argument&) {
        continue;  // no static geometry at all: nothing can enclose a goal
      }
    }
    const OccupancyGrid& g = it->second;
    const Vec2 start = wc.agents[i].start.position();
    Cell sc;
    if (WorldToCell(g, start, &sc) && g.obstacle[g.Index(sc)])
      ac.node["start"].Fail(fmt::format("the start ({:.2f}, {:.2f}) of robot '{}' is inside static geometry of {}",
                                        start.x(), start.y(), ac.name, wc.world_file));
    if (ac.goals.empty()) continue;
    const std::vector<uint8_t> reachable = ReachableCells(g, start);
    if (reachable.empty()) continue;
    for (std::size_t k = 0; k < ac.goals.size() && ac.unreachable.empty(); ++k) {
      Cell gc;
      const Vec2 goal = ac.goals[k].position();
      if (!WorldToCell(g, goal, &gc) || g.occupied[g.Index(gc)] || reachable[g.Index(gc)]) continue;
      const ConfigNode& gn = ac.node.Has("goal") ? ac.node["goal"] : ac.node["goals"].At(k);
      const std::string label = gn.IsScalar() ? fmt::format(" '{}'", gn.AsString()) : "";
      ac.unreachable = fmt::format(
          "robot '{}' cannot reach goal {}{} ({:.2f}, {:.2f}): static geometry encloses it or its start ({:.2f}, "
          "{:.2f})",
          ac.name, k, label, goal.x(), goal.y(), start.x(), start.y());
    }
  }
}

// A person's start must leave room for its body: clear of static geometry by its radius and of
// every other person's start by both radii (docs/crowds.md#placement). Robots' starts are
// checked by FindUnreachableGoals; people with prescribed positions are not
// (HumanBehaviour::prescribed).
void CheckPersonStarts(const WorldConfig& wc, Scenario* s) {
  const std::vector<StaticGeomFootprint> footprints = StaticFootprints(s->world->model());
  for (std::size_t i = 0; i < s->agents.size(); ++i) {
    const AgentConfig& ac = s->agents[i];
    if (ac.kind != AgentKind::kHuman || ac.prescribed) continue;
    const double radius_m = s->world->agents()[i].radius_m;
    const Vec2 start = wc.agents[i].start.position();
    const double clearance = StaticClearance(footprints, start);
    if (clearance < radius_m)
      ac.node["start"].Fail(fmt::format(
          "the start ({:.2f}, {:.2f}) of person '{}' is {:.3f} m from static geometry of {}; its body needs {:.2f} m "
          "(its radius)",
          start.x(), start.y(), ac.name, clearance, wc.world_file, radius_m));
    for (std::size_t j = 0; j < i; ++j) {
      if (s->agents[j].kind != AgentKind::kHuman || s->agents[j].prescribed) continue;
      const Vec2 other = wc.agents[j].start.position();
      const double contact_m = radius_m + s->world->agents()[j].radius_m;
      if ((start - other).norm() < contact_m)
        ac.node["start"].Fail(fmt::format(
            "the start ({:.2f}, {:.2f}) of person '{}' overlaps person '{}' at ({:.2f}, {:.2f}): centres {:.3f} m "
            "apart, the bodies need {:.2f} m",
            start.x(), start.y(), ac.name, s->agents[j].name, other.x(), other.y(), (start - other).norm(), contact_m));
    }
  }
}

// Each agent's shortest path through its goals (or its behaviour's destination) in the static map.
void ComputeReferencePaths(const WorldConfig& wc, Scenario* s) {
  PathGridCache cache;
  for (std::size_t i = 0; i < s->agents.size(); ++i) {
    AgentConfig& ac = s->agents[i];
    std::vector<Vec2> goals;
    for (const Pose2& g : ac.goals) goals.push_back(g.position());
    if (goals.empty())
      if (const auto d = ac.make()->Status().destination) goals.push_back(*d);
    if (goals.empty()) continue;
    const Pose2 start = wc.agents[i].start;
    std::vector<Vec2> points = goals;
    points.push_back(start.position());
    const auto refuse = [&](const std::string& why) {
      (ac.node.Has("start") ? ac.node["start"] : ac.node)
          .Fail(fmt::format("{} '{}' starts at ({:.2f}, {:.2f}): {}", ac.kind == AgentKind::kRobot ? "robot" : "person",
                            ac.name, start.x_m, start.y_m, why));
    };
    std::shared_ptr<const OccupancyGrid> grid =
        PathGrid(*s->world, s->world->agents()[i].radius_m, points, refuse, &cache);
    ac.reference = ShortestPath(*grid, start, goals);
    if (ac.kind == AgentKind::kRobot && !ac.goals.empty()) ac.path_grid = std::move(grid);
  }
}

}  // namespace

bool Scenario::Removed(const std::string& agent) const {
  return std::find(counterfactual_removed.begin(), counterfactual_removed.end(), agent) != counterfactual_removed.end();
}

Scenario ParseScenario(const ConfigNode& given, const std::string& base_dir, WorldCache* cache) {
  given.CheckKeys({"name", "world", "models_dir", "seed", "timing", "agents", "crowds", "items", "counterfactual",
                   "crowd_model", "periodic"});
  Scenario s;
  s.file = *given.file;
  // The name is the results directory's (results/<name>) and every trials.csv row's: held to
  // the name rules, or `name: ../../x` writes outside results/ (docs/scenario-format.md#names).
  if (given.Has("name")) {
    s.name = given["name"].AsName("scenario name");
  } else {
    s.name = fs::path(s.file).stem().string();
    if (!IsValidName(s.name))
      given.Fail(NameRuleMessage("scenario name", s.name) + "; it is the file's stem: set `name:`");
  }
  s.seed = given.Has("seed") ? given["seed"].AsUint64() : 1;
  // A crowd's people are agents from here on (sim/crowd_generator.h).
  const ConfigNode root = ExpandCrowds(given, s.seed);
  if (root.Has("timing")) s.timing = ParseTiming(root["timing"]);
  if (root.Has("crowd_model")) {
    s.crowd_model = root["crowd_model"].AsString();
    if (std::find(kCrowdModelBehaviours.begin(), kCrowdModelBehaviours.end(), s.crowd_model) ==
        kCrowdModelBehaviours.end())
      root["crowd_model"].Fail(
          fmt::format("unknown crowd model '{}'; expected social_force, orca or power_law", s.crowd_model));
  }
  if (root.Has("periodic")) s.periodic = ParsePeriodic(root["periodic"]);
  WorldConfig wc = ParseWorldFiles(root, base_dir, s.timing);

  // First pass: placements (sites from the bare world), then the full compile.
  const ConfigNode agents = root["agents"];
  if (!agents.IsSequence() || agents.size() == 0) agents.Fail("expected a non-empty list of agents");
  BareWorld bare{&wc, cache, nullptr};
  std::unordered_set<std::string> agent_names;
  for (std::size_t i = 0; i < agents.size(); ++i) ParseAgent(agents.At(i), s.timing, &bare, &agent_names, &s, &wc);
  if (root.Has("items")) {
    const ConfigNode items = root["items"];
    if (!items.IsSequence()) items.Fail("expected a list of items");
    for (std::size_t i = 0; i < items.size(); ++i) wc.items.push_back(ParseItem(items.At(i), wc, &bare));
  }
  s.world = World::Load(wc, cache);
  if (s.timing.integrator == Integrator::kImplicitFast)
    if (const std::string why = ImplicitFastUnsupported(s.world->model()); !why.empty())
      root["timing"]["integrator"].Fail(fmt::format("implicitfast cannot integrate this world: {}; use implicit", why));

  ResolveGoals(&s);
  FindUnreachableGoals(wc, &s);
  // Every controller/behaviour parameter error surfaces now, before anything runs.
  SharedObjects prepared;  // read-only data the factories of this configuration share
  for (std::size_t i = 0; i < s.agents.size(); ++i) PrepareAgent(i, &prepared, &s);
  CheckPersonStarts(wc, &s);
  ComputeReferencePaths(wc, &s);
  if (root.Has("counterfactual")) ParseCounterfactual(root, base_dir, cache, &s);
  return s;
}

Scenario LoadScenario(const std::string& path) {
  const ConfigNode root = LoadScenarioTree(path);
  if (!root.IsMap()) root.Fail("expected a scenario map (world, agents, ...)");
  return ParseScenario(root, fs::path(path).parent_path().string());
}

std::vector<std::unique_ptr<Agent>> BuildAgents(const Scenario& s, SharedObjects* trial_objects) {
  std::vector<std::unique_ptr<Agent>> out;
  for (const AgentConfig& a : s.agents) out.push_back(a.make());
  // The trial's shared objects (its crowd), joined in the world's order; the agents keep what
  // they joined alive.
  SharedObjects fresh;
  SharedObjects& trial = trial_objects ? *trial_objects : fresh;
  for (auto& a : out) a->Join(trial);
  return out;
}

}  // namespace hrisim
