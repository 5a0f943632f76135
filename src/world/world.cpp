#include "world/world.h"

#include "common/io.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/core.h>

#include "common/config_error.h"
#include "common/rng.h"
#include "world/mujoco_errors.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

void ReplaceAll(std::string* s, const std::string& token, const std::string& value) {
  for (std::size_t pos = s->find(token); pos != std::string::npos; pos = s->find(token, pos + value.size()))
    s->replace(pos, token.size(), value);
}

std::string StripComments(std::string xml) {
  for (std::size_t b = xml.find("<!--"); b != std::string::npos; b = xml.find("<!--", b)) {
    const std::size_t e = xml.find("-->", b);
    xml.erase(b, e == std::string::npos ? std::string::npos : e + 3 - b);
  }
  return xml;
}

// Text between <tag> and </tag> (first occurrence outside comments), or empty when absent.
std::string Section(const std::string& raw, const std::string& tag, const std::string& file) {
  const std::string xml = StripComments(raw);
  const std::size_t open = xml.find("<" + tag + ">");
  if (open == std::string::npos) return "";
  const std::size_t begin = open + tag.size() + 2;
  const std::size_t end = xml.find("</" + tag + ">", begin);
  if (end == std::string::npos) throw ConfigError(fmt::format("{}: <{}> is not closed", file, tag));
  return xml.substr(begin, end - begin);
}

// Names reach the MJCF inside attribute values; the scenario parser allows only [A-Za-z0-9_-]
// (docs/scenario-format.md#names), and this keeps any other caller from writing markup.
std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The value of attribute `name` in the element text `element` ("" when absent).
std::string Attribute(const std::string& element, const std::string& name) {
  for (std::size_t at = element.find(name); at != std::string::npos; at = element.find(name, at + 1)) {
    const bool starts = at > 0 && std::isspace(static_cast<unsigned char>(element[at - 1]));
    std::size_t p = at + name.size();
    while (p < element.size() && std::isspace(static_cast<unsigned char>(element[p]))) ++p;
    if (!starts || p >= element.size() || element[p] != '=') continue;
    ++p;
    while (p < element.size() && std::isspace(static_cast<unsigned char>(element[p]))) ++p;
    if (p >= element.size() || (element[p] != '"' && element[p] != '\'')) continue;
    const std::size_t end = element.find(element[p], p + 1);
    if (end == std::string::npos) return "";
    return element.substr(p + 1, end - p - 1);
  }
  return "";
}

// MJCF <include file="..."/> elements replaced by the children of the included file's <mujoco>
// root, each file read relative to the world file's folder as MuJoCo resolves it from a file on
// disk (the model itself is compiled from memory, where MuJoCo would look in the current
// directory instead). Every file read is appended to `sources` for the world's digest.
std::string ExpandIncludes(const std::string& xml, const fs::path& dir, const std::string& file, int depth,
                           std::vector<std::string>* included, std::string* sources) {
  std::string out = StripComments(xml);
  if (out.find("<include") == std::string::npos) return xml;  // as written: MuJoCo's line numbers stay right
  for (std::size_t at = out.find("<include"); at != std::string::npos; at = out.find("<include", at)) {
    const std::size_t end = out.find('>', at);
    if (end == std::string::npos) throw ConfigError(fmt::format("{}: <include> is not closed", file));
    const std::string element = out.substr(at, end + 1 - at);
    const std::string name = Attribute(element, "file");
    if (name.empty()) throw ConfigError(fmt::format("{}: <include> needs a file attribute", file));
    if (depth >= 8) throw ConfigError(fmt::format("{}: <include> nested more than 8 files deep", file));
    const std::string path = (dir / name).lexically_normal().string();
    for (const std::string& seen : *included)
      if (seen == path) throw ConfigError(fmt::format("{}: '{}' is included more than once", file, path));
    included->push_back(path);
    const std::string text = ReadFile(path, "included MJCF file");
    *sources += path + "\n" + text + "\x1e";
    const std::string body = StripComments(text);
    const std::size_t open = body.find("<mujoco");
    const std::size_t open_end = open == std::string::npos ? open : body.find('>', open);
    const std::size_t close = body.rfind("</mujoco>");
    if (open_end == std::string::npos || close == std::string::npos || close < open_end)
      throw ConfigError(fmt::format("{}: included file '{}' has no <mujoco> ... </mujoco> root", file, path));
    const std::string inner =
        ExpandIncludes(body.substr(open_end + 1, close - open_end - 1), dir, path, depth + 1, included, sources);
    out.replace(at, end + 1 - at, inner);
    at += inner.size();
  }
  return out;
}

