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

// What is behind the scene: the world's own floor (and black beyond it), a white floor and
// page, or nothing (an RGBA image whose empty pixels have alpha 0).
enum class Background { kFloor, kWhite, kTransparent };

// "floor" | "white" | "transparent"; returns false (and leaves *out untouched) otherwise.
bool ParseBackground(const std::string& name, Background* out);

struct RenderOptions {
  int width_px = 640;
  int height_px = 480;
  CameraView camera = CameraView::kTop;
};

// 8-bit RGB, row-major, row 0 = top row of the picture; `alpha` (one byte a pixel) is empty
// for an opaque image and filled by Background::kTransparent.
struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> rgb;
  std::vector<uint8_t> alpha;
};

// Drawn on the floor (z slightly above 0) in the 3D scene, one segment per consecutive pair.
struct Polyline2 {
  std::vector<Vec2> points_m;
  float rgba[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  bool dashed = false;       // dashes and gaps of kDash_px each (renderer.cpp)
  double width_scale = 1.0;  // times the default line width
};

// An agent's bounding circle on the floor with a tick towards its heading (Fig 3.11, 3.14),
// or a filled disc (a position mark, Fig 3.17a).
struct Circle2 {
  Vec2 center_m = Vec2::Zero();
  double radius_m = 0.25;
  double yaw_rad = 0.0;
  float rgba[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  bool dashed = false;
  bool filled = false;
};

// How one agent is drawn instead of its physics geoms, which renders hide (visual-only geoms
// in the renderer's scene; the physics never sees them): a person (head, torso, arms, legs)
// or a B21 (base, enclosure, sonar ring, lid, pan-tilt camera head). docs/renders.md.
struct AgentLook {
  std::string name;  // in the legend
  int body_id = -1;  // the agent's root body in the model
  bool human = false;
  double radius_m = 0.25;  // footprint: a person's shoulders fit in it, a B21's base has it
  float rgba[4] = {0.5f, 0.5f, 0.5f, 1.0f};
};

// An item drawn in its colour (palette.h) instead of the model's.
struct ItemLook {
  int body_id = -1;
  float rgba[4] = {0.5f, 0.5f, 0.5f, 1.0f};
};

// Fixed for a Renderer's life.
struct SceneLook {
  Background background = Background::kFloor;
  // Fit the top view to the walls (static geometry other than the floor) instead of the floor.
  bool crop = false;
  // Multisample anti-aliasing: samples a pixel (0 or 1: off). 4 costs 2 to 3 times a frame in
  // llvmpipe (docs/renders.md#speed-and-size).
  int multisamples = 0;
  std::vector<AgentLook> agents;  // empty: agents are drawn as their physics geoms
  std::vector<ItemLook> items;
};

// A person's motion at this frame, for the gait: index = SceneLook::agents' index.
struct FigureMotion {
  double walked_m = 0.0;   // distance walked since the start: the gait's phase
  double speed_mps = 0.0;  // current speed: how far the legs and arms swing
};

// What one frame draws besides the world.
struct FrameOverlays {
  std::vector<Polyline2> lines;
  std::vector<Circle2> circles;
  std::vector<FigureMotion> motion;  // empty: everyone stands
  bool scale_bar = false;            // top view only: a bar of a round number of metres
  bool legend = false;               // agents' names in their colours
  bool time_stamp = false;           // "t = time_s s"
  double time_s = 0.0;
};

// The top view's scale bar: its length in metres and in pixels (the latter rounded from the
// former at the view's metres per pixel, so they agree to half a pixel).
struct ScaleBar {
  double length_m = 0.0;
  int length_px = 0;
};

// Top view: the size in pixels of the image whose aspect ratio matches the scene (walls, or the
// floor without walls) with `width_px` columns: renders of it have no empty bands.
int CroppedHeightPx(const mjModel* m, int width_px);

// Owns an OSMesa context + mjvScene + mjrContext. Not thread-safe; one per thread.
class Renderer {
 public:
  // Keeps a private copy of `m` (offscreen buffer of width x height,
  // multisampling as `look` says, agents' and floor geoms hidden or recoloured as `look` says);
  // `m` itself need not outlive the Renderer. Throws std::runtime_error if OSMesa or MuJoCo's GL
  // context can't be created.
  Renderer(const mjModel* m, int width_px, int height_px, SceneLook look = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // `d` must belong to a model with the same structure as the one given to the constructor.
  // `d` is not modified (MuJoCo's API takes a non-const pointer; see renderer.cpp).
  Image Render(const mjData* d, CameraView camera, const std::vector<Polyline2>& overlays = {});
  Image Render(const mjData* d, CameraView camera, const FrameOverlays& frame);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  // The top view's floor scale (orthographic: the same everywhere in the picture).
  double top_metres_per_px() const;
  // The scale bar the last top-view Render drew (zero length when none).
  const ScaleBar& last_scale_bar() const { return scale_bar_; }

 private:
  void SetCamera(CameraView camera);
  void MakeTopOrthographic();
  mjvGeom* NewGeom(int type, const mjtNum size[3], const mjtNum pos[3], const mjtNum mat[9], const float rgba[4]);
  void AddGeom(int type, const mjtNum size[3], const mjtNum pos[3], const mjtNum mat[9], const float rgba[4],
               float emission = 0.0f);
  void AddConnector(int type, double width, const double a[3], const double b[3], const float rgba[4]);
  void AddAgentFigures(const mjData* d, const std::vector<FigureMotion>& motion);
  void AddPerson(const AgentLook& look, const double pos[3], double yaw, const FigureMotion& motion);
  void AddB21(const AgentLook& look, const double pos[3], double yaw);
  void AddItemDiscs(const mjData* d);
  void AddLines(const std::vector<Polyline2>& lines);
  void AddCircles(const std::vector<Circle2>& circles);
  void DrawOverlays2d(const FrameOverlays& frame, CameraView camera, std::vector<mjrRect>* boxes);
  void FreeAll();

  int width_px_ = 0;
  int height_px_ = 0;
  SceneLook look_;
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
  double top_half_height_m_ = 1.0;  // top view: half the picture's height on the floor
  double scene_top_m_ = 2.0;        // highest point the top view must show
  std::vector<int> floor_geoms_;    // world planes (white background: drawn pure white)
  ScaleBar scale_bar_;
  std::vector<uint8_t> flipped_;  // scratch for the bottom-up GL read-back
  std::vector<float> depth_;      // scratch: depth read-back (background mask)
};

// Atomic: writes path + ".tmp", then renames it to `path`. Throws std::runtime_error naming the
// path on failure.
void WritePng(const std::string& path, const Image& image);

}  // namespace hrisim
