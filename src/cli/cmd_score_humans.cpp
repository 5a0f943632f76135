// hrisim score-humans: every human model walked as each recorded person, among the others
// replayed, and scored against the recording (issue 25 part 4; docs/human-validation.md).
// Writes OUT/scores.csv, OUT/scores.md, OUT/people.csv and, with scripts/plots/human_validation.py,
// OUT/plots/.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "analysis/human_validation.h"
#include "cli/commands.h"
#include "common/config.h"
#include "common/data_dir.h"
#include "common/io.h"
#include "common/subprocess.h"
#include "recordings/recording.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

// --replay's values.
ReplayOthers ParseReplayOthers(const std::string& v) {
  if (v == "everyone") return ReplayOthers::kEveryone;
  if (v == "strangers") return ReplayOthers::kStrangers;
  if (v == "nobody") return ReplayOthers::kNobody;
  throw ConfigError(fmt::format("--replay: expected everyone, strangers or nobody, got '{}'", v));
}

}  // namespace

CommandAction AddScoreHumansCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> scenes;
    std::string out, models, python = "/usr/bin/python3", scripts_dir, replay = "everyone";
    int jobs = 1;
    double min_track_s = 8.0, stuck_factor = 2.0;
    bool no_plots = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("score-humans", "score every human model against recorded people (docs/human-validation.md)");
  cmd->add_option("scenes", o->scenes, "recorded scene folders (models/recordings/eth ...)")->required();
  cmd->add_option("--out", o->out, "folder for scores.csv, scores.md, people.csv and plots/")->required();
  cmd->add_option("--models", o->models,
                  "comma-separated: constant_velocity, straight_line, walking, social_force (helbing2000), "
                  "social_force_surface, "
                  "social_force_centre, orca, power_law (default: all)");
  cmd->add_option("--jobs", o->jobs, "worker threads (results do not depend on it)")->check(CLI::Range(1, 256));
  cmd->add_option("--min-track", o->min_track_s, "score people with at least this much track [s] (8)")
      ->check(FiniteIn(0, 1e4));
  cmd->add_option("--stuck-factor", o->stuck_factor, "stuck: not arrived by this × the recorded duration (2)")
      ->check(FiniteIn(1, 100));
  cmd->add_option("--replay", o->replay,
                  "who replays around the scored person: everyone (the protocol), strangers (no group "
                  "mates) or nobody (the model alone); the last two are diagnostics");
  cmd->add_flag("--no-plots", o->no_plots, "skip scripts/plots/human_validation.py");
  cmd->add_option("--python", o->python, "Python with matplotlib and numpy (default: /usr/bin/python3)");
  cmd->add_option("--scripts", o->scripts_dir,
                  "folder of human_validation.py (default: ./scripts/plots, else hrisim's)");
  return [o] {
    HumanValidationOptions ho;
    for (std::size_t start = 0; start <= o->models.size() && !o->models.empty();) {
      const std::size_t comma = std::min(o->models.find(',', start), o->models.size());
      if (comma > start) ho.models.push_back(o->models.substr(start, comma - start));
      start = comma + 1;
    }
    ho.jobs = o->jobs;
    ho.min_track_s = o->min_track_s;
    ho.stuck_factor = o->stuck_factor;
    ho.replay_others = ParseReplayOthers(o->replay);
    ho.work_dir = (fs::path(o->out) / "worlds").string();
    ho.models_dir = fs::absolute(fs::path(DataDir()) / "models").string();
    std::string scripts = o->scripts_dir;
    if (scripts.empty())
      scripts = fs::is_directory("scripts/plots") ? "scripts/plots" : (fs::path(DataDir()) / "scripts/plots").string();
    const std::string script = (fs::path(scripts) / "human_validation.py").string();
    if (!o->no_plots && !fs::exists(script)) throw ConfigError(fmt::format("--scripts: {} not found", script));
    MakeDirectories(o->out);
    std::vector<SceneScores> scenes;
    for (const std::string& dir : o->scenes) {
      const Recording rec = LoadRecording(dir);
      scenes.push_back(ScoreScene(rec, fs::absolute(dir).lexically_normal().string(), ho));
      const SceneScores& s = scenes.back();
      fmt::print(
          "{}: {} people scored ({} left out: start or end within a body of a wall or pillar), {} models, "
          "{:.1f} s wall ({} jobs)\n",
          s.scene, s.people, s.left_out_at_obstacles, s.models.size(), s.wall_s, ho.jobs);
      std::fflush(stdout);
    }
    WriteFileAtomic((fs::path(o->out) / "scores.csv").string(), ScoresCsv(scenes));
    WriteFileAtomic((fs::path(o->out) / "scores.md").string(), ScoresMarkdown(scenes));
    WriteFileAtomic((fs::path(o->out) / "people.csv").string(), PeopleCsv(scenes));
    fmt::print("wrote {0}/scores.csv, {0}/scores.md, {0}/people.csv\n", o->out);
    if (o->no_plots) return 0;
    std::fflush(stdout);
    const int rc = RunToCompletion({o->python, script, o->out});
    if (rc != 0) {
      std::fprintf(stderr, "error: %s %s %s exited with %d\n", o->python.c_str(), script.c_str(), o->out.c_str(), rc);
      return 1;
    }
    return 0;
  };
}

}  // namespace hrisim
