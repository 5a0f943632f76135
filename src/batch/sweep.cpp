#include "batch/sweep.h"

#include "common/config_error.h"
#include "common/io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/core.h>

#include "common/rng.h"
#include "results/trials_csv.h"
#include "sim/scenario_tree.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSweepKeys = {"trials", "variants", "sweep"};
constexpr std::size_t kMaxConfigurations = 100000;  // each is parsed and kept: beyond this, a typo
// Every trial gets a row in memory before the first one runs: a count beyond this is a typo
// (`trials: 2000000000`), refused before anything is allocated for it.
constexpr std::size_t kMaxTrials = 1000000;

bool IsSweepKey(const std::string& key) {
  return std::find(kSweepKeys.begin(), kSweepKeys.end(), key) != kSweepKeys.end();
}

bool IsIndex(const std::string& s) {
  return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// An override: where it was written (for messages), its path and its segments.
struct OverridePath {
  std::string label;  // "file:line:col: override 'a.b'" or "file: --set 'a.b'"
  std::string path;
  std::vector<std::string> segments;
};

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    out.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

OverridePath MakePath(const std::string& label, const std::string& path) {
  OverridePath p{label, path, SplitPath(path)};
  for (const std::string& s : p.segments)
    if (s.empty()) throw ConfigError(fmt::format("{}: empty segment in the dotted path", label));
  return p;
}

std::string Joined(const std::vector<std::string>& segments, std::size_t n) {
  if (n == 0) return "the top level";
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += (i ? "." : "") + segments[i];
  return "'" + out + "'";
}

std::string KindOf(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "empty";
  if (n.IsScalar()) return fmt::format("the value '{}'", n.Scalar());
  return n.IsSequence() ? "a list" : "a map";
}

// Assigns `value` at `p` in `root`. yaml-cpp's Node assignment rebinds the tree's node to the
// value's data, so the value keeps its file:line:col for the scenario parser's messages.
void ApplyOverride(YAML::Node root, const OverridePath& p, const YAML::Node& value) {
  auto fail = [&](const std::string& what) { throw ConfigError(fmt::format("{}: {}", p.label, what)); };
  YAML::Node cur = root;
  for (std::size_t i = 0; i < p.segments.size(); ++i) {
    const std::string& seg = p.segments[i];
    const bool last = i + 1 == p.segments.size();
    const YAML::Node& view = cur;  // const access never creates keys
    YAML::Node next;
    if (cur.IsMap()) {
      if (!view[seg].IsDefined()) {
        if (last) {
          cur[seg] = value;  // adding a key to an existing map: overriding a default
          return;
        }
        std::string keys;
        for (const auto& kv : view) keys += (keys.empty() ? "" : ", ") + kv.first.as<std::string>();
        fail(fmt::format("no key '{}' in {} (keys: {}; only a path's last key may be new)", seg, Joined(p.segments, i),
                         keys));
      }
      next.reset(cur[seg]);
    } else if (cur.IsSequence()) {
      std::size_t index = cur.size();
      if (IsIndex(seg)) {
        index = std::stoul(seg);
        if (index >= cur.size())
          fail(fmt::format("index {} is past the end of {} ({} elements)", seg, Joined(p.segments, i), cur.size()));
      } else {
        std::string names;
        for (std::size_t k = 0; k < cur.size(); ++k) {
          const YAML::Node& e = view[k];
          const bool named = e.IsMap() && e["name"].IsDefined() && e["name"].IsScalar();
          if (named && e["name"].Scalar() == seg && index == cur.size()) index = k;
          if (named) names += (names.empty() ? "" : ", ") + e["name"].Scalar();
        }
        if (index == cur.size())
          fail(fmt::format("no element named '{}' in {} (names: {}; or use an index)", seg, Joined(p.segments, i),
                           names.empty() ? "none" : names));
      }
      next.reset(cur[index]);
    } else {
      fail(fmt::format("{} is {}, not a map or a list", Joined(p.segments, i), KindOf(cur)));
    }
    if (last) {
      next = value;
      return;
    }
    cur.reset(next);
  }
}

// A copy without file positions: a --set value's line:col would point into the scenario file.
YAML::Node Unmarked(const YAML::Node& n) {
  if (n.IsScalar()) {
    YAML::Node out(n.Scalar());
    out.SetTag(n.Tag());
    return out;
  }
  if (n.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& e : n) out.push_back(Unmarked(e));
    return out;
  }
  if (n.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& kv : n) out[kv.first.Scalar()] = Unmarked(kv.second);
    return out;
  }
  return YAML::Node(YAML::NodeType::Null);
}

