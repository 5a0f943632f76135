#include "sim/scenario_tree.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include <fmt/core.h>

#include "common/io.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

// A list whose every element is a map with a `name` (agents, items): merged element by name.
bool IsNamedList(const YAML::Node& n) {
  if (!n.IsSequence() || n.size() == 0) return false;
  for (const auto& e : n)
    if (!e.IsMap() || !e["name"].IsDefined() || !e["name"].IsScalar()) return false;
  return true;
}

void MergeMap(ConfigNode* tree, YAML::Node over, const ConfigNode& base, bool top);

// The extending file's named list with the extended one's elements merged in: the extended
// file's order, its elements deep-merged under the extending file's of the same name, then the
// extending file's new ones.
YAML::Node MergeNamedList(ConfigNode* tree, const YAML::Node& over, const ConfigNode& base) {
  YAML::Node out(YAML::NodeType::Sequence);
  std::vector<bool> used(over.size(), false);
  for (std::size_t i = 0; i < base.size(); ++i) {
    const ConfigNode b = base.At(i);
    const std::string name = b.node["name"].Scalar();
    std::size_t k = 0;
    while (k < over.size() && static_cast<const YAML::Node&>(over)[k]["name"].Scalar() != name) ++k;
    if (k == over.size()) {
      out.push_back(b.node);
      tree->NoteOrigin(b.node, b.file);
      continue;
    }
    used[k] = true;
    YAML::Node mine = over[k];
    MergeMap(tree, mine, b, false);
    out.push_back(mine);
  }
  for (std::size_t k = 0; k < over.size(); ++k)
    if (!used[k]) out.push_back(over[k]);
  return out;
}

// Variants by name: an extending file's variant replaces the extended one's of that name whole
// (its overrides are one change, not keys to merge); new ones come after the inherited ones.
YAML::Node MergeVariants(ConfigNode* tree, const YAML::Node& over, const ConfigNode& base) {
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base.node) {
    const std::string name = kv.first.Scalar();
    const YAML::Node mine = static_cast<const YAML::Node&>(over)[name];
    if (mine.IsDefined()) {  // in the inherited one's place; `name: ~` drops it
      for (const auto& o : over)
        if (o.first.Scalar() == name && !o.second.IsNull()) out.force_insert(o.first, o.second);
      continue;
    }
    const std::shared_ptr<const std::string> file = base.Child(kv.second, "variants." + name).file;
    out.force_insert(kv.first, kv.second);
    tree->NoteOrigin(kv.first, file);
    tree->NoteOrigin(kv.second, file);
  }
  for (const auto& kv : over)
    if (!base.node[kv.first.Scalar()].IsDefined()) out.force_insert(kv.first, kv.second);
  return out;
}

// Merges the extended map `base` under `over` (a map of the extending file's tree, changed in
// place): a key only in `base` is added with its origin noted, `key: ~` in `over` drops it, maps
// merge key by key, named lists by name; anything else is `over`'s.
void MergeMap(ConfigNode* tree, YAML::Node over, const ConfigNode& base, bool top) {
  for (const auto& kv : base.node) {
    const std::string key = kv.first.Scalar();
    const ConfigNode b = base.Child(kv.second, base.path.empty() ? key : base.path + "." + key);
    const YAML::Node mine = static_cast<const YAML::Node&>(over)[key];
    if (!mine.IsDefined()) {
      // The key node itself, with its place, so that a message about the key names it.
      over.force_insert(kv.first, kv.second);
      tree->NoteOrigin(kv.first, b.file);
      tree->NoteOrigin(kv.second, b.file);
    } else if (mine.IsNull()) {
      over.remove(key);
    } else if (top && key == "variants" && mine.IsMap() && kv.second.IsMap()) {
      over[key] = MergeVariants(tree, mine, b);
    } else if (mine.IsMap() && kv.second.IsMap()) {
      MergeMap(tree, mine, b, false);
    } else if (IsNamedList(mine) && IsNamedList(kv.second)) {
      over[key] = MergeNamedList(tree, mine, b);
    }
  }
}

