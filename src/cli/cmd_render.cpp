// hrisim render: off-screen (OSMesa) picture of a scenario at a given simulated time, with
// each agent's trajectory so far drawn on the floor, in the figure styles of docs/renders.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "cli/commands.h"
#include "batch/trial_drawing.h"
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
  std::string background = "floor";
  bool crop = false;
  std::string overlay;  // comma list of scale, legend, time
  std::string style = "frame";
  double interval_s = 2.0;
  int trials = 1;
  int msaa = 4;
};

// The checked options that shape the picture.
struct Look {
  CameraView camera = CameraView::kTop;
  SceneLook scene;
  TrialDrawing drawing;
  int width_px = 0;
  int height_px = 0;
};

Look ParseLook(const RenderCommandOptions& o, const Scenario& s) {
  Look look;
  if (!ParseCameraView(o.camera, &look.camera))
    throw ConfigError(fmt::format("--camera: unknown view '{}'; expected top or perspective", o.camera));
  Background background;
  if (!ParseBackground(o.background, &background))
    throw ConfigError(
        fmt::format("--background: unknown background '{}'; expected floor, white or transparent", o.background));
  if (!ParseRenderStyle(o.style, &look.drawing.style))
    throw ConfigError(fmt::format("--style: unknown style '{}'; expected frame, footprints or plan", o.style));
  look.drawing.interval_s = o.interval_s;
  std::string rest = o.overlay;
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string item = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    if (item == "scale") {
      look.drawing.scale_bar = true;
    } else if (item == "legend") {
      look.drawing.legend = true;
    } else if (item == "time") {
      look.drawing.time_stamp = true;
    } else if (item != "none") {
      throw ConfigError(
          fmt::format("--overlay: unknown overlay '{}'; expected a comma list of scale, legend, time", item));
    }
  }
  look.width_px = o.width_px;
  look.height_px = o.height_px;
  if (o.crop) {
    if (look.camera != CameraView::kTop) throw ConfigError("--crop: only for --camera top");
    // The largest picture of the scene's aspect ratio within --width x --height.
    const int cropped_h = CroppedHeightPx(s.world->model(), o.width_px);
    if (cropped_h <= o.height_px) {
      look.height_px = cropped_h;
    } else {
      look.width_px =
          std::max(16, static_cast<int>(std::lround(static_cast<double>(o.width_px) * o.height_px / cropped_h)));
    }
  }
  look.scene = TrialSceneLook(s, background, o.crop, o.msaa);
  return look;
}

// --trials N: the configuration's trials 1 .. N-1 (0 is the one drawn), run to their ends.
std::vector<TrialResult> OtherTrials(const RenderCommandOptions& o, const SweepConfiguration& config) {
  std::vector<TrialResult> others;
  TrialOptions options;
  options.record_trajectory = true;
  for (int k = 1; k < o.trials; ++k) {
    Trial trial(config.scenario, TrialSeed(config.scenario.seed, config.variant, config.point_text, k), options);
    trial.RunUntil(config.scenario.timing.timeout_s);
    others.push_back(trial.Result());
  }
  return others;
}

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
int RenderFrames(const RenderCommandOptions& o, const Scenario& s, Trial& trial, const Look& look,
                 const std::vector<TrialResult>& others) {
  const double until_s = o.at_s > 0 ? o.at_s : s.timing.timeout_s;
  Renderer renderer(s.world->model(), look.width_px, look.height_px, look.scene);
  int frame = 0;
  double render_s = 0.0;  // wall time in Render (drawing the frame and its overlays, read-back)
  {
    PngEncoder encoder(8);
    for (double t = 0.0; t <= until_s + 1e-9; t = ++frame / o.frames_fps) {
      trial.RunUntil(t);
      const auto start = std::chrono::steady_clock::now();
      Image image =
          renderer.Render(trial.data(), look.camera, TrialFrame(s, trial.Result(), trial.data(), look.drawing, others));
      render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      encoder.Write(fmt::format("{}/frame_{:05d}.png", o.out, frame), std::move(image));
      if (trial.finished()) {
        ++frame;
        break;
      }
    }
    if (encoder.Finish() > 0) throw std::runtime_error(fmt::format("{}: some frames could not be written", o.out));
  }
  fmt::print("wrote {} frames to {} (t = 0 .. {:.2f} s at {} fps; {:.1f} ms a frame to render)\n", frame, o.out,
             trial.time_s(), o.frames_fps, 1000.0 * render_s / std::max(frame, 1));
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
  if (o.width_px < 16 || o.height_px < 16 || o.width_px > 4096 || o.height_px > 4096)
    throw ConfigError(fmt::format("--width/--height: {}x{} is outside 16..4096 pixels", o.width_px, o.height_px));
  if (o.at_s < 0) throw ConfigError("--at: time must be >= 0");
  if (o.frames_fps < 0 || o.frames_fps > 120) throw ConfigError("--frames-fps: expected 0..120");
  if (o.trials < 1 || o.trials > 1000) throw ConfigError(fmt::format("--trials: {} is outside 1..1000", o.trials));
  if (o.msaa != 0 && o.msaa != 1 && o.msaa != 2 && o.msaa != 4 && o.msaa != 8)
    throw ConfigError(fmt::format("--msaa: {} samples; expected 0, 1, 2, 4 or 8", o.msaa));
  if (!(o.interval_s > 0)) throw ConfigError("--interval: must be > 0 seconds");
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
  const Look look = ParseLook(o, s);
  const std::vector<TrialResult> others = OtherTrials(o, config);
  TrialOptions options;
  options.record_trajectory = true;
  Trial trial(s, o.seed.value_or(TrialSeed(s.seed, config.variant, config.point_text, 0)), options);
  if (o.frames_fps > 0) {
    std::filesystem::create_directories(o.out);  // throws with the path and the reason
    return RenderFrames(o, s, trial, look, others);
  }
  trial.RunUntil(o.at_s);
  Renderer renderer(s.world->model(), look.width_px, look.height_px, look.scene);
  WritePng(o.out, renderer.Render(trial.data(), look.camera,
                                  TrialFrame(s, trial.Result(), trial.data(), look.drawing, others)));
  fmt::print("wrote {} ({}x{}, t = {:.2f} s)\n", o.out, look.width_px, look.height_px, trial.time_s());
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
  render->add_option("--background", o->background,
                     "floor (the world's own) | white (a white floor and page) | transparent (RGBA PNG)");
  render->add_flag("--crop", o->crop,
                   "top view: fit the walls, and shrink --width or --height to their aspect ratio (no empty bands)");
  render->add_option("--overlay", o->overlay, "comma list of scale (bar in metres), legend (agents), time (stamp)");
  render->add_option("--style", o->style,
                     "frame | footprints (circles every --interval, earlier ones dashed; Fig 3.11, 3.14) | plan "
                     "(trails with positions every --interval and the current plans; Fig 3.17)");
  render->add_option("--interval", o->interval_s, "footprints and position marks: one every S seconds (default 2)")
      ->check(FiniteIn(0, 1e6));
  render->add_option("--trials", o->trials,
                     "also run the configuration's next N-1 trials and draw their trails faintly underneath "
                     "(Fig 3.17b)");
  render->add_option("--msaa", o->msaa, "multisample anti-aliasing: samples a pixel, 0 (off), 2, 4 (default) or 8");
  return [o] { return Render(*o); };
}

}  // namespace hrisim
