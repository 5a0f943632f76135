// Typed access to YAML configuration with errors that name file:line:column and what was
// expected (the Drake style: the message carries the offending value). Lower layers parse
// their own parameters from a ConfigNode, so adding a planner or behaviour touches one file.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/config_error.h"

namespace hrisim {

inline constexpr std::size_t kMaxNameLength = 64;
// True when `name` is a valid name (see ConfigNode::AsName).
bool IsValidName(const std::string& name);
// "WHAT 'NAME' must be 1 to 64 characters from ...": the message of a name that breaks the rule.
std::string NameRuleMessage(const std::string& what, const std::string& name);

// `text` for a one-line message: control characters (an ANSI escape, a newline) as \xNN, so a
// name from a file or the command line cannot reach the terminal raw; at most `max_chars`.
std::string Printable(const std::string& text, std::size_t max_chars = 80);

// Decimal digits only, 0 to 2^64 − 1 (seeds, in files and on the command line alike); false
// for anything else, a sign included.
bool ParseUint64Text(const std::string& text, uint64_t* value);

// Where the parts of a tree built from several files came from (a scenario that `extends:`
// another, docs/scenario-format.md#extends): subtrees, by node identity (YAML::Node::is), each
// with the file that wrote it. A node not listed has its parent's file.
struct YamlOrigins {
  std::vector<std::pair<YAML::Node, std::shared_ptr<const std::string>>> subtrees;
  // The file of `n`, or null when it is not the root of a listed subtree.
  std::shared_ptr<const std::string> Find(const YAML::Node& n) const;
};

// A YAML node and the file it came from.
struct ConfigNode {
  YAML::Node node;
  std::shared_ptr<const std::string> file;
  std::string path;  // dotted key path from the root, e.g. "agents[1].script[0]"
  // Null for a tree from one file; shared by every node of a tree built from several.
  std::shared_ptr<YamlOrigins> origins = nullptr;

  // `n`, a node inside this one, with the file that wrote it and `child_path`.
  ConfigNode Child(const YAML::Node& n, std::string child_path) const;
  // Notes that `n` (now in this tree) came from `from`; makes the table when there is none.
  void NoteOrigin(const YAML::Node& n, std::shared_ptr<const std::string> from);

  // "file:line:col" of this node (yaml-cpp marks are 0-based; we print 1-based).
  std::string Where() const;
  [[noreturn]] void Fail(const std::string& what) const;

  bool Has(const std::string& key) const;
  // Required child: fails naming the key and this node's place when missing.
  ConfigNode operator[](const std::string& key) const;
  ConfigNode At(std::size_t index) const;
  std::size_t size() const { return node.size(); }
  bool IsMap() const { return node.IsMap(); }
  bool IsSequence() const { return node.IsSequence(); }
  bool IsScalar() const { return node.IsScalar(); }

  // Fails on any key not in `allowed`, listing the allowed ones.
  void CheckKeys(const std::vector<std::string>& allowed) const;

  double AsDouble() const;
  int AsInt() const;
  uint64_t AsUint64() const;  // seeds: 0 … 2^64 − 1, as --seed takes them
  bool AsBool() const;
  std::string AsString() const;
  // A name that ends up in file names, CSV headers, MJCF and dotted override paths: 1 to
  // kMaxNameLength characters from [A-Za-z0-9_-] (docs/scenario-format.md "Names"). `what`
  // says which name ("agent name", "variant name", ...).
  std::string AsName(const std::string& what) const;
  std::vector<double> AsDoubles() const;

  double GetDouble(const std::string& key, double fallback) const;
  int GetInt(const std::string& key, int fallback) const;
  bool GetBool(const std::string& key, bool fallback) const;
  std::string GetString(const std::string& key, const std::string& fallback) const;
};

// Limits every YAML text is held to before yaml-cpp builds its tree (docs/scenario-format.md
// "YAML"): nesting depth; the nodes that aliases stand for, each alias counted as everything
// below its anchor (a chain of aliases doubles at every step); and all nodes, scalars, lists
// and maps with the aliases expanded (a 10,000-person file written out is about 200,000). A
// repeated key in a map is an error, not "the first one wins".
inline constexpr int kMaxYamlDepth = 64;
inline constexpr std::size_t kMaxYamlAliasNodes = 100000;
inline constexpr std::size_t kMaxYamlNodes = 2000000;

// Parses a YAML file; syntax errors, repeated keys and the limits above become ConfigError
// with file:line:col.
ConfigNode LoadYamlFile(const std::string& path);
ConfigNode ParseYamlString(const std::string& text, const std::string& name);

}  // namespace hrisim
