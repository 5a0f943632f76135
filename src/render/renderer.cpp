#include "render/renderer.h"

#include "common/io.h"

#include <GL/osmesa.h>
#include <fmt/format.h>
#include <lodepng.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace hrisim {
namespace {

// Enough for any world plus long overlay polylines; overlays beyond this are dropped.
constexpr int kMaxSceneGeoms = 20000;
// Site group where worlds put location markers; hidden so they don't clutter images.
constexpr int kMarkerSiteGroup = 3;
// Geom group the renderer's model copy moves hidden geoms to (agents drawn as figures, the
// floor on a transparent background); no world uses it.
constexpr int kHiddenGeomGroup = 5;
// Overlays float this high above the floor so they aren't z-fighting with it.
constexpr double kOverlayHeight_m = 0.01;
// Overlay line width in pixels at 640 px image width (scaled with image width).
constexpr double kOverlayLineWidth_px = 3.0;
// Dashes and the gaps between them, in pixels at 640 px image width.
constexpr double kDash_px = 7.0;
// Free space around the world in the top view.
constexpr double kTopMargin = 1.05;
// The orthographic top view: the camera sits so high that a point at the scene's top, at the
// picture's corner, lands at most this far from where a true orthographic projection puts it
// (docs/renders.md#top-view).
constexpr double kMaxParallax_px = 0.5;
// Tallest agent the top view must show (a person is 1.75 m, a B21 1.1 m).
constexpr double kAgentTop_m = 2.0;
// On a white or transparent background, static geometry is darkened to at most this luminance.
constexpr float kMaxStaticLuminance = 0.6f;
// Items sit on a disc of their colour at least this wide (pixels at 640 px width), so a 4 cm cup
// reads from the top view.
constexpr double kItemDisc_px = 10.0;
constexpr float kItemDiscAlpha = 0.45f;
// Segments of a footprint circle.
constexpr int kCircleSegments = 48;

// A person (visual only), after common anthropometry of a 1.75 m adult; widths scale with the
// agent's footprint radius (0.25 m: shoulders 0.42 m across).
constexpr double kHipHeight_m = 0.9;
constexpr double kLegLength_m = 0.85;
constexpr double kLegRadius_m = 0.065;
constexpr double kShoulderHeight_m = 1.43;
constexpr double kArmLength_m = 0.6;
constexpr double kArmRadius_m = 0.045;
constexpr double kHeadRadius_m = 0.1;
constexpr double kShoulderRadius_m = 0.09;
constexpr double kHeadHeight_m = 1.63;
// The gait: one cycle (two steps) every kStrideLength_m walked; legs swing up to
// kMaxLegSwing_rad (arms half as far, opposite), fully from kFullSwingSpeed_mps, less when
// slower, not at all standing.
constexpr double kStrideLength_m = 1.2;
constexpr double kMaxLegSwing_rad = 20.0 * kPi / 180.0;
constexpr double kFullSwingSpeed_mps = 0.6;
constexpr float kSkin[4] = {0.94f, 0.76f, 0.62f, 1.0f};
constexpr float kHair[4] = {0.22f, 0.15f, 0.1f, 1.0f};
constexpr float kShoe[4] = {0.15f, 0.15f, 0.15f, 1.0f};
// The B21 (visual only; Real World Interface's B21 as in the thesis' photos): a base in the
// agent's colour, a light grey enclosure with a dark sonar ring, a lid in the agent's colour and
// a pan-tilt camera head in front.
constexpr float kEnclosure[4] = {0.82f, 0.82f, 0.8f, 1.0f};
constexpr float kDark[4] = {0.18f, 0.18f, 0.2f, 1.0f};
constexpr float kLens[4] = {0.55f, 0.75f, 0.9f, 1.0f};

// Grows the xy box [lo, hi] to include the xy footprint of world geom `g`.
void ExtendByWorldGeom(const mjModel* m, int g, double lo[2], double hi[2]) {
  const mjtNum* pos = m->geom_pos + 3 * g;
  const mjtNum* size = m->geom_size + 3 * g;
  double half[2];
  const int type = m->geom_type[g];
  if (type == mjGEOM_PLANE || type == mjGEOM_BOX) {
    // Exact AABB of an oriented rectangle/box: |R| * half-sizes.
    mjtNum mat[9];
    mju_quat2Mat(mat, m->geom_quat + 4 * g);
    const double hz = type == mjGEOM_BOX ? size[2] : 0.0;
    for (int i = 0; i < 2; ++i) {
      half[i] = std::abs(mat[3 * i + 0]) * size[0] + std::abs(mat[3 * i + 1]) * size[1] + std::abs(mat[3 * i + 2]) * hz;
    }
  } else {
    half[0] = half[1] = m->geom_rbound[g];
  }
  for (int i = 0; i < 2; ++i) {
    lo[i] = std::min(lo[i], pos[i] - half[i]);
    hi[i] = std::max(hi[i], pos[i] + half[i]);
  }
}

bool IsFloor(const mjModel* m, int g) { return m->geom_bodyid[g] == 0 && m->geom_type[g] == mjGEOM_PLANE; }

// The static world's footprint: the walls (world geoms but planes) when `walls_only` and there
// are any, else with the finite floor planes (infinite planes have size 0), else MuJoCo's own
// model statistics.
void SceneBounds(const mjModel* m, bool walls_only, double center[2], double half_size[2]) {
  for (int pass = walls_only ? 0 : 1; pass < 2; ++pass) {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != 0) continue;
      if (IsFloor(m, g) && (pass == 0 || m->geom_size[3 * g] <= 0 || m->geom_size[3 * g + 1] <= 0)) continue;
      ExtendByWorldGeom(m, g, lo, hi);
    }
    if (lo[0] <= hi[0] && lo[1] <= hi[1]) {
      for (int i = 0; i < 2; ++i) {
        center[i] = 0.5 * (lo[i] + hi[i]);
        half_size[i] = std::max(0.5 * (hi[i] - lo[i]), 0.1);
      }
      return;
    }
  }
  center[0] = m->stat.center[0];
  center[1] = m->stat.center[1];
  half_size[0] = half_size[1] = std::max<double>(m->stat.extent, 0.1);
}