// The text with the file's top-level `trials`, `variants` and `sweep` entries blanked (every
// character but newlines made a space): a configuration's own tree then keeps every other
// node's file:line:col but not the sweep's lists. A yaml-cpp tree holds on to its whole
// document, so 90,000 configurations each holding a 90,000-point sweep would be quadratic in
// memory. "" when the top level is not a block map (the caller then parses the whole text).
std::string WithoutSweepKeys(const std::string& text, const YAML::Node& file_doc) {
  if (!file_doc.IsMap() || file_doc.Style() == YAML::EmitterStyle::Flow) return "";
  std::vector<std::pair<std::size_t, bool>> keys;  // position of each top-level key, a sweep key?
  for (const auto& kv : file_doc) {
    if (kv.first.Mark().pos < 0) return "";
    keys.emplace_back(static_cast<std::size_t>(kv.first.Mark().pos), IsSweepKey(kv.first.Scalar()));
  }
  std::sort(keys.begin(), keys.end());
  std::string out = text;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (!keys[i].second) continue;
    const std::size_t end = i + 1 < keys.size() ? keys[i + 1].first : text.size();
    for (std::size_t p = keys[i].first; p < end && p < out.size(); ++p)
      if (out[p] != '\n') out[p] = ' ';
  }
  return out;
}

// `value` (from the one parse of the whole file) as the node of a small document of its own,
// placed at the same line and column so that it keeps its file:line:col; the configuration's
// tree then does not take in the whole document (see WithoutSweepKeys). Values far into a
// file (line or column beyond 1000, e.g. a long one-line sweep list) are copied without a
// place instead: the padding would cost as much as the problem; the configuration's context
// ([sweep point N: path=value]) still names them.
YAML::Node Detached(const YAML::Node& value, const std::string& file) {
  const YAML::Mark m = value.Mark();
  if (m.line < 0 || m.line > 1000 || m.column > 1000) return Unmarked(value);
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << value;
  return ParseYamlString(std::string(m.line, '\n') + std::string(m.column, ' ') + e.c_str(), file).node;
}

YAML::Node ParseSetValue(const std::string& path, const std::string& text) {
  return Unmarked(ParseYamlString(text, "--set " + path).node);
}