std::string Num(double v) { return fmt::format("{:.17g}", v); }  // round-trips exactly

// Fills a model template (models/agents/*.xml, models/items/*.xml): $NAME, $X, $Y, $Z, $YAW...
std::string FillTemplate(const std::string& path, const std::string& what,
                         const std::vector<std::pair<std::string, std::string>>& tokens, std::string* sources) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    std::string known;
    const fs::path dir = fs::path(path).parent_path();
    if (fs::is_directory(dir, ec))
      for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().extension() == ".xml") known += (known.empty() ? "" : ", ") + e.path().stem().string();
    throw ConfigError(fmt::format("{}: no such {} model; known: {}", path, what, known));
  }
  std::string text = ReadFile(path, what + " model");
  *sources += path + "\n" + text + "\x1e";
  // In the given order: $NAME before $X (so "$NAME_x" stays whole), $YAW before $Y.
  for (const auto& [token, value] : tokens) ReplaceAll(&text, token, value);
  return text;
}

double YawFromQuat(const mjtNum* q) {
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

int Require(const mjModel* m, mjtObj type, const std::string& name, const std::string& what, const std::string& file) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw ConfigError(fmt::format("{}: model has no {} named '{}'", file, what, name));
  return id;
}

// MuJoCo 2.2.2's buffers are fixed when mjData is made (the XML reference's <size>: nstack in
// mjtNums, nconmax contacts): mj_collision puts its broad-phase pair list on the stack, up to
// nbody·(nbody − 1)/2 entries, and every person's capsule lists its floor contact, so a world of
// thousands of people overflows the stack a world file sizes for tens ("Stack overflow" at 2,000
// people). With more than kManyBodies bodies spliced in, a second <size> (MJCF merges repeated
// ones, the later winning) gives the stack twice the pair list on top of the file's own and room
// for four contacts per body; smaller worlds keep the file's sizes untouched.
constexpr std::size_t kManyBodies = 300;

std::string LargeWorldSize(const std::string& xml, std::size_t spliced_bodies) {
  if (spliced_bodies <= kManyBodies) return "";
  auto attribute = [&](const std::string& name, long long fallback) {
    const std::size_t size_at = xml.find("<size");
    if (size_at == std::string::npos) return fallback;
    const std::size_t end = xml.find('>', size_at);
    const std::size_t at = xml.find(name + "=\"", size_at);
    if (at == std::string::npos || at > end) return fallback;
    return std::atoll(xml.c_str() + at + name.size() + 2);
  };
  const long long n = static_cast<long long>(spliced_bodies) + 64;  // the world's own bodies, generously
  const long long nstack = attribute("nstack", 300000) + n * (n - 1);
  const long long nconmax = std::max(attribute("nconmax", 150), 300 + 4 * n);
  return fmt::format("  <size nstack=\"{}\" nconmax=\"{}\"/>\n", nstack, nconmax);
}

}  // namespace

ModelPtr LoadMjcfString(const std::string& xml, const std::string& name) {
  InstallMujocoHandlers();
  // mjVFS is large in 2.2.2 (fixed arrays), so it lives on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* vname = "hrisim_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), vname, static_cast<int>(xml.size())) != 0)
    throw ConfigError(fmt::format("{}: cannot stage the model in memory", name));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), vname)], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(vname, vfs.get(), error, sizeof(error));
  } catch (const MujocoError& e) {
    mj_deleteVFS(vfs.get());
    throw ConfigError(fmt::format("{}: {}", name, e.what()));
  }
  mj_deleteVFS(vfs.get());
  if (!m) throw ConfigError(fmt::format("{}: MJCF error: {}", name, error));
  return ModelPtr(m);
}

