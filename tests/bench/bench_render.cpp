// One render frame (docs/renders.md#speed-and-size): the kitchen at t = 20 s and the crowd at
// t = 10 s with their trails, at 640 x 480 and 1280 x 960, without and with 4x multisampling.
// No target: llvmpipe's speed is the machine's; the figures show what multisampling and size cost.
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "batch/sweep.h"
#include "batch/trial_drawing.h"
#include "render/renderer.h"
#include "sim/trial.h"
#include "test_paths.h"

namespace hrisim {
namespace {

struct RenderScene {
  Sweep sweep;
  std::unique_ptr<Trial> trial;
};

// scenarios/NAME.yaml's first trial run to `at_s`, once per benchmark run.
RenderScene& SceneAt(const std::string& name, double at_s) {
  static std::map<std::string, RenderScene> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    RenderScene scene{LoadSweep(std::string(HRISIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml"), nullptr};
    it = cache.emplace(name, std::move(scene)).first;
    const Scenario& s = it->second.sweep.configurations.front().scenario;
    TrialOptions options;
    options.record_trajectory = true;
    it->second.trial = std::make_unique<Trial>(s, s.seed, options);
    it->second.trial->RunUntil(at_s);
  }
  return it->second;
}

void BM_RenderFrame(benchmark::State& state, std::string name, double at_s, int width_px, int height_px,
                    int multisamples) {
  RenderScene& scene = SceneAt(name, at_s);
  const Scenario& s = scene.sweep.configurations.front().scenario;
  Renderer renderer(s.world->model(), width_px, height_px, TrialSceneLook(s, Background::kFloor, false, multisamples));
  const FrameOverlays frame = TrialFrame(s, scene.trial->Result(), scene.trial->data());
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(scene.trial->data(), CameraView::kTop, frame));
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(BM_RenderFrame, kitchen_640_msaa0, "e3-kitchen", 20.0, 640, 480, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, kitchen_640_msaa4, "e3-kitchen", 20.0, 640, 480, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, kitchen_1280_msaa0, "e3-kitchen", 20.0, 1280, 960, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, kitchen_1280_msaa4, "e3-kitchen", 20.0, 1280, 960, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, crowd_640_msaa0, "crowd-crossing", 10.0, 640, 480, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, crowd_640_msaa4, "crowd-crossing", 10.0, 640, 480, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, crowd_1280_msaa0, "crowd-crossing", 10.0, 1280, 960, 0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, crowd_1280_msaa4, "crowd-crossing", 10.0, 1280, 960, 4)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hrisim
