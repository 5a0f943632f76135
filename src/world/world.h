// The world: one MJCF room with the scenario's agents and items spliced in, compiled once and
// shared read-only by every trial (the mjModel rule); each trial owns its mjData.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/types.h"
#include "world/integrator.h"

namespace hrisim {

// How an agent's body is driven in MuJoCo; derived from which joints/actuators its model has.
enum class BodyKind {
  kDiffDrive,  // free base, two wheel velocity servos (models/agents/b21.xml)
  kPlanar,     // slide x, slide y, hinge yaw velocity servos (b21_planar.xml)
  kKinematic,  // mocap body following its script exactly (human.xml)
};

struct AgentPlacement {
  std::string name;
  std::string model = "b21";  // file models/agents/<model>.xml
  Pose2 start;
  double radius_m = 0.25;          // used by kinematic (human) models; robots take it from their base geom
  bool blocks_physically = false;  // humans: push the robot (gap 0) instead of counting only
};

struct ItemPlacement {
  std::string name;
  std::string kind;  // file models/items/<kind>.xml
  Vec2 position_m;
  double z_m = 0.0;  // bottom of the item
  double yaw_rad = 0.0;
};

struct WorldConfig {
  std::string world_file;  // MJCF of the room
  std::string models_dir;  // folder with agents/ and items/ templates
  std::vector<AgentPlacement> agents;
  std::vector<ItemPlacement> items;
  double timestep_s = 0.002;
  // euler, rk4, implicit: set as the model's opt.integrator; model and implicitfast keep the
  // world file's (implicitfast is PhysicsStepper's own, world/integrator.h).
  Integrator integrator = Integrator::kModel;
};

// Resolved MuJoCo indices of one agent.
struct AgentHandle {
  std::string name;
  BodyKind kind = BodyKind::kDiffDrive;
  int body_id = -1;
  int mocap_id = -1;
  int qpos_adr = -1;  // free joint (diff drive) or slide x (planar)
  int qvel_adr = -1;
  int act_left = -1, act_right = -1;         // diff drive wheel servos
  int act_x = -1, act_y = -1, act_yaw = -1;  // planar servos
  Vec2 planar_origin_m = Vec2::Zero();       // planar: slide joints measure from the body's model position
  double radius_m = 0.0;                     // footprint radius
  double wheel_radius_m = 0.0;               // diff drive
  double wheel_track_m = 0.0;                // distance between the wheels
};

struct ItemHandle {
  std::string name;
  std::string kind;
  int body_id = -1;
  int qpos_adr = -1;  // free joint
  int qvel_adr = -1;
};

class WorldCache;

class World {
 public:
  // Throws ConfigError naming the file and what is missing or malformed. With a cache, a
  // configuration that composes the same model as an earlier one shares its compiled World
  // (a sweep over controller parameters compiles its world once, not once per point).
  static std::shared_ptr<const World> Load(const WorldConfig& config, WorldCache* cache = nullptr);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return m_; }
  const WorldConfig& config() const { return config_; }
  const std::vector<AgentHandle>& agents() const { return agents_; }
  const std::vector<ItemHandle>& items() const { return items_; }
  // Index of the agent owning each geom, -1 for static geometry, -2 for items.
  const std::vector<int>& geom_agent() const { return geom_agent_; }
  double timestep_s() const { return m_->opt.timestep; }

  int FindAgent(const std::string& name) const;  // -1 if absent
  int FindItem(const std::string& name) const;   // -1 if absent
  // Site pose on the floor plane; throws ConfigError naming the world file when absent.
  bool HasSite(const std::string& name) const;
  Pose2 SitePose(const std::string& name) const;
  double SiteHeight(const std::string& name) const;
  std::vector<std::string> SiteNames() const;

  // Composed MJCF text (for debugging: `hrisim validate --dump-mjcf`).
  const std::string& mjcf() const { return mjcf_; }
  // 16 hex digits (FNV-1a 64) over the bytes of every file the model was composed from (the
  // world file, its <include>s, the agent and item templates): part of a sweep's configuration
  // hash, so --resume notices an edited model (docs/architecture.md "Configuration hash").
  const std::string& source_digest() const { return source_digest_; }

 private:
  World() = default;
  mjModel* m_ = nullptr;
  WorldConfig config_;
  std::string mjcf_;
  std::string source_digest_;
  std::vector<AgentHandle> agents_;
  std::vector<ItemHandle> items_;
  std::vector<int> geom_agent_;
};

// Compiled worlds by what they were composed from; not thread-safe (used while loading).
class WorldCache {
 public:
  std::shared_ptr<const World> Find(const std::string& key) const;
  void Add(const std::string& key, std::shared_ptr<const World> world);

 private:
  std::unordered_map<std::string, std::shared_ptr<const World>> worlds_;
};

// State access for one agent in one trial.
Pose2 ReadAgentPose(const AgentHandle& agent, const mjData* d);
// Diff drive / planar: body-frame forward speed and yaw rate, turned into servo targets.
void CommandBaseVelocity(const AgentHandle& agent, mjData* d, double v_mps, double omega_radps);
// Kinematic: places the mocap body.
void SetMocapPose(const AgentHandle& agent, mjData* d, const Pose2& pose);

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
// Compiles MJCF text from memory (mjVFS); throws ConfigError "name: MJCF error: ..." .
ModelPtr LoadMjcfString(const std::string& xml, const std::string& name);

}  // namespace hrisim
