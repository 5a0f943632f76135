// Typed access to YAML configuration with errors that name file:line:column and what was
// expected (the Drake style: the message carries the offending value). Lower layers parse
// their own parameters from a ConfigNode, so adding a planner or behaviour touches one file.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace hrisim {

// Bad user input: scenario files, CLI arguments, model files. The message is complete.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A YAML node and the file it came from.
struct ConfigNode {
  YAML::Node node;
  std::shared_ptr<const std::string> file;
  std::string path;  // dotted key path from the root, e.g. "agents[1].script[0]"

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
  bool AsBool() const;
  std::string AsString() const;
  std::vector<double> AsDoubles() const;

  double GetDouble(const std::string& key, double fallback) const;
  int GetInt(const std::string& key, int fallback) const;
  bool GetBool(const std::string& key, bool fallback) const;
  std::string GetString(const std::string& key, const std::string& fallback) const;
};

// Parses a YAML file; syntax errors become ConfigError with file:line:col.
ConfigNode LoadYamlFile(const std::string& path);
ConfigNode ParseYamlString(const std::string& text, const std::string& name);

}  // namespace hrisim