// Rotation about z by `yaw` (row-major, as mjvGeom::mat).
void YawMat(double yaw, mjtNum mat[9]) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const mjtNum r[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  std::copy(r, r + 9, mat);
}

// Body-frame point (x forward, y left, z up) to the world.
void ToWorld(const double pos[3], double yaw, double x, double y, double z, double out[3]) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  out[0] = pos[0] + c * x - s * y;
  out[1] = pos[1] + s * x + c * y;
  out[2] = pos[2] + z;
}

void Shade(const float rgba[4], float factor, float out[4]) {
  for (int i = 0; i < 3; ++i) out[i] = std::min(1.0f, rgba[i] * factor);
  out[3] = rgba[3];
}

int FontScaleFor(int width_px) {
  if (width_px < 1000) return mjFONTSCALE_100;
  if (width_px < 1800) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

// The largest 1, 2 or 5 times a power of ten that is at most `limit_m`.
double RoundLength(double limit_m) {
  const double decade = std::pow(10.0, std::floor(std::log10(limit_m)));
  for (double f : {5.0, 2.0, 1.0}) {
    if (f * decade <= limit_m) return f * decade;
  }
  return decade;
}

}  // namespace

bool ParseCameraView(const std::string& name, CameraView* out) {
  if (name == "top") {
    *out = CameraView::kTop;
    return true;
  }
  if (name == "perspective") {
    *out = CameraView::kPerspective;
    return true;
  }
  return false;
}

bool ParseBackground(const std::string& name, Background* out) {
  if (name == "floor") {
    *out = Background::kFloor;
  } else if (name == "white") {
    *out = Background::kWhite;
  } else if (name == "transparent") {
    *out = Background::kTransparent;
  } else {
    return false;
  }
  return true;
}

int CroppedHeightPx(const mjModel* m, int width_px) {
  double center[2], half[2];
  SceneBounds(m, true, center, half);
  return std::clamp(static_cast<int>(std::lround(width_px * half[1] / half[0])), 16, 4096);
}

