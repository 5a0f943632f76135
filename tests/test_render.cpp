#include <gtest/gtest.h>
#include <lodepng.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "render/palette.h"
#include "render/renderer.h"
#include "world/world.h"
#include "test_paths.h"

namespace hrisim {
namespace {

// Floor 10 x 8 m, red box at +x, blue box at +y, green capsule on a free body, a marker site.
constexpr const char* kSceneXml = R"(<mujoco>
  <worldbody>
    <light pos="0 0 6" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="5 4 0.1" rgba="0.8 0.8 0.8 1"/>
    <geom name="box_x" type="box" pos="3 0 0.5" size="0.5 0.5 0.5" rgba="1 0 0 1"/>
    <geom name="box_y" type="box" pos="0 3 0.5" size="0.3 0.3 0.5" rgba="0 0 1 1"/>
    <body name="agent" pos="-2 -1 0.5">
      <freejoint/>
      <geom type="capsule" size="0.2 0.3" rgba="0 1 0 1"/>
    </body>
    <site name="marker" pos="0 0 0.1" size="0.3" group="3" rgba="1 1 0 1"/>
  </worldbody>
</mujoco>)";

std::string TempPath(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return (std::filesystem::temp_directory_path() /
          ("hrisim_render_" + std::to_string(::getpid()) + "_" + info->name() + "_" + name))
      .string();
}

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadMjcfString(kSceneXml, "render test scene").release();
    data_ = mj_makeData(model_);
    mj_forward(model_, data_);
  }
  void TearDown() override {
    if (data_ != nullptr) mj_deleteData(data_);
    if (model_ != nullptr) mj_deleteModel(model_);
  }

  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

// Mean RGB of a rectangular region [x0, x1) x [y0, y1).
void MeanRgb(const Image& im, int x0, int y0, int x1, int y1, double out[3]) {
  out[0] = out[1] = out[2] = 0.0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      for (int c = 0; c < 3; ++c) out[c] += im.rgb[(static_cast<size_t>(y) * im.width_px + x) * 3 + c];
    }
  }
  const double n = static_cast<double>(x1 - x0) * (y1 - y0);
  for (int c = 0; c < 3; ++c) out[c] /= n;
}

int CountDifferentPixels(const Image& a, const Image& b) {
  int count = 0;
  for (size_t i = 0; i + 2 < a.rgb.size(); i += 3) {
    if (a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2]) {
      ++count;
    }
  }
  return count;
}

TEST(ParseCameraViewTest, KnownAndUnknownNames) {
  CameraView view = CameraView::kPerspective;
  EXPECT_TRUE(ParseCameraView("top", &view));
  EXPECT_EQ(view, CameraView::kTop);
  EXPECT_TRUE(ParseCameraView("perspective", &view));
  EXPECT_EQ(view, CameraView::kPerspective);
  EXPECT_FALSE(ParseCameraView("side", &view));
  EXPECT_EQ(view, CameraView::kPerspective);
}

TEST_F(RenderTest, ImageHasRequestedSizeAndIsNotUniform) {
  Renderer renderer(model_, 320, 240);
  const Image im = renderer.Render(data_, CameraView::kTop);
  EXPECT_EQ(im.width_px, 320);
  EXPECT_EQ(im.height_px, 240);
  ASSERT_EQ(im.rgb.size(), 320u * 240u * 3u);
  bool varies = false;
  for (size_t i = 3; i < im.rgb.size() && !varies; ++i) varies = im.rgb[i] != im.rgb[i % 3];
  EXPECT_TRUE(varies) << "image is a single colour";
}

TEST_F(RenderTest, TopViewHasXRightAndYUp) {
  Renderer renderer(model_, 320, 240);
  const Image im = renderer.Render(data_, CameraView::kTop);
  // Red box at x = +3 m: right of centre, mid height. Blue box at y = +3 m: above centre.
  double right[3], top[3];
  MeanRgb(im, 238, 110, 256, 130, right);
  MeanRgb(im, 153, 27, 167, 41, top);
  EXPECT_GT(right[0], right[1] + 50) << "red box not right of centre";
  EXPECT_GT(top[2], top[0] + 50) << "blue box not above centre";
}

