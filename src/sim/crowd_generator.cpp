#include "sim/crowd_generator.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/core.h>

#include "common/rng.h"
#include "common/types.h"

namespace hrisim {

namespace {

struct Area {
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
};

// [[x_min, y_min], [x_max, y_max]]
bool IsArea(const ConfigNode& n) { return n.IsSequence() && n.size() == 2 && n.At(0).IsSequence(); }

Area ParseArea(const ConfigNode& n) {
  if (!IsArea(n)) n.Fail("expected an area [[x_min_m, y_min_m], [x_max_m, y_max_m]]");
  const std::vector<double> a = n.At(0).AsDoubles(), b = n.At(1).AsDoubles();
  if (a.size() != 2 || b.size() != 2) n.Fail("expected an area [[x_min_m, y_min_m], [x_max_m, y_max_m]]");
  if (b[0] < a[0] || b[1] < a[1]) n.Fail("the area's second corner must not be below or left of the first");
  return {{a[0], a[1]}, {b[0], b[1]}};
}

Vec2 Draw(const Area& a, Rng& rng) {
  return {a.hi.x() > a.lo.x() ? rng.Uniform(a.lo.x(), a.hi.x()) : a.lo.x(),
          a.hi.y() > a.lo.y() ? rng.Uniform(a.lo.y(), a.hi.y()) : a.lo.y()};
}

YAML::Node Point(Vec2 p) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.SetStyle(YAML::EmitterStyle::Flow);
  n.push_back(fmt::format("{}", p.x()));
  n.push_back(fmt::format("{}", p.y()));
  return n;
}

// Starts at least spacing_m apart, drawn one by one and redrawn when too close to one drawn
// before (random sequential adsorption), found through a hash of spacing-sized cells. Fills up
// to about half the densest packing; beyond that it gives up with the numbers.
std::vector<Vec2> DrawStarts(const ConfigNode& crowd, const Area& area, int count, double spacing_m, Rng& rng) {
  std::vector<Vec2> out;
  out.reserve(count);
  std::unordered_multimap<int64_t, int> cells;
  auto key = [&](int64_t cx, int64_t cy) { return cx * 73856093LL ^ cy * 19349663LL; };
  auto cell = [&](double v, double lo) { return static_cast<int64_t>(std::floor((v - lo) / spacing_m)); };
  const int64_t max_draws = 200LL * count + 1000;
  for (int64_t draws = 0; static_cast<int>(out.size()) < count; ++draws) {
    if (draws >= max_draws) {
      const Vec2 size = area.hi - area.lo;
      crowd.Fail(
          fmt::format("cannot place {} people {} m apart in a {} × {} m area (placed {} in {} draws); "
                      "enlarge the area, lower the count or the spacing_m",
                      count, spacing_m, size.x(), size.y(), out.size(), draws));
    }
    const Vec2 p = Draw(area, rng);
    const int64_t cx = cell(p.x(), area.lo.x()), cy = cell(p.y(), area.lo.y());
    bool free = true;
    for (int64_t dy = -1; dy <= 1 && free; ++dy)
      for (int64_t dx = -1; dx <= 1 && free; ++dx) {
        auto [b, e] = cells.equal_range(key(cx + dx, cy + dy));
        for (auto it = b; it != e && free; ++it) free = (out[it->second] - p).norm() >= spacing_m;
      }
    if (!free) continue;
    cells.emplace(key(cx, cy), static_cast<int>(out.size()));
    out.push_back(p);
  }
  return out;
}

}  // namespace

