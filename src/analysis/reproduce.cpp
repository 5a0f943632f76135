#include "analysis/reproduce.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/core.h>
#include <mujoco/mujoco.h>

#include "common/build_info.h"
#include "common/config.h"
#include "common/config_error.h"
#include "common/io.h"
#include "common/json.h"
#include "batch/manifest.h"
#include "batch/runner.h"
#include "batch/sweep.h"

namespace fs = std::filesystem;

namespace hrisim {

const char* ModeName(ReproductionMode mode) {
  switch (mode) {
    case ReproductionMode::kCi:
      return "ci";
    case ReproductionMode::kQuick:
      return "quick";
    case ReproductionMode::kFull:
      return "full";
  }
  return "?";
}

const ModeCounts& ExperimentPlan::For(ReproductionMode mode) const {
  return mode == ReproductionMode::kFull ? full : mode == ReproductionMode::kQuick ? quick : ci;
}

std::string ExperimentsFile(const std::string& scenarios_dir) {
  return (fs::path(scenarios_dir) / "experiments.yaml").string();
}

std::vector<ExperimentPlan> LoadExperiments(const std::string& file) {
  const ConfigNode root = LoadYamlFile(file);
  root.CheckKeys({"experiments"});
  const ConfigNode list = root["experiments"];
  if (!list.IsSequence() || list.size() == 0) list.Fail("expected a list of experiments");
  std::vector<ExperimentPlan> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const ConfigNode e = list.At(i);
    e.CheckKeys({"id", "title", "thesis", "trials", "timeseries", "plan_sequence"});
    ExperimentPlan p;
    p.id = e["id"].AsString();
    p.title = e["title"].AsString();
    p.thesis = e["thesis"].AsString();
    const ConfigNode trials = e["trials"];
    trials.CheckKeys({"full", "quick", "ci"});
    ModeCounts* modes[] = {&p.full, &p.quick, &p.ci};
    const char* names[] = {"full", "quick", "ci"};
    for (int m = 0; m < 3; ++m) {
      modes[m]->trials = trials[names[m]].AsInt();
      if (modes[m]->trials < 1) trials[names[m]].Fail("trials must be >= 1");
    }
    if (e.Has("timeseries")) {
      const ConfigNode ts = e["timeseries"];
      ts.CheckKeys({"full", "quick", "ci"});
      for (int m = 0; m < 3; ++m) {
        if (!ts.Has(names[m])) continue;
        const ConfigNode n = ts[names[m]];
        modes[m]->timeseries_trials = n.AsString() == "all" ? -1 : n.AsInt();
        if (modes[m]->timeseries_trials < -1) n.Fail("expected 'all' or a count >= 0");
      }
    }
    if (e.Has("plan_sequence")) {
      const ConfigNode ps = e["plan_sequence"];
      ps.CheckKeys({"variant", "agent"});
      PlanSequenceConfig c;
      c.variant = ps["variant"].AsString();
      c.agent = ps["agent"].AsString();
      p.plan_sequence = c;
    }
    for (const ExperimentPlan& other : out)
      if (other.id == p.id) e["id"].Fail(fmt::format("experiment '{}' is listed twice", p.id));
    out.push_back(p);
  }
  return out;
}