TEST_F(RenderTest, TopAndPerspectiveDiffer) {
  Renderer renderer(model_, 320, 240);
  const Image top = renderer.Render(data_, CameraView::kTop);
  const Image persp = renderer.Render(data_, CameraView::kPerspective);
  ASSERT_EQ(top.rgb.size(), persp.rgb.size());
  EXPECT_GT(CountDifferentPixels(top, persp), 320 * 240 / 10);
}

TEST_F(RenderTest, OverlayChangesPixels) {
  Renderer renderer(model_, 320, 240);
  const Image plain = renderer.Render(data_, CameraView::kTop);
  Polyline2 path;
  path.points_m = {{-4.0, -3.0}, {0.0, 0.0}, {4.0, -3.0}};
  path.rgba[0] = 1.0f;
  path.rgba[1] = 0.0f;
  path.rgba[2] = 1.0f;
  path.rgba[3] = 1.0f;
  const Image with_path = renderer.Render(data_, CameraView::kTop, {path});
  EXPECT_GT(CountDifferentPixels(plain, with_path), 200);
  // Overlays are transient: the next plain render matches the first one.
  const Image plain_again = renderer.Render(data_, CameraView::kTop);
  EXPECT_EQ(CountDifferentPixels(plain, plain_again), 0);
}

TEST_F(RenderTest, LargerThanModelOffscreenBufferWorks) {
  const int off_w = model_->vis.global.offwidth;
  const int off_h = model_->vis.global.offheight;
  Renderer renderer(model_, off_w + 160, off_h + 120);
  const Image im = renderer.Render(data_, CameraView::kPerspective);
  EXPECT_EQ(im.width_px, off_w + 160);
  EXPECT_EQ(im.height_px, off_h + 120);
  // The caller's model is left alone; the renderer enlarges its private copy.
  EXPECT_EQ(model_->vis.global.offwidth, off_w);
  EXPECT_EQ(model_->vis.global.offheight, off_h);
}

TEST_F(RenderTest, TwoRenderersInOneThreadInterleave) {
  Renderer a(model_, 160, 120);
  const Image first = a.Render(data_, CameraView::kTop);
  {
    Renderer b(model_, 200, 100);
    const Image other = b.Render(data_, CameraView::kPerspective);
    EXPECT_EQ(other.width_px, 200);
  }
  const Image again = a.Render(data_, CameraView::kTop);
  EXPECT_EQ(CountDifferentPixels(first, again), 0);
}

TEST_F(RenderTest, WritePngRoundTrips) {
  Renderer renderer(model_, 320, 240);
  const Image im = renderer.Render(data_, CameraView::kPerspective);
  const std::string path = TempPath("frame.png");
  WritePng(path, im);
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::vector<unsigned char> decoded;
  unsigned w = 0, h = 0;
  ASSERT_EQ(lodepng::decode(decoded, w, h, path, LCT_RGB, 8), 0u);
  EXPECT_EQ(w, 320u);
  EXPECT_EQ(h, 240u);
  EXPECT_EQ(decoded, im.rgb);
  std::filesystem::remove(path);
}