// Sweep values as text: scalars as written, anything else in YAML flow style.
std::string CanonicalText(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "null";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

bool Overlaps(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  return std::equal(a.begin(), a.begin() + n, b.begin());
}

struct CommandLineSet {
  OverridePath path;
  std::string value_text;
};

// Command-line sets: those on trials/variants/sweep change the sweep itself and apply first
// (meta); the others apply to each configuration last (scenario).
struct CommandLineSets {
  std::vector<CommandLineSet> meta, scenario;
};

struct SweepParameter {
  OverridePath path;
  std::size_t size = 0;
};

// What the file and the command line make of a sweep before any configuration is parsed.
struct SweepPlan {
  ConfigNode doc;                          // the one tree with the variants and the sweep
  std::string configuration_text;          // the text without them ("": each configuration parses the whole file)
  std::vector<std::string> variant_names;  // {"default"} without variants
  bool has_variants = false;
  std::vector<SweepParameter> parameters;
  std::size_t points = 1;  // the sweep's cartesian product
};

CommandLineSets SplitCommandLineSets(const std::string& path, const SweepOverrides& overrides) {
  CommandLineSets sets;
  auto add_set = [&](const std::string& p, const std::string& value) {
    CommandLineSet s{MakePath(fmt::format("{}: --set '{}'", path, p), p), value};
    (IsSweepKey(s.path.segments[0]) ? sets.meta : sets.scenario).push_back(std::move(s));
  };
  for (const std::string& s : overrides.sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(fmt::format("--set '{}': expected path=value, e.g. timing.timeout_s=30", s));
    add_set(s.substr(0, eq), s.substr(eq + 1));
  }
  if (overrides.seed) add_set("seed", std::to_string(*overrides.seed));
  return sets;
}

// Every configuration is a fresh parse of the file (and of the files it extends), so each has
// its own tree and every node keeps its file:line:col (YAML::Clone would drop the marks).
ConfigNode ParseSweepFile(const std::string& text, const std::string& path, const std::vector<CommandLineSet>& meta) {
  ConfigNode doc = ParseScenarioTree(text, path);
  if (!doc.IsMap()) doc.Fail("expected a scenario map (world, agents, ...)");
  for (const CommandLineSet& s : meta) ApplyOverride(doc.node, s.path, ParseSetValue(s.path.path, s.value_text));
  return doc;
}

// WithoutSweepKeys, or "" when that text does not parse on its own or extends another file
// (the merged tree is not one text).
std::string ConfigurationText(const std::string& text, const std::string& path) {
  const ConfigNode doc = ParseYamlString(text, path);
  if (HasExtends(doc)) return "";
  std::string out = WithoutSweepKeys(text, doc.node);
  try {
    ParseYamlString(out, path);  // e.g. an alias in the scenario to an anchor in `variants`
  } catch (const ConfigError&) {
    out.clear();
  }
  return out;
}

int ParseTrials(const ConfigNode& doc, const SweepOverrides& overrides) {
  int trials = 1;
  if (doc.Has("trials")) {
    trials = doc["trials"].AsInt();
    if (trials < 1) doc["trials"].Fail("trials must be >= 1");
  }
  if (overrides.trials) trials = *overrides.trials;
  return trials;
}

void CheckOverrideTarget(const ConfigNode& key, const OverridePath& p) {
  if (IsSweepKey(p.segments[0]))
    key.Fail(fmt::format("'{}': overrides cannot change trials, variants or sweep", p.path));
}

// Variants: name → overrides (their paths checked here, their values read per configuration).
std::vector<std::string> ParseVariantNames(const ConfigNode& doc) {
  std::vector<std::string> names;
  if (!doc.Has("variants")) return {"default"};
  const ConfigNode vs = doc["variants"];
  if (!vs.IsMap() || vs.size() == 0) vs.Fail("expected a map of variant name → {dotted.path: value}");
  for (const auto& kv : vs.node) {
    const ConfigNode key = vs.Child(kv.first, "variants");
    const std::string name = key.AsName("variant name");
    if (std::find(names.begin(), names.end(), name) != names.end())
      key.Fail(fmt::format("duplicate variant '{}'", name));
    const ConfigNode body = vs.Child(kv.second, "variants." + name);
    if (!body.node.IsNull() && !body.IsMap()) body.Fail("expected a map of {dotted.path: value} overrides");
    if (body.IsMap())
      for (const auto& o : body.node) {
        const ConfigNode okey = body.Child(o.first, body.path);
        CheckOverrideTarget(okey, MakePath(okey.Where(), okey.AsString()));
      }
    names.push_back(name);
  }
  return names;
}

// The sweep's parameters in file order; `points` becomes the size of their product.
std::vector<SweepParameter> ParseSweepParameters(const ConfigNode& doc, std::size_t variants, std::size_t* points) {
  std::vector<SweepParameter> parameters;
  *points = 1;
  if (!doc.Has("sweep")) return parameters;
  const ConfigNode sw = doc["sweep"];
  if (!sw.IsMap() || sw.size() == 0) sw.Fail("expected a map of dotted.path → [values]");
  for (const auto& kv : sw.node) {
    const ConfigNode key = sw.Child(kv.first, "sweep");
    const ConfigNode values = sw.Child(kv.second, "sweep." + key.AsString());
    if (!values.IsSequence() || values.size() == 0) values.Fail("expected a non-empty list of values");
    SweepParameter p{MakePath(key.Where() + ": sweep '" + key.AsString() + "'", key.AsString()), values.size()};
    CheckOverrideTarget(key, p.path);
    for (const SweepParameter& q : parameters)
      if (Overlaps(p.path.segments, q.path.segments))
        key.Fail(fmt::format("sweep parameter '{}' overlaps '{}'", p.path.path, q.path.path));
    *points *= p.size;
    if (*points * variants > kMaxConfigurations)
      key.Fail(fmt::format("the sweep has more than {} configurations", kMaxConfigurations));
    parameters.push_back(std::move(p));
  }
  return parameters;
}

void CheckTrialCount(const std::string& path, const SweepPlan& plan, int trials, const SweepOverrides& overrides) {
  const std::size_t configurations = plan.points * plan.variant_names.size();
  if (configurations * static_cast<std::size_t>(trials) <= kMaxTrials) return;
  const std::string what =
      fmt::format("{} configuration(s) x {} trials is more than {} trials", configurations, trials, kMaxTrials);
  if (overrides.trials) throw ConfigError(fmt::format("--trials: {}", what));
  if (plan.doc.Has("trials")) plan.doc["trials"].Fail(what);
  throw ConfigError(fmt::format("{}: {}", path, what));
}

void CheckSetsMissSweep(const std::vector<CommandLineSet>& sets, const std::vector<SweepParameter>& parameters) {
  for (const CommandLineSet& s : sets)
    for (const SweepParameter& q : parameters)
      if (Overlaps(s.path.segments, q.path.segments))
        throw ConfigError(fmt::format("{}: overlaps the sweep parameter '{}' ({}); drop one of them", s.path.label,
                                      q.path.path, q.path.label.substr(0, q.path.label.find(": sweep"))));
}

// "a=1,b=[2, 3],c={d: 4}" → "a=1", "b=[2, 3]", "c={d: 4}": commas inside brackets, braces or
// quotes belong to the value.
std::vector<std::string> SplitTopLevelCommas(const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      quote = c == quote ? 0 : quote;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  return out;
}

// --add-variant NAME=PATH=VALUE,PATH=VALUE...: one more variant, as if written under the file's
// `variants:` (one of the same name is replaced). A file without variants keeps its own
// configuration as the variant `default`, so the new one runs beside it.
void AddCommandLineVariants(const std::vector<std::string>& specs, ConfigNode* doc) {
  for (const std::string& spec : specs) {
    const std::size_t eq = spec.find('=');
    const std::string name = spec.substr(0, eq);
    const auto fail = [&](const std::string& what) {
      throw ConfigError(
          fmt::format("--add-variant '{}': {}; expected NAME=PATH=VALUE[,PATH=VALUE...], e.g. "
                      "fast=agents.robot.limits.max_speed_mps=0.4 (docs/scenario-format.md#batch-keys)",
                      spec, what));
    };
    if (!IsValidName(name))
      fail(fmt::format("the variant name '{}' must be 1 to {} characters from A-Z, a-z, 0-9, '_' and '-'", name,
                       kMaxNameLength));
    YAML::Node body(YAML::NodeType::Map);
    if (eq != std::string::npos && eq + 1 < spec.size())
      for (const std::string& o : SplitTopLevelCommas(spec.substr(eq + 1))) {
        const std::size_t oeq = o.find('=');
        if (oeq == std::string::npos || oeq == 0) fail(fmt::format("'{}' is not PATH=VALUE", o));
        const std::string opath = o.substr(0, oeq);
        if (static_cast<const YAML::Node&>(body)[opath].IsDefined()) fail(fmt::format("'{}' is given twice", opath));
        body[opath] = ParseSetValue(opath, o.substr(oeq + 1));
      }
    if (!doc->Has("variants")) {
      doc->node["variants"] = YAML::Node(YAML::NodeType::Map);
      doc->node["variants"]["default"] = YAML::Node(YAML::NodeType::Map);
    }
    doc->node["variants"][name] = body;
  }
}

// The document, the variants and the sweep's parameters, checked; sets sweep->trials and
// sweep->parameter_names.
SweepPlan PlanSweep(const std::string& text, const std::string& path, const CommandLineSets& sets,
                    const SweepOverrides& overrides, Sweep* sweep) {
  ConfigNode doc = ParseSweepFile(text, path, sets.meta);
  AddCommandLineVariants(overrides.variants, &doc);
  const std::string configuration_text = ConfigurationText(text, path);
  sweep->trials = ParseTrials(doc, overrides);
  const std::vector<std::string> variant_names = ParseVariantNames(doc);
  std::size_t points = 1;
  const std::vector<SweepParameter> parameters = ParseSweepParameters(doc, variant_names.size(), &points);
  for (const SweepParameter& p : parameters) sweep->parameter_names.push_back(p.path.path);
  const SweepPlan plan{doc, configuration_text, variant_names, doc.Has("variants"), parameters, points};
  CheckTrialCount(path, plan, sweep->trials, overrides);
  CheckSetsMissSweep(sets.scenario, plan.parameters);
  return plan;
}

// `value` (written in `from`) at `p` in `root`, its origin noted when another file wrote it (a
// variant or sweep inherited through `extends:`).
void ApplyOverrideFrom(ConfigNode* root, const OverridePath& p, const YAML::Node& value, const ConfigNode& from) {
  const YAML::Node detached = Detached(value, *from.file);
  ApplyOverride(root->node, p, detached);
  if (*from.file != *root->file) root->NoteOrigin(detached, from.file);
}

void ApplyVariant(const SweepPlan& plan, const std::string& variant, ConfigNode* root) {
  if (!plan.has_variants) return;
  const ConfigNode variants = plan.doc["variants"];
  const ConfigNode body = variants.Child(static_cast<const YAML::Node&>(variants.node)[variant], "variants." + variant);
  if (!body.IsMap()) return;
  for (const auto& o : body.node) {
    const ConfigNode okey = body.Child(o.first, body.path);
    // A variant from --add-variant has no place in a file.
    const std::string where = okey.node.Mark().line >= 0 ? okey.Where() : "--add-variant " + variant;
    ApplyOverrideFrom(root, MakePath(fmt::format("{}: override '{}'", where, okey.AsString()), okey.AsString()),
                      o.second, okey);
  }
}

// The values of sweep point `point` (the first parameter varies slowest), into `root` and `c`.
void ApplySweepPoint(const SweepPlan& plan, std::size_t point, ConfigNode* root, SweepConfiguration* c) {
  const std::vector<SweepParameter>& parameters = plan.parameters;
  std::size_t rest = point;
  std::vector<std::size_t> index(parameters.size());
  for (std::size_t k = parameters.size(); k-- > 0;) {
    index[k] = rest % parameters[k].size;
    rest /= parameters[k].size;
  }
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const ConfigNode values = plan.doc["sweep"][parameters[k].path.path];
    const YAML::Node value = static_cast<const YAML::Node&>(values.node)[index[k]];
    ApplyOverrideFrom(root, parameters[k].path, value, values);
    c->parameters.emplace_back(parameters[k].path.path, CanonicalText(value));
    c->point_text += fmt::format("{}{}={}", k ? ";" : "", parameters[k].path.path, CanonicalText(value));
  }
}