Renderer::Renderer(const mjModel* m, int width_px, int height_px, SceneLook look)
    : width_px_(width_px), height_px_(height_px), look_(std::move(look)) {
  if (m == nullptr) throw std::runtime_error("Renderer: model is null");
  if (width_px <= 0 || height_px <= 0) {
    throw std::runtime_error(fmt::format("Renderer: invalid image size {}x{} px", width_px, height_px));
  }
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  try {
    // Private copy so we can enlarge the offscreen buffer, set multisampling and hide or
    // recolour geoms without touching the caller's model (or its physics).
    model_ = mj_copyModel(nullptr, m);
    if (model_ == nullptr) throw std::runtime_error("Renderer: mj_copyModel failed");
    // Exactly the picture's size: with a larger multisampled buffer, llvmpipe resolved 320 x 240
    // renders without anti-aliasing.
    model_->vis.global.offwidth = width_px;
    model_->vis.global.offheight = height_px;
    model_->vis.quality.offsamples = look_.multisamples > 1 ? look_.multisamples : 0;

    for (const AgentLook& a : look_.agents) {
      if (a.body_id <= 0 || a.body_id >= model_->nbody) {
        throw std::runtime_error(fmt::format("Renderer: agent '{}' has no body (id {})", a.name, a.body_id));
      }
    }
    for (int g = 0; g < model_->ngeom; ++g) {
      const int root = model_->body_rootid[model_->geom_bodyid[g]];
      for (const AgentLook& a : look_.agents) {
        if (root == model_->body_rootid[a.body_id]) model_->geom_group[g] = kHiddenGeomGroup;
      }
      for (const ItemLook& item : look_.items) {
        if (item.body_id > 0 && item.body_id < model_->nbody && root == model_->body_rootid[item.body_id]) {
          std::copy(item.rgba, item.rgba + 4, model_->geom_rgba + 4 * g);
          model_->geom_matid[g] = -1;
        }
      }
      if (IsFloor(model_, g)) {
        floor_geoms_.push_back(g);
        if (look_.background == Background::kTransparent) model_->geom_group[g] = kHiddenGeomGroup;
        if (look_.background == Background::kWhite) {
          model_->geom_matid[g] = -1;  // no checker texture
          for (int i = 0; i < 4; ++i) model_->geom_rgba[4 * g + i] = 1.0f;
        }
      }
    }

    // Lit by the headlight alone, ambient + diffuse = 1: a face turned to the camera shows its
    // colour exactly (the palette's, as in the browser and the plots), faces turned away darker.
    for (int l = 0; l < model_->nlight; ++l) model_->light_active[l] = 0;
    model_->vis.headlight.active = 1;
    for (int i = 0; i < 3; ++i) {
      model_->vis.headlight.ambient[i] = 0.35f;
      model_->vis.headlight.diffuse[i] = 0.65f;
      model_->vis.headlight.specular[i] = 0.0f;
    }
    if (look_.background != Background::kFloor) {
      // Light walls and furniture would vanish on white: no brighter than kMaxStaticLuminance.
      for (int g = 0; g < model_->ngeom; ++g) {
        if (model_->geom_bodyid[g] != 0 || IsFloor(model_, g)) continue;
        float* c = model_->geom_rgba + 4 * g;
        const float lum = 0.299f * c[0] + 0.587f * c[1] + 0.114f * c[2];
        if (lum > kMaxStaticLuminance) {
          for (int i = 0; i < 3; ++i) c[i] *= kMaxStaticLuminance / lum;
          model_->geom_matid[g] = -1;
        }
      }
    }
    SceneBounds(model_, look_.crop, world_center_m_, world_half_size_m_);
    for (int g = 0; g < model_->ngeom; ++g) {
      if (model_->geom_bodyid[g] == 0 && !IsFloor(model_, g)) {
        scene_top_m_ = std::max(scene_top_m_, model_->geom_pos[3 * g + 2] + model_->geom_rbound[g]);
      }
    }
    scene_top_m_ = std::max(scene_top_m_, kAgentTop_m);
    // The top camera may sit farther away than MuJoCo's default far plane (zfar * extent)
    // for large, flat worlds; push the far plane out so the floor is never clipped.
    const double reach_m = 4.0 * std::hypot(world_half_size_m_[0], world_half_size_m_[1]) + 10.0;
    if (model_->stat.extent > 0) {
      model_->vis.map.zfar = std::max<float>(model_->vis.map.zfar, static_cast<float>(reach_m / model_->stat.extent));
    }

    osmesa_ = OSMesaCreateContextExt(GL_RGBA, 24, 8, 0, nullptr);
    if (osmesa_ == nullptr) throw std::runtime_error("Renderer: OSMesaCreateContextExt failed");
    osmesa_buffer_.resize(static_cast<size_t>(width_px) * height_px * 4);
    if (!OSMesaMakeCurrent(osmesa_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
      throw std::runtime_error("Renderer: OSMesaMakeCurrent failed");
    }

    mjv_makeScene(model_, &scene_, kMaxSceneGeoms);
    scene_made_ = true;
    // Shadows and reflections dominate llvmpipe frame time (~60 ms -> ~10 ms without them).
    scene_.flags[mjRND_SHADOW] = 0;
    scene_.flags[mjRND_REFLECTION] = 0;
    scene_.flags[mjRND_SKYBOX] = 0;

    mjr_makeContext(model_, &context_, FontScaleFor(width_px));
    context_made_ = true;
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    if (context_.currentBuffer != mjFB_OFFSCREEN) {
      throw std::runtime_error("Renderer: MuJoCo offscreen framebuffer is not available");
    }
    if (context_.offWidth < width_px || context_.offHeight < height_px) {
      throw std::runtime_error(fmt::format("Renderer: offscreen buffer {}x{} px is smaller than requested {}x{} px",
                                           context_.offWidth, context_.offHeight, width_px, height_px));
    }
  } catch (...) {
    FreeAll();
    throw;
  }

  mjv_defaultOption(&option_);
  option_.sitegroup[kMarkerSiteGroup] = 0;
  option_.geomgroup[kHiddenGeomGroup] = 0;
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FREE;
}

Renderer::~Renderer() { FreeAll(); }

void Renderer::FreeAll() {
  // mjr_freeContext deletes GL objects, so our context must be current while it runs.
  if (context_made_ && osmesa_ != nullptr &&
      OSMesaMakeCurrent(osmesa_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_)) {
    mjr_freeContext(&context_);
  }
  context_made_ = false;
  if (scene_made_) mjv_freeScene(&scene_);
  scene_made_ = false;
  if (osmesa_ != nullptr) OSMesaDestroyContext(osmesa_);
  osmesa_ = nullptr;
  if (model_ != nullptr) mj_deleteModel(model_);
  model_ = nullptr;
}

double Renderer::top_metres_per_px() const { return 2.0 * top_half_height_m_ / height_px_; }

void Renderer::SetCamera(CameraView camera) {
  const double aspect = static_cast<double>(width_px_) / height_px_;
  const double tan_half_fovy = std::tan(0.5 * model_->vis.global.fovy * kPi / 180.0);
  camera_.lookat[0] = world_center_m_[0];
  camera_.lookat[1] = world_center_m_[1];
  camera_.lookat[2] = 0.0;
  // MuJoCo: forward = (cos az cos el, sin az cos el, sin el), up = (-cos az sin el, ...).
  // Azimuth 90 deg makes +y point up in the top view and +x right in both views.
  camera_.azimuth = 90.0;
  // Half the top view's height on the floor, so the footprint fits both ways.
  top_half_height_m_ = kTopMargin * std::max(world_half_size_m_[1], world_half_size_m_[0] / aspect);
  if (camera == CameraView::kTop) {
    camera_.elevation = -90.0;
    camera_.distance = top_half_height_m_ / tan_half_fovy;  // replaced by MakeTopOrthographic
  } else {
    camera_.elevation = -45.0;
    camera_.distance = 1.8 * std::hypot(world_half_size_m_[0], world_half_size_m_[1]);
  }
}

// MuJoCo 2.2.2's cameras are perspective only (mjvGLCamera has a frustum, no orthographic
// mode), so the top view moves the camera straight up, so high that a point at height z and
// floor distance r from the view's centre, which perspective shows r z / (H - z) farther out, is
// off by at most kMaxParallax_px; the frustum narrows to keep the floor's framing, and near and
// far hug the scene's height for depth precision. A wall's inner face is then under one pixel
// wide (test_render.cpp).
void Renderer::MakeTopOrthographic() {
  const double aspect = static_cast<double>(width_px_) / height_px_;
  const double mpp = top_metres_per_px();
  const double r_m = top_half_height_m_ * std::hypot(1.0, aspect);
  const double z_m = scene_top_m_;
  const double height_m = z_m + r_m * z_m / (kMaxParallax_px * mpp);
  for (mjvGLCamera& cam : scene_.camera) {
    cam.pos[0] = static_cast<float>(world_center_m_[0]);
    cam.pos[1] = static_cast<float>(world_center_m_[1]);
    cam.pos[2] = static_cast<float>(height_m);
    cam.forward[0] = cam.forward[1] = 0.0f;
    cam.forward[2] = -1.0f;
    cam.up[0] = cam.up[2] = 0.0f;
    cam.up[1] = 1.0f;
    cam.frustum_near = static_cast<float>(height_m - z_m - 0.1);
    cam.frustum_far = static_cast<float>(height_m + 0.1);
    cam.frustum_center = 0.0f;
    cam.frustum_top = static_cast<float>(top_half_height_m_ * cam.frustum_near / height_m);
    cam.frustum_bottom = -cam.frustum_top;
  }
}

mjvGeom* Renderer::NewGeom(int type, const mjtNum size[3], const mjtNum pos[3], const mjtNum mat[9],
                           const float rgba[4]) {
  if (scene_.ngeom >= scene_.maxgeom) return nullptr;  // scene full: drop the rest
  mjvGeom* geom = scene_.geoms + scene_.ngeom++;
  mjv_initGeom(geom, type, size, pos, mat, rgba);
  geom->category = mjCAT_DECOR;
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->segid = -1;
  geom->specular = 0.2f;
  return geom;
}

void Renderer::AddGeom(int type, const mjtNum size[3], const mjtNum pos[3], const mjtNum mat[9], const float rgba[4],
                       float emission) {
  if (mjvGeom* geom = NewGeom(type, size, pos, mat, rgba)) geom->emission = emission;
}

void Renderer::AddConnector(int type, double width, const double a[3], const double b[3], const float rgba[4]) {
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) d2 += (b[i] - a[i]) * (b[i] - a[i]);
  if (d2 < 1e-18) return;  // zero length has no direction
  mjvGeom* geom = NewGeom(type, nullptr, nullptr, nullptr, rgba);
  if (geom == nullptr) return;
  if (type == mjGEOM_LINE) {
    // Lines have no useful normals; full emission keeps their colour independent of lights.
    geom->emission = 1.0f;
    geom->specular = 0.0f;
  }
  mjv_makeConnector(geom, type, width, a[0], a[1], a[2], b[0], b[1], b[2]);
}