TEST(WritePngTest, NonexistentDirectoryThrowsWithPath) {
  Image im;
  im.width_px = 4;
  im.height_px = 2;
  im.rgb.assign(4 * 2 * 3, 128);
  const std::string path = "/nonexistent_hrisim_dir/sub/frame.png";
  try {
    WritePng(path, im);
    FAIL() << "WritePng did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(WritePngTest, MalformedImageThrows) {
  Image im;
  im.width_px = 4;
  im.height_px = 2;
  im.rgb.assign(5, 0);
  EXPECT_THROW(WritePng("/tmp/hrisim_bad.png", im), std::runtime_error);
}

// The agent body of kSceneXml drawn as a person in palette blue (#1f77b4).
SceneLook PersonLook(const mjModel* m, Background background) {
  SceneLook look;
  look.background = background;
  AgentLook a;
  a.name = "walker";
  a.body_id = mj_name2id(m, mjOBJ_BODY, "agent");
  a.human = true;
  a.radius_m = 0.25;
  const float blue[4] = {0x1f / 255.0f, 0x77 / 255.0f, 0xb4 / 255.0f, 1.0f};
  std::copy(blue, blue + 4, a.rgba);
  look.agents.push_back(a);
  return look;
}

// Pixel (column, row) of floor point (x, y) in a top view of `r` (the view is centred on the
// floor's footprint, kSceneXml's is centred on 0).
void FloorToPixel(const Renderer& r, double x, double y, int* col, int* row) {
  *col = static_cast<int>(std::lround(r.width_px() / 2.0 + x / r.top_metres_per_px()));
  *row = static_cast<int>(std::lround(r.height_px() / 2.0 - y / r.top_metres_per_px()));
}

const uint8_t* Pixel(const Image& im, int col, int row) {
  return im.rgb.data() + (static_cast<size_t>(row) * im.width_px + col) * 3;
}

TEST(ParseBackgroundTest, KnownAndUnknownNames) {
  Background b = Background::kFloor;
  EXPECT_TRUE(ParseBackground("white", &b));
  EXPECT_EQ(b, Background::kWhite);
  EXPECT_TRUE(ParseBackground("transparent", &b));
  EXPECT_EQ(b, Background::kTransparent);
  EXPECT_TRUE(ParseBackground("floor", &b));
  EXPECT_EQ(b, Background::kFloor);
  EXPECT_FALSE(ParseBackground("black", &b));
  EXPECT_EQ(b, Background::kFloor);
}

TEST_F(RenderTest, PersonFigureReplacesTheCapsuleInItsColours) {
  Renderer renderer(model_, 640, 480, PersonLook(model_, Background::kWhite));
  const Image im = renderer.Render(data_, CameraView::kTop);
  int col = 0, row = 0;
  FloorToPixel(renderer, -2.0, -1.0, &col, &row);
  const int reach = static_cast<int>(0.3 / renderer.top_metres_per_px());
  int shirt = 0, skin = 0, capsule_green = 0;
  for (int y = row - reach; y <= row + reach; ++y) {
    for (int x = col - reach; x <= col + reach; ++x) {
      const uint8_t* p = Pixel(im, x, y);
      if (p[2] > p[0] + 60 && p[2] > p[1] + 20) ++shirt;               // the palette's blue, shaded
      if (p[0] > 180 && p[0] > p[1] + 20 && p[1] > p[2] + 10) ++skin;  // the head
      if (p[1] > 200 && p[0] < 80 && p[2] < 80) ++capsule_green;       // the physics capsule's rgba
    }
  }
  EXPECT_GT(shirt, 40) << "no shirt in the agent's colour around the body";
  EXPECT_GT(skin, 10) << "no head";
  EXPECT_EQ(capsule_green, 0) << "the physics capsule is still drawn";
  // The model given to the renderer keeps its geoms as they were (the physics never changes).
  EXPECT_EQ(model_->geom_group[model_->body_geomadr[mj_name2id(model_, mjOBJ_BODY, "agent")]], 0);
}

TEST_F(RenderTest, GaitMovesWithDistanceWalkedOnlyWhenWalking) {
  Renderer renderer(model_, 320, 240, PersonLook(model_, Background::kWhite));
  FrameOverlays a, b;
  a.motion = {FigureMotion{0.0, 1.0}};
  b.motion = {FigureMotion{0.3, 1.0}};
  EXPECT_GT(CountDifferentPixels(renderer.Render(data_, CameraView::kPerspective, a),
                                 renderer.Render(data_, CameraView::kPerspective, b)),
            20);
  a.motion = {FigureMotion{0.0, 0.0}};
  b.motion = {FigureMotion{0.3, 0.0}};
  EXPECT_EQ(CountDifferentPixels(renderer.Render(data_, CameraView::kPerspective, a),
                                 renderer.Render(data_, CameraView::kPerspective, b)),
            0);
}

// A 2.5 m high, 0.2 m thick wall near the picture's edge: a perspective camera over the room
// would see its inner face as a band several pixels wide; the top view shows its top only.
TEST(RenderTopViewTest, TallWallShowsNoInnerFace) {
  constexpr const char* kWallXml = R"(<mujoco>
    <worldbody>
      <light pos="0 0 6" dir="0 0 -1"/>
      <geom name="floor" type="plane" size="5 4 0.1" rgba="0.8 0.8 0.8 1"/>
      <geom name="wall" type="box" pos="4.5 0 1.25" size="0.1 3 1.25" rgba="0.2 0.2 0.2 1"/>
    </worldbody>
  </mujoco>)";
  mjModel* m = LoadMjcfString(kWallXml, "wall scene").release();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  SceneLook look;
  look.background = Background::kWhite;
  Renderer renderer(m, 640, 480, look);
  const Image im = renderer.Render(d, CameraView::kTop);
  int col = 0, row = 0;
  FloorToPixel(renderer, 4.5, 0.0, &col, &row);
  int dark = 0;
  for (int x = 0; x < im.width_px; ++x) dark += Pixel(im, x, row)[0] < 200 ? 1 : 0;
  const double wall_px = 0.2 / renderer.top_metres_per_px();
  EXPECT_GE(dark, wall_px - 1.0);
  EXPECT_LE(dark, wall_px + 1.0) << "the wall's inner face shows: " << dark << " px for a " << wall_px
                                 << " px thick wall";
  mj_deleteData(d);
  mj_deleteModel(m);
}