// --counterfactual: on, keeping the scenario's own list of agents to remove.
void EnableCounterfactual(ConfigNode* root) {
  const YAML::Node given = static_cast<const YAML::Node&>(root->node)["counterfactual"];
  if (given && given.IsMap())
    root->node["counterfactual"]["enabled"] = true;
  else
    root->node["counterfactual"] = true;
}

// ParseScenario, its errors saying which configuration failed: the same file line can be fine
// in another one.
Scenario ParseConfiguration(const ConfigNode& root, const std::string& base_dir, WorldCache* worlds,
                            const SweepPlan& plan, const SweepConfiguration& c, const CommandLineSets& sets) {
  try {
    return ParseScenario(root, base_dir, worlds);
  } catch (const ConfigError& e) {
    std::vector<std::string> context;
    if (plan.has_variants) context.push_back(fmt::format("variant '{}'", c.variant));
    if (!plan.parameters.empty()) context.push_back(fmt::format("sweep point {}: {}", c.point, c.point_text));
    for (const CommandLineSet& s : sets.scenario)
      context.push_back(fmt::format("--set {}={}", s.path.path, s.value_text));
    if (context.empty()) throw;
    std::string joined;
    for (const std::string& x : context) joined += (joined.empty() ? "" : "; ") + x;
    throw ConfigError(fmt::format("{} [{}]", e.what(), joined));
  }
}

