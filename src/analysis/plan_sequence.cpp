#include "analysis/plan_sequence.h"

#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/core.h>

#include "common/config.h"
#include "common/io.h"

namespace fs = std::filesystem;

namespace hrisim {
namespace {

double Metric(const AgentResult& r, const std::string& name) {
  for (const auto& [k, v] : r.extra)
    if (k == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string PngName(int moment) { return fmt::format("fig3_18_{}.png", moment); }

}  // namespace

PlanSequence FindPlanSequence(const Sweep& sweep, const PlanSequenceConfig& config) {
  const SweepConfiguration& conf = FindConfiguration(sweep, config.variant);
  const Scenario& s = conf.scenario;
  const int self = FindAgent(s, config.agent, s.name);
  PlannerViewer viewer(s, self, {});
  PlanSequence out;
  out.period_s = viewer.replan_period_s();
  for (const TrialSpec& spec : ListTrials(sweep)) {
    if (&sweep.configurations[spec.configuration] != &conf || spec.repetition >= config.max_trials) continue;
    std::optional<PlannerView> first, longest, behind;
    bool record_shows = false;
    double record_first_behind_s = std::numeric_limits<double>::quiet_NaN();
    try {
      Trial trial(s, spec.seed);
      for (int k = 0; !trial.finished() && !behind; ++k) {
        trial.RunUntil(k * out.period_s);
        if (trial.finished()) break;
        PlannerView v = viewer.Look(trial);
        if (v.side == PassingSide::kFront) {
          if (!first)
            first = std::move(v);
          else if (!longest || v.plan.length_m > longest->plan.length_m)
            longest = std::move(v);
        } else if (v.side == PassingSide::kBehind && longest) {
          behind = std::move(v);
        }
      }
      while (trial.Step()) {
      }
      const AgentResult record = trial.Result().agents.at(self);
      record_shows = Metric(record, "first_plan_front") == 1.0 && Metric(record, "last_plan_behind") == 1.0;
      record_first_behind_s = Metric(record, "first_behind_s");
    } catch (const std::exception& e) {
      out.note += fmt::format("{}{}: {}", out.note.empty() ? "" : "; ", spec.id, e.what());
      continue;
    }
    if (!behind || !record_shows) continue;
    out.found = true;
    out.trial_id = spec.id;
    out.seed = spec.seed;
    out.record_first_behind_s = record_first_behind_s;
    for (const PlannerView* v : {&*first, &*longest, &*behind})
      out.moments.push_back({v->t_s, v->side, v->plan.length_m, v->plan.cost, viewer.Draw(*v, config.pixels_per_cell)});
    return out;
  }
  out.note = fmt::format(
      "none of the first {} trials of variant '{}' showed a plan in front, a longer one in front, "
      "then one behind (looks every {:.2f} s) with its own record agreeing{}{}",
      config.max_trials, config.variant, out.period_s, out.note.empty() ? "" : "; ", out.note);
  return out;
}

void WritePlanSequence(const std::string& dir, const PlanSequence& sequence) {
  for (int m = 1; m <= 3; ++m) fs::remove(fs::path(dir) / PngName(m));
  fs::remove(fs::path(dir) / "fig3_18.csv");
  if (!sequence.found) return;
  MakeDirectories(dir);
  std::string csv = "moment,t_s,side,path_length_m,plan_cost,png,trial_id,seed,look_period_s,record_first_behind_s\n";
  for (std::size_t i = 0; i < sequence.moments.size(); ++i) {
    const PlanMoment& m = sequence.moments[i];
    const std::string png = PngName(static_cast<int>(i) + 1);
    WritePng((fs::path(dir) / png).string(), m.image);
    csv +=
        fmt::format("{},{:.3f},{},{:.3f},{:.4f},{},{},{},{:.3f},{}\n", i + 1, m.t_s, PassingSideName(m.side),
                    m.path_length_m, m.plan_cost, png, sequence.trial_id, sequence.seed, sequence.period_s,
                    std::isnan(sequence.record_first_behind_s) ? std::string("nan")
                                                               : fmt::format("{:.3f}", sequence.record_first_behind_s));
  }
  WriteFileAtomic((fs::path(dir) / "fig3_18.csv").string(), csv);
}

}  // namespace hrisim
