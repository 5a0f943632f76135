#include "common/config.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <fmt/core.h>

#include "common/config_error.h"
#include "common/io.h"

namespace hrisim {
namespace {

std::string Describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return fmt::format("'{}'", Printable(n.Scalar()));
  if (n.IsSequence()) return "a list";
  return "a map";
}

std::string Position(const std::string& name, const YAML::Mark& mark) {
  return fmt::format("{}:{}:{}", name, mark.line + 1, mark.column + 1);
}

// A pass over the parser's events before yaml-cpp builds its tree: it holds the text to the
// limits of config.h (depth, nodes after alias expansion) and refuses repeated keys, which
// yaml-cpp accepts and then silently reads the first of.
class YamlGuard : public YAML::EventHandler {
 public:
  explicit YamlGuard(const std::string& name) : name_(name) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { Leaf(mark, anchor, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    auto it = sizes_.find(anchor);
    const std::size_t nodes = it == sizes_.end() ? 1 : it->second;
    aliased_ = std::min(aliased_ + nodes, kMaxYamlAliasNodes + 1);
    if (aliased_ > kMaxYamlAliasNodes)
      Fail(mark, fmt::format("more than {} YAML nodes from aliases (an alias chain?)", kMaxYamlAliasNodes));
    Add(mark, nodes, nullptr);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    Leaf(mark, anchor, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(mark, anchor, false);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(mark, anchor, true);
  }
  void OnMapEnd() override { Close(); }

 private:
  struct Frame {
    YAML::Mark mark;
    YAML::anchor_t anchor = 0;
    bool is_map = false;
    std::size_t children = 0;  // events directly inside: in a map, even = key, odd = value
    std::size_t nodes = 1;     // this node and everything below it, aliases expanded
    std::set<std::string> keys;
  };

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& what) const {
    throw ConfigError(fmt::format("{}: {}", Position(name_, mark), what));
  }

  void Leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* scalar) {
    if (anchor) sizes_[anchor] = 1;
    Add(mark, 1, scalar);
  }

  // A finished child of the innermost open node (or the document itself).
  void Add(const YAML::Mark& mark, std::size_t nodes, const std::string* scalar) {
    if (stack_.empty()) {
      Count(mark, nodes);
      return;
    }
    Frame& f = stack_.back();
    if (f.is_map && f.children % 2 == 0) {
      // Every key hrisim reads is text; a null or alias key would reach the readers as a
      // conversion error instead of a message.
      if (!scalar) Fail(mark, "a map key must be plain text, not null or an alias");
      if (!f.keys.insert(*scalar).second)
        Fail(mark, fmt::format("key '{}' is repeated in this map (YAML keys must be unique)", *scalar));
    }
    ++f.children;
    f.nodes = std::min(f.nodes + nodes, kMaxYamlNodes + 1);
    Count(mark, nodes);
  }

  void Count(const YAML::Mark& mark, std::size_t nodes) {
    total_ = std::min(total_ + nodes, kMaxYamlNodes + 1);
    if (total_ > kMaxYamlNodes) Fail(mark, fmt::format("more than {} YAML nodes in all", kMaxYamlNodes));
  }

  void Open(const YAML::Mark& mark, YAML::anchor_t anchor, bool is_map) {
    if (static_cast<int>(stack_.size()) >= kMaxYamlDepth)
      Fail(mark, fmt::format("nested more than {} levels deep", kMaxYamlDepth));
    if (!stack_.empty()) {
      Frame& parent = stack_.back();
      if (parent.is_map && parent.children % 2 == 0) Fail(mark, "a map key must be plain text, not a list or a map");
      ++parent.children;
    }
    Count(mark, 1);  // the list or map itself
    Frame f;
    f.mark = mark;
    f.anchor = anchor;
    f.is_map = is_map;
    stack_.push_back(std::move(f));
  }

  void Close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.anchor) sizes_[f.anchor] = f.nodes;
    if (stack_.empty()) return;
    // Counted already: the container's own node when it opened, its children one by one.
    stack_.back().nodes = std::min(stack_.back().nodes + f.nodes, kMaxYamlNodes + 1);
  }

  const std::string& name_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, std::size_t> sizes_;
  std::size_t total_ = 0;    // every node, aliases expanded
  std::size_t aliased_ = 0;  // the nodes aliases stand for
};

}  // namespace

bool IsValidName(const std::string& name) {
  return !name.empty() && name.size() <= kMaxNameLength && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::shared_ptr<const std::string> YamlOrigins::Find(const YAML::Node& n) const {
  if (!n.IsDefined()) return nullptr;
  // The latest note wins: a subtree noted again (an override) has the overriding file.
  for (auto it = subtrees.rbegin(); it != subtrees.rend(); ++it)
    if (n.is(it->first)) return it->second;
  return nullptr;
}

ConfigNode ConfigNode::Child(const YAML::Node& n, std::string child_path) const {
  std::shared_ptr<const std::string> from = origins ? origins->Find(n) : nullptr;
  return {n, from ? from : file, std::move(child_path), origins};
}

void ConfigNode::NoteOrigin(const YAML::Node& n, std::shared_ptr<const std::string> from) {
  if (!origins) origins = std::make_shared<YamlOrigins>();
  origins->subtrees.emplace_back(n, std::move(from));
}

std::string ConfigNode::Where() const {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return *file;
  return fmt::format("{}:{}:{}", *file, mark.line + 1, mark.column + 1);
}

void ConfigNode::Fail(const std::string& what) const {
  const std::string at = path.empty() ? "" : fmt::format(" (at {})", path);
  throw ConfigError(fmt::format("{}: {}{}", Where(), what, at));
}

bool ConfigNode::Has(const std::string& key) const {
  return node.IsMap() && node[key].IsDefined() && !node[key].IsNull();
}

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (!node.IsMap()) Fail(fmt::format("expected a map with key '{}', found {}", key, Describe(node)));
  if (!Has(key)) Fail(fmt::format("missing required key '{}'", key));
  return Child(node[key], path.empty() ? key : path + "." + key);
}

