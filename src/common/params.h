// A component's parameters declared once, as a table over its config struct: the table parses
// the component's YAML map (unknown keys rejected, file:line:col errors) and describes the
// parameters for `hrisim list`, with the defaults read from a default-constructed struct, so the
// listing cannot drift from the parser (docs/architecture.md).
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "common/config.h"
#include "common/registry.h"
#include "common/types.h"

namespace hrisim {

template <typename Config>
struct Param {
  std::string name;
  std::string unit;
  std::string description;
  // Reads node[name] into the config; empty for a key parsed by someone else (a nested
  // component such as `cost_model`), which is then only declared and described.
  std::function<void(const ConfigNode&, Config&)> read;
  std::function<std::string(const Config&)> show;  // the value as YAML text
};

inline std::string ShowParamValue(double v) { return fmt::format("{:g}", v); }
inline std::string ShowParamValue(int v) { return fmt::format("{}", v); }
inline std::string ShowParamValue(bool v) { return v ? "true" : "false"; }
inline std::string ShowParamValue(const std::string& v) { return v.empty() ? "\"\"" : v; }

inline void ReadParamValue(const ConfigNode& n, double* v) { *v = n.AsDouble(); }
inline void ReadParamValue(const ConfigNode& n, int* v) { *v = n.AsInt(); }
inline void ReadParamValue(const ConfigNode& n, bool* v) { *v = n.AsBool(); }
inline void ReadParamValue(const ConfigNode& n, std::string* v) { *v = n.AsString(); }

// A parameter stored in the config at `get(config)` (a member, or a member of a member).
template <typename Config, typename Get>
Param<Config> ParamAt(std::string name, Get get, std::string unit, std::string description) {
  return {std::move(name), std::move(unit), std::move(description),
          [get](const ConfigNode& n, Config& c) { ReadParamValue(n, &get(c)); },
          [get](const Config& c) { return ShowParamValue(get(const_cast<Config&>(c))); }};
}

// A direct member.
template <typename Config, typename Value>
Param<Config> ParamField(std::string name, Value Config::*member, std::string unit, std::string description) {
  return ParamAt<Config>(
      std::move(name), [member](Config& c) -> Value& { return c.*member; }, std::move(unit), std::move(description));
}

// An angle written in degrees and stored in radians at `get(config)`.
template <typename Config, typename Get>
Param<Config> ParamDegrees(std::string name, Get get, std::string description) {
  return {std::move(name), "deg", std::move(description),
          [get](const ConfigNode& n, Config& c) { get(c) = n.AsDouble() * kPi / 180.0; },
          [get](const Config& c) { return ShowParamValue(get(const_cast<Config&>(c)) * 180.0 / kPi); }};
}

// A rate written in Hz and stored as its period in seconds at `get(config)`; must be positive.
template <typename Config, typename Get>
Param<Config> ParamRate(std::string name, Get get, std::string description) {
  return {std::move(name), "Hz", std::move(description),
          [get](const ConfigNode& n, Config& c) {
            const double hz = n.AsDouble();
            if (!(hz > 0)) n.Fail(fmt::format("{} must be positive", n.path));
            get(c) = 1.0 / hz;
          },
          [get](const Config& c) { return ShowParamValue(1.0 / get(const_cast<Config&>(c))); }};
}

// A key whose value another component parses (its default shown as given).
template <typename Config>
Param<Config> ParamComponent(std::string name, std::string default_text, std::string description) {
  return {std::move(name), "", std::move(description), nullptr, [default_text](const Config&) { return default_text; }};
}

template <typename Config>
class ParamTable {
 public:
  ParamTable() = default;
  ParamTable(std::initializer_list<Param<Config>> params) : params_(params) {}
  ParamTable(std::vector<Param<Config>> params) : params_(std::move(params)) {}

  // The declared keys plus `type` (the entry's name).
  std::vector<std::string> Keys() const {
    std::vector<std::string> keys{"type"};
    for (const auto& p : params_) keys.push_back(p.name);
    return keys;
  }

  // Reads every declared key present in `node` (a map) into *config; fails naming the place for
  // an undeclared key or a value of the wrong type. Keys absent keep *config's values.
  void Parse(const ConfigNode& node, Config* config) const {
    if (!node.node || node.node.IsNull()) return;
    if (!node.IsMap()) node.Fail("expected a map of parameters");
    node.CheckKeys(Keys());
    for (const auto& p : params_)
      if (p.read && node.Has(p.name)) p.read(node[p.name], *config);
  }

  std::vector<ParamInfo> Describe(const Config& defaults = Config{}) const {
    std::vector<ParamInfo> out;
    for (const auto& p : params_) out.push_back({p.name, p.show(defaults), p.unit, p.description});
    return out;
  }

  const std::vector<Param<Config>>& params() const { return params_; }

 private:
  std::vector<Param<Config>> params_;
};

// An empty map located at `at` (a component written by name only has no parameters).
inline ConfigNode EmptyMapAt(const ConfigNode& at) { return {YAML::Node(YAML::NodeType::Map), at.file, at.path}; }
// An empty map for building a component with its defaults outside a scenario (tests, tools).
inline ConfigNode DefaultsNode(const std::string& path) {
  return {YAML::Node(YAML::NodeType::Map), std::make_shared<const std::string>("(defaults)"), path};
}
// parent[key] if present, else `default_name` located at parent (for `key: NAME` defaults).
inline ConfigNode ChildOrDefault(const ConfigNode& parent, const std::string& key, const std::string& default_name) {
  if (parent.Has(key)) return parent[key];
  return {YAML::Node(default_name), parent.file, parent.path.empty() ? key : parent.path + "." + key};
}

// The entry named `name`, or a ConfigError at `where` listing the known names.
template <typename Factory>
typename Registry<Factory>::Entry FindOrFail(const Registry<Factory>& registry, const std::string& name,
                                             const ConfigNode& where) {
  try {
    return registry.Find(name);
  } catch (const std::invalid_argument& e) {
    where.Fail(e.what());
  }
}

// A component written `key: NAME` or `key: {type: NAME, ...parameters}`: finds NAME in the
// registry and lets its factory parse the map (an empty one for the short form).
template <typename Factory, typename... Args>
auto PrepareComponent(const Registry<Factory>& registry, const ConfigNode& node, Args&&... args) {
  if (node.IsScalar())
    return FindOrFail(registry, node.AsString(), node).make(EmptyMapAt(node), std::forward<Args>(args)...);
  if (!node.IsMap()) node.Fail(fmt::format("expected a {} name or a map {{type: NAME, ...}}", registry.family()));
  return FindOrFail(registry, node["type"].AsString(), node["type"]).make(node, std::forward<Args>(args)...);
}

}  // namespace hrisim