ConfigNode ExpandCrowds(const ConfigNode& root, uint64_t scenario_seed) {
  if (!root.IsMap() || !root.Has("crowds")) return root;
  const ConfigNode crowds = root["crowds"];
  if (!crowds.IsSequence() || crowds.size() == 0) crowds.Fail("expected a non-empty list of crowds");
  // One yaml-cpp memory for the whole result: the first node taken over from the document
  // merges the document's nodes into the new map's memory, and every node made through it
  // (operator[], push_back into it) joins that memory at no cost. A person built as a free
  // node and given the crowd's behaviour values would copy the whole document's node set into
  // its own, per person: 2,000 people took 20 s.
  YAML::Node expanded(YAML::NodeType::Map);
  for (const auto& kv : root.node) {
    const std::string key = kv.first.as<std::string>();
    if (key != "crowds" && key != "agents") expanded.force_insert(kv.first, kv.second);
  }
  YAML::Node agents = expanded["agents"];
  agents = YAML::Node(YAML::NodeType::Sequence);
  if (root.Has("agents")) {
    const ConfigNode given = root["agents"];
    if (!given.IsSequence()) given.Fail("expected a list of agents");
    for (std::size_t i = 0; i < given.size(); ++i) agents.push_back(given.node[i]);
  }
  for (std::size_t c = 0; c < crowds.size(); ++c) {
    const ConfigNode crowd = crowds.At(c);
    crowd.CheckKeys({"name", "count", "area", "goals", "spacing_m", "seed", "behaviour", "model", "radius_m"});
    const std::string name = crowd["name"].AsName("crowd name");
    const int count = crowd["count"].AsInt();
    if (count < 1 || count > 100000) crowd["count"].Fail("count must be 1 to 100000");
    const Area area = ParseArea(crowd["area"]);
    const ConfigNode goals = crowd["goals"];
    if (!goals.IsSequence() || goals.size() == 0)
      goals.Fail("expected a list of goals, each an area [[x_min_m, y_min_m], [x_max_m, y_max_m]], a point or a site");
    std::vector<Area> goal_areas(goals.size());
    std::vector<bool> is_area(goals.size());
    for (std::size_t k = 0; k < goals.size(); ++k)
      if ((is_area[k] = IsArea(goals.At(k)))) goal_areas[k] = ParseArea(goals.At(k));
    const ConfigNode behaviour = crowd["behaviour"];
    if (!behaviour.IsMap()) behaviour.Fail("expected a behaviour map with a 'type'");
    for (const char* key : {"goal", "goals"})
      if (behaviour.Has(key))
        behaviour[key].Fail(fmt::format("a crowd's goals are its own 'goals' (areas or points), not the behaviour's"));
    const double radius_m = crowd.GetDouble("radius_m", 0.25);
    if (radius_m <= 0) crowd["radius_m"].Fail("radius_m must be positive");
    // Bodies apart by default: a person's diameter and 0.1 m.
    const double spacing_m = crowd.GetDouble("spacing_m", 2 * radius_m + 0.1);
    if (spacing_m < 2 * radius_m) crowd["spacing_m"].Fail("spacing_m must be at least twice radius_m");
    const uint64_t seed = crowd.Has("seed") ? crowd["seed"].AsUint64() : scenario_seed;
    Rng rng(MixSeed(seed, Fnv1a64(name)));
    const std::vector<Vec2> starts = DrawStarts(crowd, area, count, spacing_m, rng);
    for (int i = 0; i < count; ++i) {
      agents.push_back(YAML::Node(YAML::NodeType::Map));
      YAML::Node person = agents[agents.size() - 1];
      person["name"] = fmt::format("{}_{}", name, i);
      person["kind"] = "human";
      if (crowd.Has("model")) person["model"] = crowd["model"].node;
      if (crowd.Has("radius_m")) person["radius_m"] = crowd["radius_m"].node;
      person["behaviour"] = YAML::Node(YAML::NodeType::Map);
      YAML::Node b = person["behaviour"];
      for (const auto& kv : behaviour.node) b.force_insert(kv.first, kv.second);
      b["goals"] = YAML::Node(YAML::NodeType::Sequence);
      YAML::Node legs = b["goals"];
      Vec2 first = starts[i];
      for (std::size_t k = 0; k < goals.size(); ++k) {
        if (!is_area[k]) {
          legs.push_back(goals.At(k).node);
          continue;
        }
        const Vec2 g = Draw(goal_areas[k], rng);
        if (k == 0) first = g;
        legs.push_back(Point(g));
      }
      // Facing the first goal when it was drawn; otherwise along +x.
      const Vec2 d = first - starts[i];
      const double yaw_deg = d.norm() > 1e-9 ? std::atan2(d.y(), d.x()) * 180.0 / kPi : 0.0;
      YAML::Node start = Point(starts[i]);
      start.push_back(fmt::format("{}", yaw_deg));
      person["start"] = start;
    }
  }
  return {expanded, root.file, root.path};
}

}  // namespace hrisim