ConfigNode ConfigNode::At(std::size_t index) const {
  if (!node.IsSequence() || index >= node.size()) Fail(fmt::format("expected a list with an element {}", index));
  return Child(node[index], fmt::format("{}[{}]", path, index));
}

void ConfigNode::CheckKeys(const std::vector<std::string>& allowed) const {
  if (!node.IsMap()) Fail(fmt::format("expected a map, found {}", Describe(node)));
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (known) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    // A key added by an override has no place of its own; its value has the override's.
    const YAML::Node& at = kv.first.Mark().line >= 0 ? kv.first : kv.second;
    Child(at, path).Fail(fmt::format("unknown key '{}'; expected one of: {}", key, list));
  }
}

double ConfigNode::AsDouble() const {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !std::isfinite(v))
    Fail(fmt::format("expected a number, found {}", Describe(node)));
  return v;
}

int ConfigNode::AsInt() const {
  long long v = 0;
  if (!node.IsScalar() || !YAML::convert<long long>::decode(node, v) || v < INT32_MIN || v > INT32_MAX)
    Fail(fmt::format("expected an integer, found {}", Describe(node)));
  return static_cast<int>(v);
}

std::string Printable(const std::string& text, std::size_t max_chars) {
  std::string shown;
  for (char c : text.substr(0, max_chars))
    shown += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
                 ? fmt::format("\\x{:02x}", static_cast<unsigned>(static_cast<unsigned char>(c)))
                 : std::string(1, c);
  return shown;
}

bool ParseUint64Text(const std::string& text, uint64_t* value) {
  uint64_t v = 0;
  bool ok = !text.empty() && text.size() <= 20;
  for (std::size_t i = 0; ok && i < text.size(); ++i) {
    const char c = text[i];
    const uint64_t d = static_cast<uint64_t>(c - '0');
    ok = c >= '0' && c <= '9' && v <= (std::numeric_limits<uint64_t>::max() - d) / 10;
    v = v * 10 + d;
  }
  if (ok) *value = v;
  return ok;
}

uint64_t ConfigNode::AsUint64() const {
  uint64_t v = 0;
  if (!ParseUint64Text(node.IsScalar() ? node.Scalar() : "", &v))
    Fail(fmt::format("expected an integer from 0 to {}, found {}", std::numeric_limits<uint64_t>::max(),
                     Describe(node)));
  return v;
}

bool ConfigNode::AsBool() const {
  bool v = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v))
    Fail(fmt::format("expected true or false, found {}", Describe(node)));
  return v;
}

std::string ConfigNode::AsString() const {
  if (!node.IsScalar()) Fail(fmt::format("expected a string, found {}", Describe(node)));
  return node.Scalar();
}

std::string NameRuleMessage(const std::string& what, const std::string& name) {
  return fmt::format(
      "{} '{}' must be 1 to {} characters from A-Z, a-z, 0-9, '_' and '-' (it names columns, files and model bodies; "
      "docs/scenario-format.md#names)",
      what, Printable(name), kMaxNameLength);
}

std::string ConfigNode::AsName(const std::string& what) const {
  const std::string name = AsString();
  if (!IsValidName(name)) Fail(NameRuleMessage(what, name));
  return name;
}

std::vector<double> ConfigNode::AsDoubles() const {
  if (!node.IsSequence()) Fail(fmt::format("expected a list of numbers, found {}", Describe(node)));
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(At(i).AsDouble());
  return out;
}

double ConfigNode::GetDouble(const std::string& key, double fallback) const {
  return Has(key) ? (*this)[key].AsDouble() : fallback;
}
int ConfigNode::GetInt(const std::string& key, int fallback) const {
  return Has(key) ? (*this)[key].AsInt() : fallback;
}
bool ConfigNode::GetBool(const std::string& key, bool fallback) const {
  return Has(key) ? (*this)[key].AsBool() : fallback;
}
std::string ConfigNode::GetString(const std::string& key, const std::string& fallback) const {
  return Has(key) ? (*this)[key].AsString() : fallback;
}

ConfigNode ParseYamlString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    YamlGuard guard(name);
    try {
      parser.HandleNextDocument(guard);
    } catch (const ConfigError&) {
      // The guard sees events as the parser makes them, so on broken text it may object to a
      // half-read structure: a syntax error, when there is one, is the better message.
      try {
        YAML::Load(text);
      } catch (const YAML::DeepRecursion&) {
      } catch (const YAML::ParserException&) {
        throw;
      }
      throw;
    }
    return {YAML::Load(text), file, ""};
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}:{}:{}: invalid YAML: {}", name, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
}

ConfigNode LoadYamlFile(const std::string& path) { return ParseYamlString(ReadFile(path, "YAML file"), path); }

}  // namespace hrisim