ReproductionReport RunReproduction(const ReproduceOptions& o) {
  const std::vector<ExperimentPlan> plans = LoadExperiments(ExperimentsFile(o.scenarios_dir));
  for (const std::string& id : o.only) {
    const bool known = std::any_of(plans.begin(), plans.end(), [&](const ExperimentPlan& p) { return p.id == id; });
    if (!known) {
      std::string ids;
      for (const ExperimentPlan& p : plans) ids += (ids.empty() ? "" : ", ") + p.id;
      throw ConfigError(fmt::format("--only: unknown experiment '{}'; known: {}", Printable(id), ids));
    }
  }
  if (o.trials && *o.trials < 1) throw ConfigError(fmt::format("--trials: must be >= 1, got {}", *o.trials));
  if (o.jobs < 1) throw ConfigError(fmt::format("--jobs: must be >= 1, got {}", o.jobs));

  // Every experiment's sweep and output directory checked before the first one runs.
  std::error_code ec;
  if (fs::exists(o.out_dir, ec) && !fs::is_directory(o.out_dir, ec))
    throw ConfigError(fmt::format("--out: {} exists and is not a directory", o.out_dir));
  std::map<std::string, bool> resume;  // by experiment id
  WorldCache worlds;                   // one compiled world per distinct model, over every experiment
  for (const ExperimentPlan& plan : plans) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), plan.id) == o.only.end()) continue;
    const std::string file = (fs::path(o.scenarios_dir) / (plan.id + ".yaml")).string();
    const fs::path manifest = fs::path(o.out_dir) / plan.id / "manifest.yaml";
    if (!fs::exists(file, ec) || !fs::exists(manifest, ec)) continue;
    SweepOverrides overrides;
    overrides.trials = o.trials.value_or(plan.For(o.mode).trials);
    overrides.counterfactual = o.counterfactual;
    const std::string hash = LoadSweep(file, overrides, &worlds).configuration_hash;
    const std::string old = ReadManifest(manifest.string()).configuration_hash;
    if (hash == old)
      resume[plan.id] = true;
    else if (!o.overwrite)
      throw ConfigError(
          fmt::format("{}: configuration hash {} differs from this run's {} ({} mode, the scenario or "
                      "its world changed); choose another --out or pass --overwrite",
                      manifest.string(), old, hash, ModeName(o.mode)));
  }

  const auto t0 = std::chrono::steady_clock::now();
  ReproductionReport report;
  MakeDirectories(o.out_dir);
  for (const ExperimentPlan& plan : plans) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), plan.id) == o.only.end()) continue;
    if (o.stop && o.stop->load()) {
      report.interrupted = true;
      break;
    }
    ExperimentRun run;
    run.id = plan.id;
    run.file = (fs::path(o.scenarios_dir) / (plan.id + ".yaml")).string();
    const ModeCounts counts = plan.For(o.mode);
    run.trials_per_configuration = o.trials.value_or(counts.trials);
    run.timeseries_trials = counts.timeseries_trials < 0
                                ? run.trials_per_configuration
                                : std::min(counts.timeseries_trials, run.trials_per_configuration);
    if (!fs::exists(run.file, ec)) {
      run.status = "skipped";
      run.note = fmt::format("{} not found", run.file);
      fmt::print("{}: skipped ({})\n", plan.id, run.note);
      report.experiments.push_back(std::move(run));
      continue;
    }
    const auto e0 = std::chrono::steady_clock::now();
    try {
      SweepOverrides overrides;
      overrides.trials = run.trials_per_configuration;
      overrides.counterfactual = o.counterfactual;
      const Sweep sweep = LoadSweep(run.file, overrides, &worlds);
      run.configurations = static_cast<int>(sweep.configurations.size());
      const std::string dir = (fs::path(o.out_dir) / plan.id).string();
      RunnerOptions ro;
      ro.out_dir = dir;
      ro.jobs = o.jobs;
      ro.resume = resume.count(plan.id) > 0;
      ro.overwrite = o.overwrite;  // a differing run there was refused above
      ro.timeseries = run.timeseries_trials > 0;
      ro.timeseries_repetitions = run.timeseries_trials;  // the first repetitions, recorded as they run
      ro.progress = o.progress;
      ro.stop = o.stop;
      fmt::print("{}: {} configuration(s) x {} trials ({})\n", plan.id, run.configurations,
                 run.trials_per_configuration, run.file);
      std::fflush(stdout);
      const RunnerReport r = RunSweep(sweep, ro);
      run.trials = r.resumed + r.ran;
      run.counterfactual_wall_s = r.counterfactual_wall_s;
      run.ran = r.ran;
      run.sim_s = r.sim_s;
      run.sweep_wall_s = r.wall_s;
      for (const auto& [outcome, n] : r.outcomes) run.outcomes.emplace_back(outcome, n);
      run.status = r.errors > 0 ? "failed" : "ran";
      if (r.errors > 0) run.note = fmt::format("{} trial(s) ended in error (see the message column)", r.errors);
      if (!r.complete) {
        run.status = "interrupted";
        report.interrupted = true;
      }
      if (r.complete && plan.plan_sequence) {
        PlanSequenceConfig c = *plan.plan_sequence;
        c.max_trials = std::min(c.max_trials, run.trials_per_configuration);
        std::string why;
        try {
          const PlanSequence seq = FindPlanSequence(sweep, c);
          WritePlanSequence(dir, seq);
          if (seq.found)
            fmt::print("{}: Fig 3.18 from trial {} at t = {:.1f}, {:.1f}, {:.1f} s\n", plan.id, seq.trial_id,
                       seq.moments[0].t_s, seq.moments[1].t_s, seq.moments[2].t_s);
          why = seq.note;
          if (seq.found) why.clear();
        } catch (const std::exception& e) {
          why = e.what();
        }
        if (!why.empty()) run.note += fmt::format("{}Fig 3.18 not drawn: {}", run.note.empty() ? "" : "; ", why);
      }
    } catch (const ConfigError& e) {
      run.status = "failed";
      run.note = e.what();
      fmt::print(stderr, "{}: failed: {}\n", plan.id, e.what());
    }
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - e0).count();
    std::string counts_text;
    for (const auto& [outcome, n] : run.outcomes)
      counts_text += fmt::format("{}{} {}", counts_text.empty() ? "" : ", ", n, outcome);
    if (run.status != "failed" || !run.outcomes.empty())
      fmt::print("{}: {} trials in {:.1f} s{}: {}; {:.2f} trials/s, real-time factor {:.1f} ({:.0f} simulated s)\n",
                 plan.id, run.trials, run.wall_s,
                 run.counterfactual_wall_s > 0
                     ? fmt::format(" (counterfactual runs {:.1f} s of it)", run.counterfactual_wall_s)
                     : "",
                 counts_text.empty() ? "none" : counts_text, run.trials_per_s(), run.realtime_factor(), run.sim_s);
    std::fflush(stdout);
    report.experiments.push_back(std::move(run));
    if (report.interrupted) break;
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WriteFileAtomic((fs::path(o.out_dir) / "reproduction.json").string(), FormatReproductionJson(o, report));
  return report;
}

