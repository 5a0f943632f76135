#include <gtest/gtest.h>
#include <lodepng.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "render/renderer.h"
#include "world/world.h"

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

}  // namespace
}  // namespace hrisim