// Every row of trials.csv must line up: the same agents everywhere (controllers with other
// metrics leave the columns they lack empty, MetricColumns).
void CheckSameAgents(const std::string& path, const std::vector<SweepConfiguration>& configurations) {
  const SweepConfiguration& first = configurations.front();
  const auto agent_names = [](const Scenario& s) {
    std::vector<std::string> names;
    for (const AgentConfig& a : s.agents) names.push_back(a.name);
    return names;
  };
  const std::vector<std::string> agents = agent_names(first.scenario);
  for (const SweepConfiguration& c : configurations)
    if (agent_names(c.scenario) != agents)
      throw ConfigError(fmt::format(
          "{}: variant '{}' point {} and variant '{}' point {} have different agents, so their trials.csv columns "
          "differ; every configuration of a sweep needs the same agent names",
          path, first.variant, first.point, c.variant, c.point));
}

// The YAML alone does not say what ran: an edited world or template must change the hash too.
std::string ConfigurationHash(const Sweep& sweep) {
  std::string canonical = fmt::format("hrisim-sweep-2\ntrials={}\n", sweep.trials);
  for (const SweepConfiguration& c : sweep.configurations)
    canonical += fmt::format("{}\n{}\n{}\nworld={}\n\x1e", c.variant, c.point_text, c.resolved_yaml,
                             c.scenario.world->source_digest());
  return fmt::format("{:016x}", Fnv1a64(canonical));
}

}  // namespace

