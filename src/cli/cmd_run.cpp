// hrisim run: every trial of a scenario or sweep (variants × sweep points × repetitions), or one
// shard of them, on worker threads → DIR/trials.csv, summary.csv, manifest.yaml, and on
// request timeseries/ (with index.html, the results browser) and renders/.
#include <signal.h>
#include <stdlib.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fmt/core.h>

#include "cli/commands.h"
#include "batch/trial_drawing.h"
#include "common/config_error.h"
#include "common/io.h"
#include "batch/runner.h"
#include "batch/sweep.h"
#include "render/png_encoder.h"
#include "render/renderer.h"

namespace hrisim {
namespace {

constexpr int kExitInterrupted = 130;  // the shell's convention for SIGINT

struct RunCommandOptions {
  std::string file;
  std::vector<std::string> sets;
  std::vector<std::string> variants;
  std::optional<int> trials;
  std::optional<uint64_t> seed;
  std::optional<int> jobs;
  std::string out_dir;
  std::string shard = "0/1";
  bool resume = false;
  bool overwrite = false;
  bool timeseries = false;
  bool counterfactual = false;
  bool render = false;
  bool quiet = false;
};

// A signal handler can only reach static storage: the one flag hrisim keeps outside main.
std::atomic<bool> g_interrupted{false};
void OnInterrupt(int) { g_interrupted.store(true); }

void InstallInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnInterrupt;
  sa.sa_flags = SA_RESETHAND;  // a second Ctrl-C ends the process at once
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);  // Slurm's scancel and time limits send SIGTERM first
}

// Top-down picture of each trial's end with every agent's trajectory (colours as `hrisim
// render`). One Renderer per worker thread (OSMesa contexts are per thread), remade when the
// model changes. Creating and destroying OSMesa contexts from several threads at once races
// inside Mesa and LLVM (ThreadSanitizer), so that is serialized by `gl_mutex`; rendering is not.
TrialObserver MakeRenderObserver(const std::string& dir, PngEncoder* encoder, std::shared_ptr<std::mutex> gl_mutex) {
  struct State {
    std::shared_ptr<std::mutex> gl_mutex;
    std::unique_ptr<Renderer> renderer;
    const mjModel* model = nullptr;
    ~State() {
      std::lock_guard<std::mutex> lock(*gl_mutex);
      renderer.reset();
    }
  };
  auto state = std::make_shared<State>();
  state->gl_mutex = std::move(gl_mutex);
  return
      [state, dir, encoder](const SweepConfiguration& c, const TrialSpec& t, const Trial& trial, const TrialResult& r) {
        const Scenario& s = c.scenario;
        if (!state->renderer || state->model != s.world->model()) {
          std::lock_guard<std::mutex> lock(*state->gl_mutex);
          state->renderer.reset();
          state->renderer = std::make_unique<Renderer>(s.world->model(), 640, 480, TrialSceneLook(s));
          state->model = s.world->model();
        }
        encoder->Write(fmt::format("{}/{}.png", dir, TrialFileStem(t.id)),
                       state->renderer->Render(trial.data(), CameraView::kTop, TrialFrame(s, r, trial.data())));
      };
}

