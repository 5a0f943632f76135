// hrisim reproduce: runs the thesis' experiments (experiments/reproduce.h) into DIR/<experiment>/,
// then scripts/plots/report.py, which draws the figures into DIR/plots/ and writes DIR/REPORT.md,
// then DIR/index.html, the results browser (docs/results-browser.md).
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fmt/core.h>

#include "cli/commands.h"
#include "common/config_error.h"
#include "common/data_dir.h"
#include "common/subprocess.h"
#include "analysis/reproduce.h"

namespace fs = std::filesystem;

namespace hrisim {
namespace {

constexpr int kExitInterrupted = 130;

struct ReproduceCommandOptions {
  bool quick = false, full = false, ci = false;
  std::string out_dir = "results";
  std::optional<int> jobs;
  std::vector<std::string> only;
  std::optional<int> trials;
  bool resume = false;  // the default now; the flag stays for scripts that pass it
  bool overwrite = false;
  bool counterfactual = false;
  bool no_plots = false;
  std::string scenarios_dir;
  std::string scripts_dir;
  std::string python = "/usr/bin/python3";  // Debian's, with python3-matplotlib (not whatever is first on PATH)
  bool quiet = false;
};

std::atomic<bool> g_interrupted{false};
void OnInterrupt(int) { g_interrupted.store(true); }

// A folder relative to the working directory (the repository root, as in the README), else
// the one in hrisim's data (common/data_dir.h: the install prefix's share/hrisim, or the
// source tree of a build-tree binary).
std::string DefaultDir(const std::string& relative) {
  if (fs::is_directory(relative)) return relative;
  return (fs::path(DataDir()) / relative).string();
}

int Reproduce(const ReproduceCommandOptions& c) {
  if (c.quick + c.full + c.ci > 1) throw ConfigError("give one of --quick, --full, --ci");
  ReproduceOptions o;
  o.mode = c.full ? ReproductionMode::kFull : c.ci ? ReproductionMode::kCi : ReproductionMode::kQuick;
  o.out_dir = c.out_dir;
  o.scenarios_dir = c.scenarios_dir.empty() ? DefaultDir("scenarios") : c.scenarios_dir;
  o.jobs = c.jobs.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  for (const std::string& list : c.only) {
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t comma = std::min(list.find(',', start), list.size());
      if (comma > start) o.only.push_back(list.substr(start, comma - start));
      start = comma + 1;
    }
  }
  o.trials = c.trials;
  o.overwrite = c.overwrite;
  o.counterfactual = c.counterfactual;
  o.progress = !c.quiet;
  o.stop = &g_interrupted;
  const std::string scripts = c.scripts_dir.empty() ? DefaultDir("scripts/plots") : c.scripts_dir;
  const std::string report_script = (fs::path(scripts) / "report.py").string();
  if (!c.no_plots && !fs::exists(report_script))
    throw ConfigError(fmt::format("--scripts: {} not found", report_script));

  struct sigaction sa {};
  sa.sa_handler = OnInterrupt;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  fmt::print("reproduce ({}): experiments into {}/\n", ModeName(o.mode), o.out_dir);
  const ReproductionReport r = RunReproduction(o);
  std::size_t failed = 0;
  for (const ExperimentRun& e : r.experiments) failed += e.status == "failed";
  fmt::print("{} experiment(s) in {:.1f} s; wrote {}/reproduction.json\n", r.experiments.size(), r.wall_s, o.out_dir);
  if (r.interrupted) {
    std::fprintf(stderr, "interrupted: finished trials are in %s/<experiment>/trials.csv; continue with --resume\n",
                 o.out_dir.c_str());
    return kExitInterrupted;
  }
  int status = failed > 0 ? 1 : 0;
  if (!c.no_plots) {
    std::fflush(stdout);
    const int rc = RunToCompletion({c.python, report_script, o.out_dir});
    if (rc != 0) {
      std::fprintf(stderr, "error: %s %s %s exited with %d\n", c.python.c_str(), report_script.c_str(),
                   o.out_dir.c_str(), rc);
      return 1;
    }
  }
  try {
    WriteViewAndSay(o.out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: the results page: %s\n", e.what());
    status = 1;
  }
  for (const ExperimentRun& e : r.experiments)
    if (e.status == "failed") std::fprintf(stderr, "failed: %s: %s\n", e.id.c_str(), e.note.c_str());
  return status;
}

}  // namespace

CommandAction AddReproduceCommand(CLI::App& app) {
  auto o = std::make_shared<ReproduceCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "run the thesis' experiments E1-E5, plot them and write REPORT.md (see README \"Reproducing the thesis\")");
  cmd->add_flag("--quick", o->quick, "small trial counts, a few minutes on 2 cores (the default)");
  cmd->add_flag("--full", o->full, "the thesis' trial counts");
  cmd->add_flag("--ci", o->ci, "the smallest counts, for CI with baselines/ci.yaml");
  cmd->add_option("--out", o->out_dir, "output directory (default: results)");
  cmd->add_option("--jobs,-j", o->jobs, "worker threads (default: the number of cores)");
  cmd->add_option("--only", o->only, "experiment ids, comma-separated (e1-crossing,e5-lab-crossing,...)");
  cmd->add_option("--trials", o->trials, "repetitions per configuration for every experiment (overrides the mode)");
  cmd->add_flag("--resume", o->resume, "keep the finished trials in DIR (the default when the configurations match)");
  cmd->add_flag("--overwrite", o->overwrite, "replace results in DIR whose configurations differ from this run's");
  cmd->add_flag("--counterfactual", o->counterfactual,
                "pair every trial with the same seed's run without the robots (E3: without R, as its scenario says)");
  cmd->add_flag("--no-plots", o->no_plots, "run the experiments only (no plots, no REPORT.md)");
  cmd->add_option("--scenarios", o->scenarios_dir,
                  "folder of the scenario files (default: ./scenarios, else the source tree's)");
  cmd->add_option("--scripts", o->scripts_dir,
                  "folder of report.py (default: ./scripts/plots, else the source tree's)");
  cmd->add_option("--python", o->python, "Python with matplotlib and numpy (default: /usr/bin/python3)");
  cmd->add_flag("--quiet,-q", o->quiet, "no progress bars on stderr");
  return [o] { return Reproduce(*o); };
}

}  // namespace hrisim