void Renderer::AddPerson(const AgentLook& look, const double pos[3], double yaw, const FigureMotion& motion) {
  const double w = 0.85 * look.radius_m;  // shoulder half-width
  const double phase = 2.0 * kPi * motion.walked_m / kStrideLength_m;
  const double swing = kMaxLegSwing_rad * std::clamp(motion.speed_mps / kFullSwingSpeed_mps, 0.0, 1.0);
  float trousers[4], sleeve[4];
  Shade(look.rgba, 0.7f, trousers);
  Shade(look.rgba, 0.85f, sleeve);
  mjtNum mat[9];
  YawMat(yaw, mat);
  double a[3], b[3];
  for (int side : {1, -1}) {  // left (+y), right
    const double leg = side * swing * std::sin(phase);
    ToWorld(pos, yaw, 0.0, side * 0.45 * w, kHipHeight_m, a);
    ToWorld(pos, yaw, kLegLength_m * std::sin(leg), side * 0.45 * w, kHipHeight_m - kLegLength_m * std::cos(leg), b);
    AddConnector(mjGEOM_CAPSULE, kLegRadius_m, a, b, trousers);
    double shoe[3];
    ToWorld(pos, yaw, kLegLength_m * std::sin(leg) + 0.06, side * 0.45 * w, 0.04, shoe);
    const mjtNum shoe_size[3] = {0.1, 0.045, 0.035};
    AddGeom(mjGEOM_ELLIPSOID, shoe_size, shoe, mat, kShoe);
    const double arm = -0.5 * leg;
    ToWorld(pos, yaw, 0.0, side * w, kShoulderHeight_m, a);
    ToWorld(pos, yaw, kArmLength_m * std::sin(arm), side * (w + 0.02), kShoulderHeight_m - kArmLength_m * std::cos(arm),
            b);
    AddConnector(mjGEOM_CAPSULE, kArmRadius_m, a, b, sleeve);
    const mjtNum hand_size[3] = {0.05, 0.05, 0.05};
    double hand[3];
    ToWorld(pos, yaw, (kArmLength_m + 0.05) * std::sin(arm), side * (w + 0.02),
            kShoulderHeight_m - (kArmLength_m + 0.05) * std::cos(arm), hand);
    AddGeom(mjGEOM_SPHERE, hand_size, hand, mat, kSkin);
  }
  double p[3];
  ToWorld(pos, yaw, 0.0, 0.0, 0.5 * (kHipHeight_m + kShoulderHeight_m) + 0.02, p);
  const mjtNum torso[3] = {0.45 * w + 0.02, w, 0.5 * (kShoulderHeight_m - kHipHeight_m) + 0.06};
  AddGeom(mjGEOM_ELLIPSOID, torso, p, mat, look.rgba);
  // The shoulders, what a person shows from above besides the head: a bar in the shirt's colour.
  ToWorld(pos, yaw, 0.0, w - kShoulderRadius_m, kShoulderHeight_m - 0.02, a);
  ToWorld(pos, yaw, 0.0, -(w - kShoulderRadius_m), kShoulderHeight_m - 0.02, b);
  AddConnector(mjGEOM_CAPSULE, kShoulderRadius_m, a, b, look.rgba);
  ToWorld(pos, yaw, 0.0, 0.0, kHeadHeight_m - 0.14, p);
  const mjtNum neck[3] = {0.05, 0.05, 0.05};
  AddGeom(mjGEOM_CAPSULE, neck, p, mat, kSkin);
  ToWorld(pos, yaw, 0.0, 0.0, kHeadHeight_m, p);
  const mjtNum head[3] = {kHeadRadius_m, 0.0, 0.0};
  AddGeom(mjGEOM_SPHERE, head, p, mat, kSkin);
  // Hair on the back of the head and a nose in front: the heading reads from above.
  ToWorld(pos, yaw, -0.04, 0.0, kHeadHeight_m + 0.015, p);
  const mjtNum hair[3] = {kHeadRadius_m * 0.8, kHeadRadius_m * 0.95, kHeadRadius_m * 0.85};
  AddGeom(mjGEOM_ELLIPSOID, hair, p, mat, kHair);
  ToWorld(pos, yaw, kHeadRadius_m, 0.0, kHeadHeight_m - 0.01, p);
  const mjtNum nose[3] = {0.025, 0.0, 0.0};
  AddGeom(mjGEOM_SPHERE, nose, p, mat, kSkin);
}

