// Off-screen rendering of a MuJoCo scene with OSMesa (software GL, no display needed).
//
// Threading: an OSMesa context is "current" per thread (global GL state). Use one Renderer per
// thread; a Renderer must only be used from the thread that created it. Several Renderers in the
// same thread are fine: every Render() call makes its own context current first.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/types.h"

// Forward declaration of OSMesa's opaque handle so callers don't need <GL/osmesa.h>.
typedef struct osmesa_context* OSMesaContext;

namespace hrisim {

enum class CameraView { kTop, kPerspective };

// "top" | "perspective"; returns false (and leaves *out untouched) for anything else.
bool ParseCameraView(const std::string& name, CameraView* out);

struct RenderOptions {
  int width_px = 640;
  int height_px = 480;
  CameraView camera = CameraView::kTop;
};

// 8-bit RGB, row-major, row 0 = top row of the picture.
struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> rgb;
};

// Drawn on the floor (z slightly above 0) in the 3D scene, one segment per consecutive pair.
struct Polyline2 {
  std::vector<Vec2> points_m;
  float rgba[4] = {1.0f, 0.0f, 0.0f, 1.0f};
};

// Owns an OSMesa context + mjvScene + mjrContext. Not thread-safe; one per thread.
class Renderer {
 public:
  // Keeps a private copy of `m` (offscreen buffer enlarged to width x height if needed,
  // multisampling off); `m` itself need not outlive the Renderer. Throws std::runtime_error if
  // OSMesa or MuJoCo's GL context can't be created.
  Renderer(const mjModel* m, int width_px, int height_px);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // `d` must belong to a model with the same structure as the one given to the constructor.
  // `d` is not modified (MuJoCo's API takes a non-const pointer; see renderer.cpp).
  Image Render(const mjData* d, CameraView camera, const std::vector<Polyline2>& overlays = {});

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

 private:
  void SetCamera(CameraView camera);
  void AddOverlays(const std::vector<Polyline2>& overlays);
  void FreeAll();

  int width_px_ = 0;
  int height_px_ = 0;
  mjModel* model_ = nullptr;  // private copy
  OSMesaContext osmesa_ = nullptr;
  std::vector<uint8_t> osmesa_buffer_;  // RGBA default framebuffer required by OSMesaMakeCurrent
  bool scene_made_ = false;
  bool context_made_ = false;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;
  // Static world bounds in the floor plane, computed once from the world-body geoms.
  double world_center_m_[2] = {0.0, 0.0};
  double world_half_size_m_[2] = {1.0, 1.0};
  std::vector<uint8_t> flipped_;  // scratch for the bottom-up GL read-back
};

// Atomic: writes path + ".tmp", then renames it to `path`. Throws std::runtime_error naming the
// path on failure.
void WritePng(const std::string& path, const Image& image);

}  // namespace hrisim
