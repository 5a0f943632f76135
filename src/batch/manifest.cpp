#include "batch/manifest.h"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>

#include <fmt/core.h>
#include <mujoco/mujoco.h>

#include "common/build_info.h"
#include "common/config.h"
#include "common/config_error.h"

namespace hrisim {
namespace {

std::string Str(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : ""; }

}  // namespace

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string HostName() {
  char buf[256] = "";
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

Manifest MakeManifest(const Sweep& sweep) {
  Manifest m;
  m.scenario_file = std::filesystem::absolute(sweep.file).lexically_normal().string();
  m.configuration_hash = sweep.configuration_hash;
  m.trials = sweep.trials;
  m.parameter_names = sweep.parameter_names;
  for (const SweepConfiguration& c : sweep.configurations)
    m.configurations.push_back({c.variant, c.point, c.parameters, c.resolved_yaml});
  m.hrisim_version = HrisimVersion();
  m.git_revision = HrisimGitRevision();
  m.mujoco_version = mj_versionString();
  m.host = HostName();
  return m;
}

std::string FormatManifest(const Manifest& m) {
  YAML::Emitter out;
  auto quoted = [&](const std::string& s) { out << YAML::DoubleQuoted << s; };
  out << YAML::BeginMap;
  out << YAML::Key << "hrisim_version" << YAML::Value;
  quoted(m.hrisim_version);
  out << YAML::Key << "git_revision" << YAML::Value;
  quoted(m.git_revision);
  out << YAML::Key << "mujoco_version" << YAML::Value;
  quoted(m.mujoco_version);
  out << YAML::Key << "host" << YAML::Value << m.host;
  out << YAML::Key << "start_utc" << YAML::Value << m.start_utc;
  out << YAML::Key << "end_utc" << YAML::Value << m.end_utc;
  out << YAML::Key << "complete" << YAML::Value << m.complete;
  out << YAML::Key << "scenario_file" << YAML::Value << m.scenario_file;
  out << YAML::Key << "configuration_hash" << YAML::Value;
  quoted(m.configuration_hash);
  out << YAML::Key << "shard" << YAML::Value;
  quoted(m.shard);
  out << YAML::Key << "jobs" << YAML::Value << m.jobs;
  out << YAML::Key << "trials_per_configuration" << YAML::Value << m.trials;
  out << YAML::Key << "trials_total" << YAML::Value << m.trials_total;
  out << YAML::Key << "trials_resumed" << YAML::Value << m.trials_resumed;
  out << YAML::Key << "trials_run" << YAML::Value << m.trials_run;
  out << YAML::Key << "errors" << YAML::Value << m.errors;
  if (!m.merged_from.empty()) out << YAML::Key << "merged_from" << YAML::Value << m.merged_from;
  out << YAML::Key << "parameters" << YAML::Value << YAML::Flow << m.parameter_names;
  out << YAML::Key << "configurations" << YAML::Value << YAML::BeginSeq;
  for (const ManifestConfiguration& c : m.configurations) {
    out << YAML::BeginMap;
    out << YAML::Key << "variant" << YAML::Value << c.variant;
    out << YAML::Key << "point" << YAML::Value << c.point;
    out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : c.parameters) {
      out << YAML::Key << k << YAML::Value;
      quoted(v);
    }
    out << YAML::EndMap;
    out << YAML::Key << "scenario" << YAML::Value << YAML::Load(c.resolved_yaml);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

Manifest ReadManifest(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw ConfigError(fmt::format("{}: no manifest (not an hrisim run directory?)", path));
  const ConfigNode root = LoadYamlFile(path);
  Manifest m;
  try {
    const YAML::Node& n = root.node;
    m.hrisim_version = Str(n["hrisim_version"]);
    m.git_revision = Str(n["git_revision"]);
    m.mujoco_version = Str(n["mujoco_version"]);
    m.host = Str(n["host"]);
    m.start_utc = Str(n["start_utc"]);
    m.end_utc = Str(n["end_utc"]);
    m.complete = n["complete"].as<bool>();
    m.scenario_file = Str(n["scenario_file"]);
    m.configuration_hash = Str(n["configuration_hash"]);
    m.shard = Str(n["shard"]);
    m.jobs = n["jobs"].as<int>();
    m.trials = n["trials_per_configuration"].as<int>();
    m.trials_total = n["trials_total"].as<std::size_t>();
    m.trials_resumed = n["trials_resumed"].as<std::size_t>();
    m.trials_run = n["trials_run"].as<std::size_t>();
    m.errors = n["errors"].as<std::size_t>();
    if (n["merged_from"]) m.merged_from = n["merged_from"].as<std::vector<std::string>>();
    m.parameter_names = n["parameters"].as<std::vector<std::string>>();
    for (const auto& c : n["configurations"]) {
      ManifestConfiguration mc;
      mc.variant = Str(c["variant"]);
      mc.point = c["point"].as<int>();
      for (const auto& kv : c["parameters"]) mc.parameters.emplace_back(kv.first.Scalar(), kv.second.Scalar());
      mc.resolved_yaml = YAML::Dump(c["scenario"]);
      m.configurations.push_back(std::move(mc));
    }
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: not an hrisim manifest: {}", path, e.what()));
  }
  if (m.configuration_hash.empty() || m.configurations.empty() || m.trials < 1)
    throw ConfigError(fmt::format("{}: not an hrisim manifest (no configuration hash or configurations)", path));
  return m;
}

}  // namespace hrisim