void Renderer::AddB21(const AgentLook& look, const double pos[3], double yaw) {
  const double r = look.radius_m;
  mjtNum mat[9];
  YawMat(yaw, mat);
  double p[3];
  ToWorld(pos, yaw, 0.0, 0.0, 0.035, p);
  const mjtNum bumper[3] = {r + 0.008, 0.03, 0.0};
  AddGeom(mjGEOM_CYLINDER, bumper, p, mat, kDark);
  ToWorld(pos, yaw, 0.0, 0.0, 0.22, p);
  const mjtNum base[3] = {r, 0.16, 0.0};
  AddGeom(mjGEOM_CYLINDER, base, p, mat, look.rgba);
  ToWorld(pos, yaw, 0.0, 0.0, 0.62, p);
  const mjtNum enclosure[3] = {0.78 * r, 0.24, 0.0};
  AddGeom(mjGEOM_CYLINDER, enclosure, p, mat, kEnclosure);
  ToWorld(pos, yaw, 0.0, 0.0, 0.9, p);
  const mjtNum sonar[3] = {0.8 * r, 0.05, 0.0};
  AddGeom(mjGEOM_CYLINDER, sonar, p, mat, kDark);
  ToWorld(pos, yaw, 0.0, 0.0, 0.97, p);
  const mjtNum lid[3] = {0.78 * r, 0.02, 0.0};
  AddGeom(mjGEOM_CYLINDER, lid, p, mat, look.rgba);
  ToWorld(pos, yaw, 0.35 * r, 0.0, 1.03, p);
  const mjtNum head[3] = {0.05, 0.09, 0.04};
  AddGeom(mjGEOM_BOX, head, p, mat, kDark);
  for (int side : {1, -1}) {
    double a[3], b[3];
    ToWorld(pos, yaw, 0.35 * r, side * 0.045, 1.1, a);
    ToWorld(pos, yaw, 0.35 * r + 0.1, side * 0.045, 1.1, b);
    AddConnector(mjGEOM_CYLINDER, 0.025, a, b, kDark);
    ToWorld(pos, yaw, 0.35 * r + 0.1, side * 0.045, 1.1, a);
    ToWorld(pos, yaw, 0.35 * r + 0.105, side * 0.045, 1.1, b);
    AddConnector(mjGEOM_CYLINDER, 0.018, a, b, kLens);
  }
}