// The scale bar's pixels against the scene's own metres: box_x of kSceneXml is 1 m wide.
TEST_F(RenderTest, ScaleBarLengthMatchesItsMetres) {
  SceneLook look;
  look.background = Background::kWhite;
  Renderer renderer(model_, 640, 480, look);
  FrameOverlays frame;
  frame.scale_bar = true;
  const Image im = renderer.Render(data_, CameraView::kTop, frame);
  const ScaleBar bar = renderer.last_scale_bar();
  ASSERT_GT(bar.length_m, 0.0);
  // Red box: the longest run of red pixels through its centre row.
  int col = 0, row = 0;
  FloorToPixel(renderer, 3.0, 0.0, &col, &row);
  int box_px = 0;
  for (int x = 0; x < im.width_px; ++x) {
    const uint8_t* p = Pixel(im, x, row);
    box_px += p[0] > 120 && p[1] < 60 && p[2] < 60 ? 1 : 0;
  }
  // The bar: the longest run of black pixels in the picture's bottom rows.
  int bar_px = 0;
  for (int y = im.height_px * 3 / 4; y < im.height_px; ++y) {
    int run = 0;
    for (int x = 0; x < im.width_px / 2; ++x) {
      const uint8_t* p = Pixel(im, x, y);
      run = p[0] < 40 && p[1] < 40 && p[2] < 40 ? run + 1 : 0;
      bar_px = std::max(bar_px, run);
    }
  }
  EXPECT_EQ(bar_px, bar.length_px);
  const double px_per_m = box_px / 1.0;
  EXPECT_NEAR(bar_px, bar.length_m * px_per_m, 0.02 * bar_px + 1.5)
      << "bar " << bar_px << " px claims " << bar.length_m << " m; the 1 m box is " << box_px << " px";
}

TEST_F(RenderTest, TransparentBackgroundHasAlpha) {
  SceneLook look;
  look.background = Background::kTransparent;
  Renderer renderer(model_, 320, 240, look);
  const Image im = renderer.Render(data_, CameraView::kTop);
  ASSERT_EQ(im.alpha.size(), 320u * 240u);
  const auto clear = std::count(im.alpha.begin(), im.alpha.end(), 0);
  EXPECT_GT(clear, 320 * 240 / 2) << "floor hidden: most of the picture is empty";
  EXPECT_LT(clear, 320 * 240) << "the boxes are drawn";
  const std::string path = TempPath("rgba.png");
  WritePng(path, im);
  std::vector<unsigned char> decoded;
  unsigned w = 0, h = 0;
  ASSERT_EQ(lodepng::decode(decoded, w, h, path, LCT_RGBA, 8), 0u);
  EXPECT_EQ(decoded[3], im.alpha[0]);
  std::filesystem::remove(path);
}

