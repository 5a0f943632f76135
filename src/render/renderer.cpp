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

namespace hrisim {
namespace {

// Enough for any world plus long overlay polylines; overlays beyond this are dropped.
constexpr int kMaxSceneGeoms = 10000;
// Site group where worlds put location markers; hidden so they don't clutter images.
constexpr int kMarkerSiteGroup = 3;
// Overlays float this high above the floor so they aren't z-fighting with it.
constexpr double kOverlayHeight_m = 0.01;
// Overlay line width in pixels at 640 px image width (scaled with image width).
constexpr double kOverlayLineWidth_px = 3.0;
// Free space around the world in the top view.
constexpr double kTopMargin = 1.05;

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

Renderer::Renderer(const mjModel* m, int width_px, int height_px) : width_px_(width_px), height_px_(height_px) {
  if (m == nullptr) throw std::runtime_error("Renderer: model is null");
  if (width_px <= 0 || height_px <= 0) {
    throw std::runtime_error(fmt::format("Renderer: invalid image size {}x{} px", width_px, height_px));
  }
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  try {
    // Private copy so we can enlarge the offscreen buffer and turn off multisampling without
    // touching the caller's model (multisampling costs ~6x per frame in llvmpipe).
    model_ = mj_copyModel(nullptr, m);
    if (model_ == nullptr) throw std::runtime_error("Renderer: mj_copyModel failed");
    model_->vis.global.offwidth = std::max(model_->vis.global.offwidth, width_px);
    model_->vis.global.offheight = std::max(model_->vis.global.offheight, height_px);
    model_->vis.quality.offsamples = 0;

    // World footprint from finite world-body geoms (infinite planes have size 0).
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int g = 0; g < model_->ngeom; ++g) {
      if (model_->geom_bodyid[g] != 0) continue;
      if (model_->geom_type[g] == mjGEOM_PLANE &&
          (model_->geom_size[3 * g] <= 0 || model_->geom_size[3 * g + 1] <= 0)) {
        continue;
      }
      ExtendByWorldGeom(model_, g, lo, hi);
    }
    if (lo[0] <= hi[0] && lo[1] <= hi[1]) {
      for (int i = 0; i < 2; ++i) {
        world_center_m_[i] = 0.5 * (lo[i] + hi[i]);
        world_half_size_m_[i] = std::max(0.5 * (hi[i] - lo[i]), 0.1);
      }
    } else {  // No finite static geometry: fall back to MuJoCo's own model statistics.
      world_center_m_[0] = model_->stat.center[0];
      world_center_m_[1] = model_->stat.center[1];
      world_half_size_m_[0] = world_half_size_m_[1] = std::max<double>(model_->stat.extent, 0.1);
    }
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

    mjr_makeContext(model_, &context_, mjFONTSCALE_150);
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

void Renderer::SetCamera(CameraView camera) {
  const double aspect = static_cast<double>(width_px_) / height_px_;
  const double tan_half_fovy = std::tan(0.5 * model_->vis.global.fovy * kPi / 180.0);
  camera_.lookat[0] = world_center_m_[0];
  camera_.lookat[1] = world_center_m_[1];
  camera_.lookat[2] = 0.0;
  // MuJoCo: forward = (cos az cos el, sin az cos el, sin el), up = (-cos az sin el, ...).
  // Azimuth 90 deg makes +y point up in the top view and +x right in both views.
  camera_.azimuth = 90.0;
  if (camera == CameraView::kTop) {
    camera_.elevation = -90.0;
    // Distance at which the floor footprint fits both vertically and horizontally.
    const double half_h_m = std::max(world_half_size_m_[1], world_half_size_m_[0] / aspect);
    camera_.distance = kTopMargin * half_h_m / tan_half_fovy;
  } else {
    camera_.elevation = -45.0;
    camera_.distance = 1.8 * std::hypot(world_half_size_m_[0], world_half_size_m_[1]);
  }
}

void Renderer::AddOverlays(const std::vector<Polyline2>& overlays) {
  const mjtNum width_px = kOverlayLineWidth_px * std::max(1.0, width_px_ / 640.0);
  for (const Polyline2& line : overlays) {
    for (size_t i = 1; i < line.points_m.size(); ++i) {
      if (scene_.ngeom >= scene_.maxgeom) return;  // scene full: drop the rest
      const Vec2& a = line.points_m[i - 1];
      const Vec2& b = line.points_m[i];
      if ((b - a).squaredNorm() < 1e-18) continue;  // zero-length segment has no direction
      mjvGeom* geom = scene_.geoms + scene_.ngeom;
      mjv_initGeom(geom, mjGEOM_LINE, nullptr, nullptr, nullptr, line.rgba);
      geom->category = mjCAT_DECOR;
      geom->objtype = mjOBJ_UNKNOWN;
      geom->objid = -1;
      geom->segid = -1;
      // Lines have no useful normals; full emission keeps their colour independent of lights.
      geom->emission = 1.0f;
      geom->specular = 0.0f;
      mjv_makeConnector(geom, mjGEOM_LINE, width_px, a.x(), a.y(), kOverlayHeight_m, b.x(), b.y(), kOverlayHeight_m);
      ++scene_.ngeom;
    }
  }
}

Image Renderer::Render(const mjData* d, CameraView camera, const std::vector<Polyline2>& overlays) {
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
  AddOverlays(overlays);

  const mjrRect viewport = {0, 0, width_px_, height_px_};
  mjr_render(viewport, &scene_, &context_);

  Image image;
  image.width_px = width_px_;
  image.height_px = height_px_;
  const size_t row_bytes = static_cast<size_t>(width_px_) * 3;
  flipped_.resize(row_bytes * height_px_);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &context_);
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
  std::vector<unsigned char> png;
  const unsigned error = lodepng::encode(png, image.rgb, static_cast<unsigned>(image.width_px),
                                         static_cast<unsigned>(image.height_px), LCT_RGB, 8);
  if (error != 0)
    throw std::runtime_error(fmt::format("WritePng {}: {} (lodepng error {})", path, lodepng_error_text(error), error));
  WriteFileAtomic(path, std::string(png.begin(), png.end()));
}

}  // namespace hrisim