void Renderer::AddAgentFigures(const mjData* d, const std::vector<FigureMotion>& motion) {
  for (std::size_t i = 0; i < look_.agents.size(); ++i) {
    const AgentLook& look = look_.agents[i];
    const mjtNum* x = d->xpos + 3 * look.body_id;
    const mjtNum* r = d->xmat + 9 * look.body_id;
    const double pos[3] = {x[0], x[1], 0.0};
    const double yaw = std::atan2(r[3], r[0]);
    if (look.human) {
      AddPerson(look, pos, yaw, i < motion.size() ? motion[i] : FigureMotion{});
    } else {
      AddB21(look, pos, yaw);
    }
  }
}

void Renderer::AddItemDiscs(const mjData* d) {
  const double radius_m = 0.5 * kItemDisc_px * std::max(1.0, width_px_ / 640.0) * top_metres_per_px();
  for (const ItemLook& item : look_.items) {
    if (item.body_id <= 0 || item.body_id >= model_->nbody) continue;
    const mjtNum* x = d->xpos + 3 * item.body_id;
    const mjtNum size[3] = {std::max(radius_m, 0.06), 0.001, 0.0};
    const mjtNum pos[3] = {x[0], x[1], x[2] + 0.002};
    float rgba[4] = {item.rgba[0], item.rgba[1], item.rgba[2], kItemDiscAlpha};
    AddGeom(mjGEOM_CYLINDER, size, pos, nullptr, rgba);
  }
}

void Renderer::AddLines(const std::vector<Polyline2>& lines) {
  const double scale = std::max(1.0, width_px_ / 640.0);
  const double dash_m = kDash_px * scale * top_metres_per_px();
  for (const Polyline2& line : lines) {
    const double width = kOverlayLineWidth_px * scale * line.width_scale;
    double along_m = 0.0;  // distance along a dashed line, so dashes run on across vertices
    for (size_t i = 1; i < line.points_m.size(); ++i) {
      const Vec2& a = line.points_m[i - 1];
      const Vec2& b = line.points_m[i];
      const double length = (b - a).norm();
      if (!line.dashed) {
        const double pa[3] = {a.x(), a.y(), kOverlayHeight_m}, pb[3] = {b.x(), b.y(), kOverlayHeight_m};
        AddConnector(mjGEOM_LINE, width, pa, pb, line.rgba);
        continue;
      }
      double s = 0.0;
      while (s < length) {
        const double period_pos = std::fmod(along_m + s, 2.0 * dash_m);
        const bool on = period_pos < dash_m;
        const double step = std::min(length - s, (on ? dash_m : 2.0 * dash_m) - period_pos);
        if (on) {
          const Vec2 p = a + (b - a) * (s / length), q = a + (b - a) * ((s + step) / length);
          const double pa[3] = {p.x(), p.y(), kOverlayHeight_m}, pb[3] = {q.x(), q.y(), kOverlayHeight_m};
          AddConnector(mjGEOM_LINE, width, pa, pb, line.rgba);
        }
        s += std::max(step, 1e-9);
      }
      along_m += length;
    }
  }
}

void Renderer::AddCircles(const std::vector<Circle2>& circles) {
  const double width = 0.7 * kOverlayLineWidth_px * std::max(1.0, width_px_ / 640.0);
  for (const Circle2& c : circles) {
    if (c.filled) {
      const mjtNum size[3] = {c.radius_m, 0.002, 0.0};
      const mjtNum pos[3] = {c.center_m.x(), c.center_m.y(), kOverlayHeight_m};
      AddGeom(mjGEOM_CYLINDER, size, pos, nullptr, c.rgba);
      continue;
    }
    for (int k = 0; k < kCircleSegments; ++k) {
      if (c.dashed && k % 2 == 1) continue;
      const double t0 = c.yaw_rad + 2.0 * kPi * k / kCircleSegments,
                   t1 = c.yaw_rad + 2.0 * kPi * (k + 1) / kCircleSegments;
      const double a[3] = {c.center_m.x() + c.radius_m * std::cos(t0), c.center_m.y() + c.radius_m * std::sin(t0),
                           kOverlayHeight_m};
      const double b[3] = {c.center_m.x() + c.radius_m * std::cos(t1), c.center_m.y() + c.radius_m * std::sin(t1),
                           kOverlayHeight_m};
      AddConnector(mjGEOM_LINE, width, a, b, c.rgba);
    }
    // Heading: a tick from the centre to the rim.
    const double a[3] = {c.center_m.x(), c.center_m.y(), kOverlayHeight_m};
    const double b[3] = {c.center_m.x() + c.radius_m * std::cos(c.yaw_rad),
                         c.center_m.y() + c.radius_m * std::sin(c.yaw_rad), kOverlayHeight_m};
    AddConnector(mjGEOM_LINE, width, a, b, c.rgba);
  }
}