int Run(const RunCommandOptions& o) {
  // Every check before anything is written.
  const ShardSpec shard = ParseShard(o.shard);
  if (o.jobs && *o.jobs < 1) throw ConfigError(fmt::format("--jobs: must be >= 1, got {}", *o.jobs));
  const Sweep sweep = LoadSweep(
      o.file, {o.sets, o.trials, o.seed, o.counterfactual, o.variants, o.quiet ? nullptr : ConfigurationProgress()});

  RunnerOptions ro;
  ro.out_dir = o.out_dir.empty() ? "results/" + sweep.configurations.front().scenario.name : o.out_dir;
  ro.jobs = o.jobs.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  ro.shard = shard;
  ro.resume = o.resume;
  ro.overwrite = o.overwrite;
  ro.timeseries = o.timeseries;
  ro.progress = !o.quiet;
  ro.stop = &g_interrupted;
  std::unique_ptr<PngEncoder> encoder;
  if (o.render) {
    // llvmpipe starts a thread per core for every context: with one context per worker that
    // oversubscribes the cores the trials run on. Set before any thread exists.
    setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
    encoder = std::make_unique<PngEncoder>(2 * static_cast<std::size_t>(ro.jobs));
    const std::string dir = ro.out_dir + "/renders";
    ro.record_trajectory = true;
    ro.make_observer = [dir, png = encoder.get(), gl_mutex = std::make_shared<std::mutex>()] {
      MakeDirectories(dir);
      return MakeRenderObserver(dir, png, gl_mutex);
    };
  }
  InstallInterruptHandlers();
  const RunnerReport r = RunSweep(sweep, ro);
  const std::size_t png_failures = encoder ? encoder->Finish() : 0;

  std::string counts;
  for (const auto& [outcome, n] : r.outcomes) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, outcome);
  fmt::print("{}: {} of {} trials in {}{} ({} run now, {} resumed) in {:.1f} s: {}\n", sweep.file, r.resumed + r.ran,
             r.total, ro.out_dir, shard.count > 1 ? " (shard " + shard.Text() + ")" : "", r.ran, r.resumed, r.wall_s,
             counts.empty() ? "none" : counts);
  if (r.counterfactual_wall_s > 0)
    fmt::print("counterfactual runs: {:.1f} s of trial time next to {:.1f} s for the trials themselves ({:.0f} %)\n",
               r.counterfactual_wall_s, r.trial_wall_s,
               100.0 * r.counterfactual_wall_s / std::max(1e-9, r.trial_wall_s));
  fmt::print("wrote {0}/trials.csv, {0}/summary.csv, {0}/manifest.yaml\n", ro.out_dir);
  if (!r.complete) {
    std::fprintf(stderr, "interrupted: %zu of %zu trials are in %s/trials.csv; continue with --resume\n",
                 r.resumed + r.ran, r.total, ro.out_dir.c_str());
    return kExitInterrupted;
  }
  bool view_failed = false;
  if (o.timeseries) {
    try {
      WriteViewAndSay(ro.out_dir);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: the results page: %s\n", e.what());
      view_failed = true;
    }
  }
  return r.errors > 0 || r.observer_failures > 0 || png_failures > 0 || view_failed ? 1 : 0;
}

}  // namespace

CommandAction AddRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* run =
      app.add_subcommand("run", "run the trials of a scenario or sweep; write trials.csv, summary.csv, manifest.yaml");
  run->add_option("scenario", o->file, "scenario or sweep YAML file")->required();
  run->add_option("--set", o->sets, "override PATH=VALUE (dotted path, YAML value); repeatable")
      ->allow_extra_args(false);
  run->add_option("--add-variant", o->variants,
                  "add a variant NAME=PATH=VALUE[,PATH=VALUE...] beside the file's (the file as is stays as "
                  "`default` when it has none); repeatable")
      ->allow_extra_args(false);
  run->add_option("--trials", o->trials, "repetitions per configuration (default: the file's `trials`, else 1)");
  run->add_option("--seed", o->seed, "the scenario's seed (same as --set seed=N)")->check(SeedText());
  run->add_flag(
      "--counterfactual", o->counterfactual,
      "pair every trial with the same seed's run without the robots (or the scenario's counterfactual.remove)");
  run->add_option("--jobs,-j", o->jobs, "worker threads (default: the number of cores)");
  run->add_option("--out", o->out_dir, "output directory (default: results/<scenario name>)");
  run->add_option("--shard", o->shard, "run shard I of N (0-based: 0/4 ... 3/4): trials whose index % N == I");
  run->add_flag("--resume", o->resume, "keep the trials already in DIR/trials.csv (same configuration hash)");
  run->add_flag("--overwrite", o->overwrite,
                "replace the results already in DIR (without it or --resume, finished trials there are refused)");
  run->add_flag("--timeseries", o->timeseries,
                "write timeseries/<trial>.csv (poses, speeds, plans) and index.html (replays)");
  run->add_flag("--render", o->render, "write renders/<trial>.png (top-down, trajectories)");
  run->add_flag("--quiet,-q", o->quiet, "no progress on stderr");
  return [o] { return Run(*o); };
}

}  // namespace hrisim