std::shared_ptr<const World> WorldCache::Find(const std::string& key) const {
  auto it = worlds_.find(key);
  return it == worlds_.end() ? nullptr : it->second;
}

void WorldCache::Add(const std::string& key, std::shared_ptr<const World> world) { worlds_[key] = std::move(world); }

std::shared_ptr<const World> World::Load(const WorldConfig& config, WorldCache* cache) {
  InstallMujocoHandlers();
  std::shared_ptr<World> w(new World());
  w->config_ = config;
  const std::string& file = config.world_file;
  const std::string raw = ReadFile(file, "world file");
  std::string sources = file + "\n" + raw + "\x1e";
  std::vector<std::string> included;
  std::string xml = ExpandIncludes(raw, fs::path(file).parent_path(), file, 0, &included, &sources);

  std::string bodies, actuators;
  for (const AgentPlacement& a : config.agents) {
    const std::string path = config.models_dir + "/agents/" + a.model + ".xml";
    const std::string text = FillTemplate(path, "agent",
                                          {{"$NAME", XmlEscape(a.name)},
                                           {"$YAW", Num(a.start.yaw_rad)},
                                           {"$X", Num(a.start.x_m)},
                                           {"$Y", Num(a.start.y_m)},
                                           {"$RADIUS", Num(a.radius_m)},
                                           {"$GAP", a.blocks_physically ? "0" : "10"}},
                                          &sources);
    bodies += Section(text, "worldbody", path);
    actuators += Section(text, "actuator", path);
  }
  for (const ItemPlacement& it : config.items) {
    const std::string path = config.models_dir + "/items/" + it.kind + ".xml";
    const std::string text = FillTemplate(path, "item",
                                          {{"$NAME", XmlEscape(it.name)},
                                           {"$YAW", Num(it.yaw_rad)},
                                           {"$X", Num(it.position_m.x())},
                                           {"$Y", Num(it.position_m.y())},
                                           {"$Z", Num(it.z_m)}},
                                          &sources);
    bodies += Section(text, "worldbody", path);
  }

  const std::size_t body_at = xml.rfind("</worldbody>");
  if (body_at == std::string::npos) throw ConfigError(fmt::format("{}: no <worldbody> section", file));
  xml.insert(body_at, bodies);
  if (!actuators.empty()) {
    const std::size_t end_at = xml.rfind("</mujoco>");
    if (end_at == std::string::npos) throw ConfigError(fmt::format("{}: no closing </mujoco>", file));
    xml.insert(end_at, "<actuator>" + actuators + "</actuator>\n");
  }
  if (const std::string size = LargeWorldSize(xml, config.agents.size() + config.items.size()); !size.empty()) {
    const std::size_t end_at = xml.rfind("</mujoco>");
    if (end_at == std::string::npos) throw ConfigError(fmt::format("{}: no closing </mujoco>", file));
    xml.insert(end_at, size);
  }
  w->mjcf_ = xml;
  w->source_digest_ = fmt::format("{:016x}", Fnv1a64(sources));

  // Everything the compiled World depends on besides the text: what its config says directly.
  std::string key;
  if (cache) {
    // model and implicitfast compile to the same mjModel (the file's integrator, -1 here).
    key = fmt::format("{}\n{}\n{:.17g}\n{}\n", config.world_file, config.models_dir, config.timestep_s,
                      MujocoIntegrator(config.integrator).value_or(-1));
    for (const AgentPlacement& a : config.agents)
      key += fmt::format("{}|{:.17g}|{:.17g};", a.model, a.radius_m, a.start.yaw_rad);
    key += w->source_digest_ + "\n" + xml;
    if (auto shared = cache->Find(key)) return shared;
  }

  mjModel* m = LoadMjcfString(xml, file + " (with the scenario's agents and items spliced in)").release();
  w->m_ = m;
  m->opt.timestep = config.timestep_s;
  if (const std::optional<int> integrator = MujocoIntegrator(config.integrator)) m->opt.integrator = *integrator;

  // Resolve every agent's MuJoCo indices now, so a trial never looks up a name.
  for (const AgentPlacement& a : config.agents) {
    AgentHandle h;
    h.name = a.name;
    h.body_id = Require(m, mjOBJ_BODY, a.name, "body", file);
    if (m->body_mocapid[h.body_id] >= 0) {
      h.kind = BodyKind::kKinematic;
      h.mocap_id = m->body_mocapid[h.body_id];
      h.radius_m = a.radius_m;
    } else if (mj_name2id(m, mjOBJ_ACTUATOR, (a.name + "_wheel_left").c_str()) >= 0) {
      h.kind = BodyKind::kDiffDrive;
      const int root = Require(m, mjOBJ_JOINT, a.name + "_root", "joint", file);
      h.qpos_adr = m->jnt_qposadr[root];
      h.qvel_adr = m->jnt_dofadr[root];
      h.act_left = Require(m, mjOBJ_ACTUATOR, a.name + "_wheel_left", "actuator", file);
      h.act_right = Require(m, mjOBJ_ACTUATOR, a.name + "_wheel_right", "actuator", file);
      const int wheel = Require(m, mjOBJ_GEOM, a.name + "_wheel_left", "geom", file);
      h.wheel_radius_m = m->geom_size[3 * wheel];
      const int bl = Require(m, mjOBJ_BODY, a.name + "_wheel_left", "body", file);
      const int br = Require(m, mjOBJ_BODY, a.name + "_wheel_right", "body", file);
      h.wheel_track_m = std::abs(m->body_pos[3 * bl + 1] - m->body_pos[3 * br + 1]);
      h.radius_m = m->geom_size[3 * Require(m, mjOBJ_GEOM, a.name + "_base", "geom", file)];
    } else if (mj_name2id(m, mjOBJ_ACTUATOR, (a.name + "_x").c_str()) >= 0) {
      h.kind = BodyKind::kPlanar;
      const int jx = Require(m, mjOBJ_JOINT, a.name + "_x", "joint", file);
      h.qpos_adr = m->jnt_qposadr[jx];
      h.qvel_adr = m->jnt_dofadr[jx];
      h.act_x = Require(m, mjOBJ_ACTUATOR, a.name + "_x", "actuator", file);
      h.act_y = Require(m, mjOBJ_ACTUATOR, a.name + "_y", "actuator", file);
      h.act_yaw = Require(m, mjOBJ_ACTUATOR, a.name + "_yaw", "actuator", file);
      // The slide axes stay world-aligned, so the start yaw goes into the hinge's qpos0.
      m->qpos0[h.qpos_adr + 2] = a.start.yaw_rad;
      h.planar_origin_m = {m->body_pos[3 * h.body_id], m->body_pos[3 * h.body_id + 1]};
      h.radius_m = m->geom_size[3 * Require(m, mjOBJ_GEOM, a.name + "_base", "geom", file)];
    } else {
      throw ConfigError(
          fmt::format("{}: agent '{}' (model '{}') is neither mocap, wheeled (actuator {}_wheel_left) "
                      "nor planar (actuator {}_x)",
                      file, a.name, a.model, a.name, a.name));
    }
    w->agents_.push_back(h);
  }
  for (const ItemPlacement& it : config.items) {
    ItemHandle h;
    h.name = it.name;
    h.kind = it.kind;
    h.body_id = Require(m, mjOBJ_BODY, it.name, "body", file);
    const int jnt = m->body_jntadr[h.body_id];
    if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE)
      throw ConfigError(fmt::format("{}: item '{}' must be a body with a free joint", file, it.name));
    h.qpos_adr = m->jnt_qposadr[jnt];
    h.qvel_adr = m->jnt_dofadr[jnt];
    w->items_.push_back(h);
  }

  w->geom_agent_.assign(m->ngeom, -1);
  for (int g = 0; g < m->ngeom; ++g) {
    const int root = m->body_rootid[m->geom_bodyid[g]];
    for (std::size_t i = 0; i < w->agents_.size(); ++i)
      if (w->agents_[i].body_id == root) w->geom_agent_[g] = static_cast<int>(i);
    for (const ItemHandle& it : w->items_)
      if (it.body_id == root) w->geom_agent_[g] = -2;
  }
  if (cache) cache->Add(key, w);
  return w;
}