TEST_F(RenderTest, MultisamplingSmoothsEdges) {
  auto distinct = [](const Image& im) {
    std::set<uint32_t> colours;
    for (size_t i = 0; i + 2 < im.rgb.size(); i += 3) {
      colours.insert(im.rgb[i] << 16 | im.rgb[i + 1] << 8 | im.rgb[i + 2]);
    }
    return colours.size();
  };
  SceneLook plain, smooth;
  plain.background = smooth.background = Background::kWhite;
  smooth.multisamples = 4;
  Renderer b(model_, 640, 480, smooth);
  // A diagonal line: its edges cross pixels (the boxes' edges lie on the pixel grid).
  FrameOverlays frame;
  Polyline2 line;
  line.points_m = {{-4.0, 3.0}, {4.0, -2.0}};
  frame.lines.push_back(line);
  const Image soft = b.Render(data_, CameraView::kTop, frame);
  Renderer a(model_, 640, 480, plain);
  const Image sharp = a.Render(data_, CameraView::kTop, frame);
  EXPECT_GT(distinct(soft), distinct(sharp) + 10) << "edges not blended";
}

TEST_F(RenderTest, LegendShowsTheAgentsColour) {
  Renderer renderer(model_, 640, 480, PersonLook(model_, Background::kWhite));
  FrameOverlays frame;
  frame.legend = true;
  frame.time_stamp = true;
  frame.time_s = 12.5;
  const Image with = renderer.Render(data_, CameraView::kTop, frame);
  int swatch = 0;
  for (int y = 0; y < 60; ++y) {
    for (int x = with.width_px - 200; x < with.width_px; ++x) {
      const uint8_t* p = Pixel(with, x, y);
      swatch += p[0] == 0x1f && p[1] == 0x77 && p[2] == 0xb4 ? 1 : 0;
    }
  }
  EXPECT_GT(swatch, 20) << "no swatch in the agent's exact colour at the top right";
  const Image without = renderer.Render(data_, CameraView::kTop);
  int stamp = 0;  // dark text pixels at the top left
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 120; ++x) stamp += Pixel(with, x, y)[0] < 100 && Pixel(without, x, y)[0] > 200 ? 1 : 0;
  }
  EXPECT_GT(stamp, 20) << "no time stamp";
}

TEST(CroppedHeightTest, MatchesTheWallsAspect) {
  constexpr const char* kCorridorXml = R"(<mujoco>
    <worldbody>
      <geom type="plane" size="20 20 0.1"/>
      <geom type="box" pos="0 1 0.5" size="5 0.1 0.5"/>
      <geom type="box" pos="0 -1 0.5" size="5 0.1 0.5"/>
    </worldbody>
  </mujoco>)";
  mjModel* m = LoadMjcfString(kCorridorXml, "corridor").release();
  EXPECT_EQ(CroppedHeightPx(m, 1000), 220);  // walls 10 m x 2.2 m
  mj_deleteModel(m);
}

}  // namespace
}  // namespace hrisim

namespace hrisim {
namespace {

// The quoted "#rrggbb" strings of the list `name = [...]` in `file` (a JS const or a Python
// list, on one line or several).
std::vector<std::string> ColourList(const std::string& file, const std::string& name) {
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(name + " = [");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << name << " in " << file;
    return {};
  }
  const std::size_t end = text.find(']', at);
  std::vector<std::string> out;
  for (std::size_t q = text.find('"', at); q < end; q = text.find('"', q + 9)) out.push_back(text.substr(q + 1, 7));
  return out;
}

// One colour per agent in renders, the results browser and the plots (docs/renders.md#colours):
// the browser's and the plots' copies of the palette are the renderer's.
TEST(Palette, TheBrowserAndThePlotsUseTheRenderersColours) {
  const std::vector<std::string> robots(kRobotColours.begin(), kRobotColours.end());
  const std::vector<std::string> humans(kHumanColours.begin(), kHumanColours.end());
  const std::string js = std::string(HRISIM_SOURCE_DIR) + "/src/view/viewer.js";
  const std::string py = std::string(HRISIM_SOURCE_DIR) + "/scripts/plots/hrisim_plot.py";
  EXPECT_EQ(ColourList(js, "const kRobotColors"), robots);
  EXPECT_EQ(ColourList(js, "const kHumanColors"), humans);
  EXPECT_EQ(ColourList(py, "ROBOT_COLORS"), robots);
  EXPECT_EQ(ColourList(py, "HUMAN_COLORS"), humans);
}

}  // namespace
}  // namespace hrisim