uint64_t TrialSeed(uint64_t scenario_seed, const std::string& variant, const std::string& point_text, int repetition) {
  uint64_t seed = scenario_seed;
  if (variant != "default") seed = MixSeed(seed, Fnv1a64(variant));
  if (!point_text.empty()) seed = MixSeed(seed, Fnv1a64(point_text));
  if (repetition != 0) seed = MixSeed(seed, static_cast<uint64_t>(repetition));
  return seed;
}

Sweep LoadSweep(const std::string& path, const SweepOverrides& overrides, WorldCache* shared_worlds) {
  const std::string text = ReadFile(path, "scenario file");
  const std::string base_dir = fs::path(path).parent_path().string();
  const CommandLineSets sets = SplitCommandLineSets(path, overrides);
  if (overrides.trials && *overrides.trials < 1)
    throw ConfigError(fmt::format("--trials: must be >= 1, got {}", *overrides.trials));

  Sweep sweep;
  sweep.file = path;
  const SweepPlan plan = PlanSweep(text, path, sets, overrides, &sweep);

  WorldCache own_worlds;
  WorldCache& worlds = shared_worlds ? *shared_worlds : own_worlds;
  for (const std::string& variant : plan.variant_names) {
    for (std::size_t point = 0; point < plan.points; ++point) {
      // The variants and sweep values come from `doc`, each detached, into a tree of the text
      // without them (WithoutSweepKeys). Order: file < variant < sweep point < --set.
      ConfigNode root = plan.configuration_text.empty() ? ParseSweepFile(text, path, sets.meta)
                                                        : ParseYamlString(plan.configuration_text, path);
      SweepConfiguration c;
      c.variant = variant;
      c.point = static_cast<int>(point);
      ApplyVariant(plan, variant, &root);
      ApplySweepPoint(plan, point, &root, &c);
      for (const std::string& key : kSweepKeys) root.node.remove(key);
      for (const CommandLineSet& s : sets.scenario)
        ApplyOverride(root.node, s.path, ParseSetValue(s.path.path, s.value_text));
      if (overrides.counterfactual) EnableCounterfactual(&root);
      c.resolved_yaml = YAML::Dump(root.node);
      c.scenario = ParseConfiguration(root, base_dir, &worlds, plan, c, sets);
      sweep.configurations.push_back(std::move(c));
      if (overrides.progress) overrides.progress(sweep.configurations.size(), plan.variant_names.size() * plan.points);
    }
  }

  CheckSameAgents(path, sweep.configurations);
  // A column named twice (an agent's name inside another's column) is refused here, at load
  // (MetricColumns throws naming it).
  std::vector<const Scenario*> scenarios;
  for (const SweepConfiguration& c : sweep.configurations) scenarios.push_back(&c.scenario);
  sweep.metric_columns = MetricColumns(scenarios);
  sweep.configuration_hash = ConfigurationHash(sweep);
  return sweep;
}

std::vector<TrialSpec> ListTrials(const Sweep& sweep) {
  std::vector<TrialSpec> out;
  for (std::size_t c = 0; c < sweep.configurations.size(); ++c) {
    const SweepConfiguration& conf = sweep.configurations[c];
    for (int r = 0; r < sweep.trials; ++r) {
      TrialSpec t;
      t.index = out.size();
      t.configuration = c;
      t.repetition = r;
      t.id = fmt::format("{}/{}/{}", conf.variant, conf.point, r);
      t.seed = TrialSeed(conf.scenario.seed, conf.variant, conf.point_text, r);
      out.push_back(std::move(t));
    }
  }
  return out;
}

std::string TrialFileStem(const std::string& trial_id) {
  std::string out = trial_id;
  std::replace(out.begin(), out.end(), '/', '_');
  return out;
}

const SweepConfiguration& FindConfiguration(const Sweep& sweep, const std::string& variant) {
  if (variant.empty()) return sweep.configurations.front();
  std::string known;
  for (const SweepConfiguration& c : sweep.configurations) {
    if (c.variant == variant) return c;
    if (known.find(c.variant) == std::string::npos) known += (known.empty() ? "" : ", ") + c.variant;
  }
  throw ConfigError(
      fmt::format("--variant: no variant '{}' in {}; variants: {}", Printable(variant), sweep.file, known));
}

}  // namespace hrisim