// Boxes (bottom-up pixel rectangles) drawn here are kept opaque by the background mask. Text
// goes through mjr_label (a filled rectangle with centred text, in pixels): mjr_rectangle leaves
// its rectangle as the GL viewport, which would move mjr_text's relative coordinates.
void Renderer::DrawOverlays2d(const FrameOverlays& frame, CameraView camera, std::vector<mjrRect>* boxes) {
  const int pad = std::max(4, width_px_ / 160);
  const int line_h = context_.charHeight + pad / 2;
  auto text_width = [&](const std::string& s) {
    int w = 0;
    for (unsigned char ch : s) w += context_.charWidth[ch < 127 ? ch : '?'];
    return w;
  };
  auto box = [&](mjrRect r) {
    mjr_rectangle(mjrRect{r.left - 1, r.bottom - 1, r.width + 2, r.height + 2}, 0.3f, 0.3f, 0.3f, 1.0f);
    mjr_rectangle(r, 1.0f, 1.0f, 1.0f, 1.0f);
    boxes->push_back(mjrRect{r.left - 1, r.bottom - 1, r.width + 2, r.height + 2});
  };
  // Black text on white, its lower left corner at (x, y) pixels.
  auto text = [&](const std::string& s, int x_px, int y_px) {
    mjr_label(mjrRect{x_px, y_px, text_width(s) + 2, context_.charHeight}, mjFONT_NORMAL, s.c_str(), 1.0f, 1.0f, 1.0f,
              1.0f, 0.0f, 0.0f, 0.0f, &context_);
  };
  scale_bar_ = ScaleBar{};
  if (frame.scale_bar && camera == CameraView::kTop) {
    const double mpp = top_metres_per_px();
    scale_bar_.length_m = RoundLength(0.2 * width_px_ * mpp);
    scale_bar_.length_px = static_cast<int>(std::lround(scale_bar_.length_m / mpp));
    const std::string label = scale_bar_.length_m >= 1.0 ? fmt::format("{:g} m", scale_bar_.length_m)
                                                         : fmt::format("{:g} cm", 100.0 * scale_bar_.length_m);
    const int bar_h = std::max(3, width_px_ / 200);
    const int inner = std::max(scale_bar_.length_px, text_width(label));
    box(mjrRect{pad, pad, inner + 2 * pad, bar_h + line_h + 2 * pad});
    mjr_rectangle(mjrRect{2 * pad, 2 * pad, scale_bar_.length_px, bar_h}, 0.0f, 0.0f, 0.0f, 1.0f);
    text(label, 2 * pad + (scale_bar_.length_px - text_width(label)) / 2, 2 * pad + bar_h + pad / 2);
  }
  if (frame.time_stamp) {
    const std::string label = fmt::format("t = {:.1f} s", frame.time_s);
    const mjrRect r{pad, height_px_ - pad - line_h - pad, text_width(label) + 2 * pad, line_h + pad};
    box(r);
    text(label, 2 * pad, r.bottom + pad / 2 + 1);
  }
  if (frame.legend && !look_.agents.empty()) {
    // Robots one a row; people one a row up to six, else one row with their first colours.
    struct Row {
      std::string name;
      std::vector<const float*> colours;
    };
    std::vector<Row> rows;
    std::vector<const AgentLook*> people;
    for (const AgentLook& a : look_.agents) {
      if (a.human) {
        people.push_back(&a);
      } else {
        rows.push_back({a.name, {a.rgba}});
      }
    }
    if (people.size() <= 6) {
      for (const AgentLook* p : people) rows.push_back({p->name, {p->rgba}});
    } else {
      Row row{fmt::format("{} people", people.size()), {}};
      for (std::size_t i = 0; i < 5; ++i) row.colours.push_back(people[i]->rgba);
      rows.push_back(row);
    }
    const int swatch = context_.charHeight - 2;
    int width = 0;
    for (const Row& row : rows) {
      width = std::max(width, static_cast<int>(row.colours.size()) * (swatch + 2) + pad + text_width(row.name) + 2);
    }
    const int height = static_cast<int>(rows.size()) * line_h + pad;
    const mjrRect r{width_px_ - pad - width - 2 * pad, height_px_ - pad - height, width + 2 * pad, height};
    box(r);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const int y = r.bottom + r.height - pad / 2 - static_cast<int>(i + 1) * line_h;
      int x = r.left + pad;
      for (const float* c : rows[i].colours) {
        mjr_rectangle(mjrRect{x, y + 1, swatch, swatch}, c[0], c[1], c[2], 1.0f);
        x += swatch + 2;
      }
      text(rows[i].name, x + pad, y);
    }
  }
}

Image Renderer::Render(const mjData* d, CameraView camera, const std::vector<Polyline2>& overlays) {
  FrameOverlays frame;
  frame.lines = overlays;
  return Render(d, camera, frame);
}

