// hrisim render: off-screen (OSMesa) picture of a scenario at a given simulated time, with
// each agent's trajectory so far drawn on the floor.
#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>

#include "cli/commands.h"
#include "cli/overlays.h"
#include "render/png_encoder.h"
#include "common/config_error.h"
#include "batch/sweep.h"
#include "sim/trial.h"
#include "render/renderer.h"

namespace hrisim {
namespace {

struct RenderCommandOptions {
  std::string file;
  std::string out;
  std::optional<uint64_t> seed;
  std::string variant;
  double at_s = 0.0;
  std::string camera = "top";
  int width_px = 640;
  int height_px = 480;
  double frames_fps = 0.0;  // > 0: a frame sequence (and an MP4 when ffmpeg is there) into --out
  std::string video;        // with --frames-fps: FILE.mp4 or FILE.gif to encode (ffmpeg required)
};

bool HasFfmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

// The ffmpeg command that encodes DIR/frame_%05d.png into an MP4 (H.264 in yuv420p, which
// players expect; even sizes) or a GIF (its own 256-colour palette, as ffmpeg's palettegen
// documents). Only this run's `frames`: a reused directory may hold a longer run's after them.
std::string EncodeCommand(const std::string& dir, double fps, int frames, const std::string& video) {
  const bool gif = std::filesystem::path(video).extension() == ".gif";
  const std::string filter =
      gif ? "split[a][b];[a]palettegen[p];[b][p]paletteuse" : "scale=trunc(iw/2)*2:trunc(ih/2)*2,format=yuv420p";
  return fmt::format("ffmpeg -y -loglevel error -framerate {} -i '{}/frame_%05d.png' -frames:v {} -vf '{}' '{}'", fps,
                     dir, frames, filter, video);
}

// Frames from t = 0 to --at (the trial's end when --at is 0) into DIR/frame_NNNNN.png, encoded
// on their own thread; then --video, or DIR/video.mp4 when ffmpeg is installed (README
// "Commands": frame sequences for videos).
int RenderFrames(const RenderCommandOptions& o, const Scenario& s, Trial& trial, CameraView camera) {
  const double until_s = o.at_s > 0 ? o.at_s : s.timing.timeout_s;
  Renderer renderer(s.world->model(), o.width_px, o.height_px);
  int frame = 0;
  {
    PngEncoder encoder(8);
    for (double t = 0.0; t <= until_s + 1e-9; t = ++frame / o.frames_fps) {
      trial.RunUntil(t);
      encoder.Write(fmt::format("{}/frame_{:05d}.png", o.out, frame),
                    renderer.Render(trial.data(), camera, TrialOverlays(s, trial.Result())));
      if (trial.finished()) {
        ++frame;
        break;
      }
    }
    if (encoder.Finish() > 0) throw std::runtime_error(fmt::format("{}: some frames could not be written", o.out));
  }
  fmt::print("wrote {} frames to {} (t = 0 .. {:.2f} s at {} fps)\n", frame, o.out, trial.time_s(), o.frames_fps);
  if (o.video.empty() && !HasFfmpeg()) {
    fmt::print(stderr,
               "render: ffmpeg is not installed, so no video was made; the frames are kept in {} "
               "(bash scripts/install-deps.sh installs it)\n",
               o.out);
    return 0;
  }
  const std::string video = o.video.empty() ? o.out + "/video.mp4" : o.video;
  const std::string cmd = EncodeCommand(o.out, o.frames_fps, frame, video);
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error(fmt::format("--video: ffmpeg failed: {}", cmd));
  fmt::print("wrote {}\n", video);
  return 0;
}

int Render(const RenderCommandOptions& o) {
  CameraView camera;
  if (!ParseCameraView(o.camera, &camera))
    throw ConfigError(fmt::format("--camera: unknown view '{}'; expected top or perspective", o.camera));
  if (o.width_px < 16 || o.height_px < 16 || o.width_px > 4096 || o.height_px > 4096)
    throw ConfigError(fmt::format("--width/--height: {}x{} is outside 16..4096 pixels", o.width_px, o.height_px));
  if (o.at_s < 0) throw ConfigError("--at: time must be >= 0");
  if (o.frames_fps < 0 || o.frames_fps > 120) throw ConfigError("--frames-fps: expected 0..120");
  const std::string dir = std::filesystem::path(o.out).parent_path().string();
  std::error_code ec;
  if (o.frames_fps == 0 && !dir.empty() && !std::filesystem::is_directory(dir, ec))
    throw ConfigError(fmt::format("--out: directory '{}' does not exist", dir));
  // Before any work: the PNG would be rendered, then fail to replace the directory.
  if (o.frames_fps == 0 && std::filesystem::is_directory(o.out, ec))
    throw ConfigError(fmt::format("--out: '{}' is a directory; without --frames-fps it names the PNG to write", o.out));
  if (o.frames_fps > 0 && std::filesystem::exists(o.out, ec) && !std::filesystem::is_directory(o.out, ec))
    throw ConfigError(
        fmt::format("--out: with --frames-fps, '{}' names the frames' directory, but it is a file", o.out));
  if (!o.video.empty()) {
    const std::string ext = std::filesystem::path(o.video).extension().string();
    if (o.frames_fps == 0) throw ConfigError("--video: needs --frames-fps (the frames it encodes)");
    if (ext != ".mp4" && ext != ".gif")
      throw ConfigError(fmt::format("--video: '{}' must end in .mp4 or .gif", o.video));
    if (std::filesystem::is_directory(o.video, ec))
      throw ConfigError(fmt::format("--video: '{}' is a directory; expected the video file to write", o.video));
    // Before any work: frames without the video asked for would be a silent half-result.
    if (!HasFfmpeg())
      throw std::runtime_error(fmt::format(
          "--video: ffmpeg is not installed, so '{}' cannot be encoded (bash scripts/install-deps.sh installs it)",
          o.video));
  }
  const Sweep sweep = LoadSweep(o.file);
  const SweepConfiguration& config = FindConfiguration(sweep, o.variant);
  const Scenario& s = config.scenario;
  TrialOptions options;
  options.record_trajectory = true;
  Trial trial(s, o.seed.value_or(TrialSeed(s.seed, config.variant, config.point_text, 0)), options);
  if (o.frames_fps > 0) {
    std::filesystem::create_directories(o.out);  // throws with the path and the reason
    return RenderFrames(o, s, trial, camera);
  }
  trial.RunUntil(o.at_s);
  Renderer renderer(s.world->model(), o.width_px, o.height_px);
  WritePng(o.out, renderer.Render(trial.data(), camera, TrialOverlays(s, trial.Result())));
  fmt::print("wrote {} ({}x{}, t = {:.2f} s)\n", o.out, o.width_px, o.height_px, trial.time_s());
  return 0;
}

}  // namespace

CommandAction AddRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* render = app.add_subcommand("render", "render a scenario off-screen (OSMesa) to a PNG");
  render->add_option("scenario", o->file, "scenario YAML file")->required();
  render->add_option("--out", o->out, "PNG file to write")->required();
  render->add_option("--at", o->at_s, "simulated time to render at [s]")->check(FiniteIn(0, 1e6));
  render->add_option("--camera", o->camera, "top | perspective");
  render->add_option("--width", o->width_px, "image width [px]");
  render->add_option("--height", o->height_px, "image height [px]");
  render->add_option("--seed", o->seed, "trial seed (default: the variant's first trial)")->check(SeedText());
  render->add_option("--variant", o->variant, "variant of the scenario (default: the first)");
  render
      ->add_option("--frames-fps", o->frames_fps,
                   "write a frame sequence at this rate into the directory --out, created when missing (and "
                   "video.mp4 with ffmpeg)")
      ->check(FiniteIn(0, 120));
  render->add_option("--video", o->video, "with --frames-fps: encode the frames into FILE.mp4 or FILE.gif (ffmpeg)");
  return [o] { return Render(*o); };
}

}  // namespace hrisim