// A scalar with `text` at `at`'s line and column (a document padded to that place), so that
// messages about it still point where it was written.
YAML::Node ScalarAt(const std::string& text, const YAML::Node& at, const std::string& file) {
  const YAML::Mark m = at.Mark();
  YAML::Emitter e;
  e << text;
  const std::string pad = m.line >= 0 ? std::string(m.line, '\n') + std::string(m.column, ' ') : "";
  return ParseYamlString(pad + e.c_str(), file).node;
}

// The extended file's top-level paths (`world`, `models_dir`) are relative to it; the merged
// tree is read relative to the extending file, so they are rewritten relative to that file's
// folder. A path found nowhere beside the extended file is left alone (it may name hrisim's
// data, docs/install.md#where-hrisim-finds-its-data).
void RebasePaths(ConfigNode* base, const fs::path& to_dir) {
  const fs::path from_dir = fs::path(*base->file).parent_path();
  for (const char* key : {"world", "models_dir"}) {
    if (!base->Has(key) || !(*base)[key].IsScalar()) continue;
    const ConfigNode n = (*base)[key];
    const fs::path given = n.AsString();
    if (given.is_absolute()) continue;
    const fs::path there = (from_dir / given).lexically_normal();
    std::error_code ec;
    if (!fs::exists(there, ec) || ec) continue;
    fs::path rebased = there.lexically_relative(to_dir.empty() ? fs::path(".") : to_dir);
    if (rebased.empty()) rebased = fs::absolute(there, ec);
    if (rebased == given) continue;
    base->node[key] = ScalarAt(rebased.string(), n.node, *n.file);
    base->NoteOrigin(base->node[key], n.file);
  }
}

std::string Chain(const std::vector<std::string>& files, const std::string& last) {
  std::string out;
  for (const std::string& f : files) out += fs::path(f).filename().string() + " -> ";
  return out + fs::path(last).filename().string();
}

ConfigNode ParseChain(const std::string& text, const std::string& path, std::vector<std::string>* chain) {
  ConfigNode doc = ParseYamlString(text, path);
  if (!HasExtends(doc)) return doc;
  const ConfigNode ext = doc["extends"];
  const std::string given = ext.AsString();
  const fs::path target =
      (fs::path(given).is_absolute() ? fs::path(given) : fs::path(path).parent_path() / given).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(target, ec))
    ext.Fail(fmt::format("extends '{}': no scenario file {} (a path relative to this file)", given, target.string()));
  const std::string canonical = fs::weakly_canonical(target, ec).string();
  if (std::find(chain->begin(), chain->end(), canonical) != chain->end())
    ext.Fail(fmt::format("extends '{}' makes a cycle: {}", given, Chain(*chain, canonical)));
  if (static_cast<int>(chain->size()) >= kMaxExtendsDepth)
    ext.Fail(fmt::format("extends '{}': more than {} files in one chain of extends", given, kMaxExtendsDepth));
  chain->push_back(canonical);
  ConfigNode base = ParseChain(ReadFile(target.string(), "scenario file"), target.string(), chain);
  chain->pop_back();
  if (!base.IsMap()) base.Fail("expected a scenario map (world, agents, ...) to extend");
  doc.node.remove("extends");
  RebasePaths(&base, fs::path(path).parent_path());
  if (base.origins)
    for (const auto& [node, file] : base.origins->subtrees) doc.NoteOrigin(node, file);
  MergeMap(&doc, doc.node, base, true);
  return doc;
}

}  // namespace

bool HasExtends(const ConfigNode& doc) {
  return doc.IsMap() && static_cast<const YAML::Node&>(doc.node)["extends"].IsDefined();
}

ConfigNode ParseScenarioTree(const std::string& text, const std::string& path) {
  std::error_code ec;
  std::vector<std::string> chain{fs::weakly_canonical(path, ec).string()};
  return ParseChain(text, path, &chain);
}

ConfigNode LoadScenarioTree(const std::string& path) {
  return ParseScenarioTree(ReadFile(path, "scenario file"), path);
}

}  // namespace hrisim