Image Renderer::Render(const mjData* d, CameraView camera, const FrameOverlays& frame) {
  if (d == nullptr) throw std::runtime_error("Renderer::Render: data is null");
  // Another Renderer in this thread may have made its context current since our last call.
  if (!OSMesaMakeCurrent(osmesa_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_)) {
    throw std::runtime_error("Renderer::Render: OSMesaMakeCurrent failed");
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);

  SetCamera(camera);
  // mjv_updateScene only reads the state (it takes mjData* for historic reasons; it may use
  // d's scratch stack, which it leaves as it found it), so the const_cast is safe here as long
  // as nobody else uses `d` concurrently.
  mjv_updateScene(model_, const_cast<mjData*>(d), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (camera == CameraView::kTop) MakeTopOrthographic();
  if (look_.background == Background::kWhite) {
    // Unlit: the floor is the page's white, not a lit grey.
    for (int i = 0; i < scene_.ngeom; ++i) {
      const mjvGeom& g = scene_.geoms[i];
      if (g.objtype == mjOBJ_GEOM &&
          std::find(floor_geoms_.begin(), floor_geoms_.end(), g.objid) != floor_geoms_.end()) {
        scene_.geoms[i].emission = 1.0f;
        scene_.geoms[i].specular = 0.0f;
      }
    }
  }
  AddLines(frame.lines);
  AddCircles(frame.circles);
  AddAgentFigures(d, frame.motion);
  AddItemDiscs(d);

  const mjrRect viewport = {0, 0, width_px_, height_px_};
  if (context_.offSamples > 0) glEnable(GL_MULTISAMPLE);
  mjr_render(viewport, &scene_, &context_);
  const bool mask = look_.background != Background::kFloor;
  const size_t pixels = static_cast<size_t>(width_px_) * height_px_;
  // Where nothing was drawn (depth at the far plane) is background; read before the 2D
  // overlays, which do not write depth.
  if (mask) {
    depth_.resize(pixels);
    mjr_readPixels(nullptr, depth_.data(), viewport, &context_);
  }
  std::vector<mjrRect> boxes;
  DrawOverlays2d(frame, camera, &boxes);

  Image image;
  image.width_px = width_px_;
  image.height_px = height_px_;
  const size_t row_bytes = static_cast<size_t>(width_px_) * 3;
  flipped_.resize(row_bytes * height_px_);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &context_);
  if (mask) {
    for (const mjrRect& r : boxes) {  // overlay boxes are drawn, whatever the depth says
      for (int y = std::max(0, r.bottom); y < std::min(height_px_, r.bottom + r.height); ++y) {
        for (int x = std::max(0, r.left); x < std::min(width_px_, r.left + r.width); ++x) {
          depth_[static_cast<size_t>(y) * width_px_ + x] = 0.0f;
        }
      }
    }
    if (look_.background == Background::kTransparent) image.alpha.assign(pixels, 255);
    for (size_t i = 0; i < pixels; ++i) {
      if (depth_[i] < 1.0f) continue;
      if (look_.background == Background::kWhite) {
        std::fill(flipped_.begin() + 3 * i, flipped_.begin() + 3 * i + 3, 255);
      } else {
        std::fill(flipped_.begin() + 3 * i, flipped_.begin() + 3 * i + 3, 0);
        const size_t row = i / width_px_;
        image.alpha[(height_px_ - 1 - row) * width_px_ + i % width_px_] = 0;
      }
    }
  }
  // GL returns the bottom row first; images are top row first.
  image.rgb.resize(flipped_.size());
  for (int row = 0; row < height_px_; ++row) {
    std::memcpy(image.rgb.data() + row * row_bytes, flipped_.data() + (height_px_ - 1 - row) * row_bytes, row_bytes);
  }
  return image;
}

void WritePng(const std::string& path, const Image& image) {
  const size_t expected = static_cast<size_t>(std::max(image.width_px, 0)) * std::max(image.height_px, 0) * 3;
  if (image.width_px <= 0 || image.height_px <= 0 || image.rgb.size() != expected) {
    throw std::runtime_error(fmt::format("WritePng {}: bad image ({}x{} px, {} bytes)", path, image.width_px,
                                         image.height_px, image.rgb.size()));
  }
  // Encoded in memory, then written by the one checked writer (write, close, rename): lodepng's
  // own file output ignores write errors and left truncated PNGs under their final names.
  if (!image.alpha.empty() && image.alpha.size() != expected / 3) {
    throw std::runtime_error(fmt::format("WritePng {}: bad alpha ({} bytes for {}x{} px)", path, image.alpha.size(),
                                         image.width_px, image.height_px));
  }
  std::vector<unsigned char> png;
  unsigned error = 0;
  if (image.alpha.empty()) {
    error = lodepng::encode(png, image.rgb, static_cast<unsigned>(image.width_px),
                            static_cast<unsigned>(image.height_px), LCT_RGB, 8);
  } else {
    std::vector<unsigned char> rgba(expected / 3 * 4);
    for (size_t i = 0; i < expected / 3; ++i) {
      std::copy(image.rgb.begin() + 3 * i, image.rgb.begin() + 3 * i + 3, rgba.begin() + 4 * i);
      rgba[4 * i + 3] = image.alpha[i];
    }
    error = lodepng::encode(png, rgba, static_cast<unsigned>(image.width_px), static_cast<unsigned>(image.height_px),
                            LCT_RGBA, 8);
  }
  if (error != 0)
    throw std::runtime_error(fmt::format("WritePng {}: {} (lodepng error {})", path, lodepng_error_text(error), error));
  WriteFileAtomic(path, std::string(png.begin(), png.end()));
}

}  // namespace hrisim