World::~World() {
  if (m_) mj_deleteModel(m_);
}

int World::FindAgent(const std::string& name) const {
  for (std::size_t i = 0; i < agents_.size(); ++i)
    if (agents_[i].name == name) return static_cast<int>(i);
  return -1;
}

int World::FindItem(const std::string& name) const {
  for (std::size_t i = 0; i < items_.size(); ++i)
    if (items_[i].name == name) return static_cast<int>(i);
  return -1;
}

bool World::HasSite(const std::string& name) const { return mj_name2id(m_, mjOBJ_SITE, name.c_str()) >= 0; }

std::vector<std::string> World::SiteNames() const {
  std::vector<std::string> names;
  for (int i = 0; i < m_->nsite; ++i)
    names.emplace_back(mj_id2name(m_, mjOBJ_SITE, i) ? mj_id2name(m_, mjOBJ_SITE, i) : "");
  return names;
}

Pose2 World::SitePose(const std::string& name) const {
  const int id = mj_name2id(m_, mjOBJ_SITE, name.c_str());
  if (id < 0) {
    std::string known;
    for (const auto& n : SiteNames()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError(fmt::format("{}: no site named '{}'; sites: {}", config_.world_file, name, known));
  }
  // World sites are children of the world body, so their model pose is their world pose.
  return {m_->site_pos[3 * id], m_->site_pos[3 * id + 1], YawFromQuat(m_->site_quat + 4 * id)};
}

double World::SiteHeight(const std::string& name) const {
  SitePose(name);  // throws with the list of sites when absent
  return m_->site_pos[3 * mj_name2id(m_, mjOBJ_SITE, name.c_str()) + 2];
}

Pose2 ReadAgentPose(const AgentHandle& a, const mjData* d) {
  switch (a.kind) {
    case BodyKind::kDiffDrive: {
      const mjtNum* q = d->qpos + a.qpos_adr;
      return {q[0], q[1], YawFromQuat(q + 3)};
    }
    case BodyKind::kPlanar: {
      const mjtNum* q = d->qpos + a.qpos_adr;
      return {a.planar_origin_m.x() + q[0], a.planar_origin_m.y() + q[1], WrapAngle(q[2])};
    }
    case BodyKind::kKinematic:
      return {d->mocap_pos[3 * a.mocap_id], d->mocap_pos[3 * a.mocap_id + 1],
              YawFromQuat(d->mocap_quat + 4 * a.mocap_id)};
  }
  return {};
}

void CommandBaseVelocity(const AgentHandle& a, mjData* d, double v_mps, double omega_radps) {
  if (a.kind == BodyKind::kDiffDrive) {
    const double half_track = 0.5 * a.wheel_track_m;
    d->ctrl[a.act_left] = (v_mps - omega_radps * half_track) / a.wheel_radius_m;
    d->ctrl[a.act_right] = (v_mps + omega_radps * half_track) / a.wheel_radius_m;
  } else if (a.kind == BodyKind::kPlanar) {
    const double yaw = d->qpos[a.qpos_adr + 2];
    d->ctrl[a.act_x] = v_mps * std::cos(yaw);
    d->ctrl[a.act_y] = v_mps * std::sin(yaw);
    d->ctrl[a.act_yaw] = omega_radps;
  }
}

void SetMocapPose(const AgentHandle& a, mjData* d, const Pose2& pose) {
  mjtNum* p = d->mocap_pos + 3 * a.mocap_id;
  mjtNum* q = d->mocap_quat + 4 * a.mocap_id;
  p[0] = pose.x_m;
  p[1] = pose.y_m;
  q[0] = std::cos(0.5 * pose.yaw_rad);
  q[1] = 0.0;
  q[2] = 0.0;
  q[3] = std::sin(0.5 * pose.yaw_rad);
}

}  // namespace hrisim