std::string FormatReproductionJson(const ReproduceOptions& o, const ReproductionReport& report) {
  std::string s = "{\n";
  s += fmt::format("  \"mode\": {},\n", JsonString(ModeName(o.mode)));
  s += fmt::format("  \"jobs\": {},\n", o.jobs);
  s += fmt::format("  \"experiments_file\": {},\n",
                   JsonString(fs::absolute(ExperimentsFile(o.scenarios_dir)).lexically_normal().string()));
  s += fmt::format("  \"hrisim_version\": {},\n", JsonString(HrisimVersion()));
  s += fmt::format("  \"mujoco_version\": {},\n", JsonString(mj_versionString()));
  s += fmt::format("  \"git_revision\": {},\n", JsonString(HrisimGitRevision()));
  s += fmt::format("  \"host\": {},\n", JsonString(HostName()));
  s += fmt::format("  \"end_utc\": {},\n", JsonString(UtcNow()));
  s += fmt::format("  \"wall_s\": {:.1f},\n", report.wall_s);
  s += fmt::format("  \"interrupted\": {},\n", report.interrupted ? "true" : "false");
  s += "  \"experiments\": [";
  for (std::size_t i = 0; i < report.experiments.size(); ++i) {
    const ExperimentRun& e = report.experiments[i];
    std::string outcomes;
    for (const auto& [k, n] : e.outcomes)
      outcomes += fmt::format("{}{}: {}", outcomes.empty() ? "" : ", ", JsonString(k), n);
    s += fmt::format(
        "{}\n    {{\"id\": {}, \"file\": {}, \"status\": {}, \"note\": {}, \"trials_per_configuration\": {}, "
        "\"configurations\": {}, \"trials\": {}, \"timeseries_trials\": {}, \"wall_s\": {:.1f}, "
        "\"counterfactual_wall_s\": {:.1f}, \"ran\": {}, "
        "\"sim_s\": {:.1f}, \"sweep_wall_s\": {:.2f}, \"trials_per_s\": {:.3f}, \"realtime_factor\": {:.2f}, "
        "\"outcomes\": {{{}}}}}",
        i ? "," : "", JsonString(e.id), JsonString(e.file), JsonString(e.status), JsonString(e.note),
        e.trials_per_configuration, e.configurations, e.trials, e.timeseries_trials, e.wall_s, e.counterfactual_wall_s,
        e.ran, e.sim_s, e.sweep_wall_s, e.trials_per_s(), e.realtime_factor(), outcomes);
  }
  s += "\n  ]\n}\n";
  return s;
}

}  // namespace hrisim
