#include "analysis/results_view.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include <fmt/core.h>

#include "batch/manifest.h"
#include "batch/sweep.h"
#include "common/config.h"
#include "common/config_error.h"
#include "common/io.h"
#include "common/json.h"
#include "planning/grid.h"
#include "results/csv_table.h"
#include "sim/scenario.h"

// GCC 12's -Wrestrict false positive in std::string's operator+ (see results/trials_csv.cpp);
// CI builds with -Werror.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

namespace fs = std::filesystem;

namespace hrisim {

// The page's files (src/view/), embedded at build time (CMakeLists.txt, results_page_assets.cpp).
extern const unsigned char kResultsPageHtml[];
extern const unsigned char kResultsPageJs[];
extern const unsigned char kResultsPageCss[];

namespace {

const char* GeomTypeName(int type) {
  switch (type) {
    case mjGEOM_SPHERE:
      return "sphere";
    case mjGEOM_CAPSULE:
      return "capsule";
    case mjGEOM_ELLIPSOID:
      return "ellipsoid";
    case mjGEOM_CYLINDER:
      return "cylinder";
    case mjGEOM_BOX:
      return "box";
    case mjGEOM_MESH:
      return "mesh";
    default:
      return "other";
  }
}

std::string Point(Vec2 p) { return fmt::format("[{:.4g},{:.4g}]", p.x(), p.y()); }

std::string ReplaceOnce(std::string text, const std::string& marker, const std::string& with) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) throw std::logic_error("results page template: no " + marker);
  return text.replace(at, marker.size(), with);
}

// Text for inside <script> or <style>: "</" would end the element early.
std::string InlineSafe(std::string text) {
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) text.replace(at, 2, "<\\/");
  return text;
}

std::string Asset(const unsigned char* text) { return reinterpret_cast<const char*>(text); }

std::string OptionalFile(const fs::path& p) { return fs::is_regular_file(p) ? ReadFile(p.string()) : std::string(); }

struct ViewWorlds {
  std::map<const mjModel*, std::size_t> index;
  std::vector<std::string> json;
};

// One results directory: trials.csv, summary.csv, its configurations' worlds and agents from
// manifest.yaml (each configuration re-parsed from its resolved YAML, so the map is the
// compiled model's), and its time series copied into view/series/<key>/.
std::string ExperimentJson(const fs::path& root, const fs::path& dir, const std::string& id, ViewWorlds* worlds,
                           WorldCache* cache, ResultsViewReport* report) {
  const std::string trials_csv = ReadFile((dir / "trials.csv").string(), "trials.csv");
  report->trials += ParseCsv(trials_csv, (dir / "trials.csv").string()).rows.size();
  std::string configurations;
  if (fs::is_regular_file(dir / "manifest.yaml")) {
    try {
      const Manifest manifest = ReadManifest((dir / "manifest.yaml").string());
      const std::string base_dir = fs::path(manifest.scenario_file).parent_path().string();
      for (const ManifestConfiguration& c : manifest.configurations) {
        const Scenario s = ParseScenario(ParseYamlString(c.resolved_yaml, manifest.scenario_file), base_dir, cache);
        const mjModel* m = s.world->model();
        if (!worlds->index.count(m)) {
          worlds->index[m] = worlds->json.size();
          worlds->json.push_back(FormatWorldJson(m, fs::path(s.world->config().world_file).filename().string()));
        }
        std::string agents;
        for (std::size_t i = 0; i < s.agents.size(); ++i) {
          const AgentConfig& a = s.agents[i];
          std::string goals;
          for (const Pose2& g : a.goals) goals += (goals.empty() ? "" : ",") + Point(g.position());
          agents +=
              fmt::format("{}{{\"name\":{},\"kind\":\"{}\",\"radius_m\":{},\"goals\":[{}]}}", agents.empty() ? "" : ",",
                          JsonString(a.name), a.kind == AgentKind::kRobot ? "robot" : "human",
                          JsonNumber(s.world->agents()[i].radius_m), goals);
        }
        configurations += fmt::format(
            "{}{}:{{\"world\":{},\"scenario\":{},\"agents\":[{}]}}", configurations.empty() ? "" : ",",
            JsonString(fmt::format("{}/{}", c.variant, c.point)), worlds->index[m], JsonString(s.name), agents);
      }
    } catch (const std::exception& e) {
      report->warnings.push_back(
          fmt::format("{}: no map or agent sizes: {}", (dir / "manifest.yaml").string(), e.what()));
    }
  }
  std::vector<std::string> stems;
  const fs::path series_dir = dir / "timeseries";
  if (fs::is_directory(series_dir)) {
    for (const fs::directory_entry& e : fs::directory_iterator(series_dir))
      if (e.is_regular_file() && e.path().extension() == ".csv") stems.push_back(e.path().stem().string());
    std::sort(stems.begin(), stems.end());
  }
  const std::string key = id.empty() ? "run" : id;
  const fs::path out_dir = root / "view" / "series" / key;
  if (!stems.empty()) MakeDirectories(out_dir.string());
  std::string series;
  for (const std::string& stem : stems) {
    const std::string csv = ReadFile((series_dir / (stem + ".csv")).string(), "time series");
    WriteFileAtomic((out_dir / (stem + ".js")).string(),
                    fmt::format("HRISIM_SERIES({},{});\n", JsonString(key + "/" + stem), JsonString(csv)));
    series += (series.empty() ? "" : ",") + JsonString(stem);
    ++report->series;
  }
  std::vector<std::string> renders;
  if (fs::is_directory(dir / "renders"))
    for (const fs::directory_entry& e : fs::directory_iterator(dir / "renders"))
      if (e.path().extension() == ".png") renders.push_back(JsonString(e.path().stem().string()));
  std::sort(renders.begin(), renders.end());
  std::string render_list;
  for (const std::string& r : renders) render_list += (render_list.empty() ? "" : ",") + r;
  return fmt::format(
      "{{\"id\":{},\"key\":{},\"path\":{},\"trials_csv\":{},\"summary_csv\":{},\"configurations\":{{{}}},"
      "\"series\":[{}],\"renders\":[{}]}}",
      JsonString(id), JsonString(key), JsonString(id.empty() ? "." : id), JsonString(trials_csv),
      JsonString(OptionalFile(dir / "summary.csv")), configurations, series, render_list);
}

}  // namespace

std::string FormatWorldJson(const mjModel* m, const std::string& name) {
  std::string geoms;
  Vec2 lo = Vec2::Constant(1e300), hi = -lo;
  for (const StaticGeomFootprint& g : StaticFootprints(m)) {
    const Footprint& f = g.footprint;
    if (f.hull.empty()) continue;
    std::string hull;
    for (const Vec2& v : f.hull) {
      hull += (hull.empty() ? "" : ",") + Point(v);
      lo = lo.cwiseMin(v - Vec2::Constant(f.radius_m));
      hi = hi.cwiseMax(v + Vec2::Constant(f.radius_m));
    }
    const char* geom_name = mj_id2name(m, mjOBJ_GEOM, g.geom);
    geoms += fmt::format(
        "{}{{\"name\":{},\"type\":\"{}\",\"hull\":[{}],\"radius_m\":{:.4g},\"z_min_m\":{:.4g},"
        "\"z_max_m\":{:.4g},\"visual_only\":{}}}",
        geoms.empty() ? "" : ",\n", JsonString(geom_name ? geom_name : ""), GeomTypeName(m->geom_type[g.geom]), hull,
        f.radius_m, f.z_min_m, f.z_max_m, g.visual_only ? "true" : "false");
  }
  if (geoms.empty()) lo = hi = Vec2::Zero();
  return fmt::format("{{\"name\":{},\"bounds\":[{:.4g},{:.4g},{:.4g},{:.4g}],\"geoms\":[\n{}]}}", JsonString(name),
                     lo.x(), lo.y(), hi.x(), hi.y(), geoms);
}

ResultsViewReport WriteResultsView(const std::string& dir_text) {
  const fs::path dir(dir_text);
  std::vector<std::pair<std::string, fs::path>> experiments;  // (id, directory)
  if (fs::is_regular_file(dir / "trials.csv")) {
    experiments.emplace_back("", dir);
  } else if (fs::is_directory(dir)) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.is_directory() && fs::is_regular_file(e.path() / "trials.csv"))
        experiments.emplace_back(e.path().filename().string(), e.path());
    std::sort(experiments.begin(), experiments.end());
  }
  if (experiments.empty())
    throw ConfigError(fmt::format("{}: no results here (expected {}/trials.csv, or <experiment>/trials.csv in it)",
                                  dir_text, dir_text));
  ResultsViewReport report;
  report.experiments = experiments.size();
  ViewWorlds worlds;
  WorldCache cache;
  std::string entries;
  for (const auto& [id, path] : experiments)
    entries += (entries.empty() ? "" : ",\n") + ExperimentJson(dir, path, id, &worlds, &cache, &report);
  std::string world_list, warnings;
  for (const std::string& w : worlds.json) world_list += (world_list.empty() ? "" : ",\n") + w;
  for (const std::string& w : report.warnings) warnings += (warnings.empty() ? "" : ",") + JsonString(w);
  const std::string report_md = OptionalFile(dir / "REPORT.md");
  fs::path title = fs::absolute(dir).lexically_normal();
  if (title.filename().empty()) title = title.parent_path();
  const std::string index = fmt::format(
      "HRISIM_INDEX({{\"title\":{},\"report_md\":{},\"warnings\":[{}],\"worlds\":[\n{}],\n\"experiments\":[\n{}]}});\n",
      JsonString(title.filename().string()), report_md.empty() ? "null" : JsonString(report_md), warnings, world_list,
      entries);
  MakeDirectories((dir / "view").string());
  WriteFileAtomic((dir / "view" / "worlds.json").string(), "[" + world_list + "]\n");
  WriteFileAtomic((dir / "view" / "index.js").string(), index);
  // The Compare tab's COMPARE.md (scripts/plots/compare_planners.py writes the same file beside
  // it), or null: the page always loads view/compare.js, so it always finds one.
  const std::string compare_md = OptionalFile(dir / "COMPARE.md");
  WriteFileAtomic((dir / "view" / "compare.js").string(),
                  "HRISIM_COMPARE(" + (compare_md.empty() ? std::string("null") : JsonString(compare_md)) + ");\n");
  const std::string page =
      ReplaceOnce(ReplaceOnce(Asset(kResultsPageHtml), "/*@CSS@*/", InlineSafe(Asset(kResultsPageCss))), "/*@JS@*/",
                  InlineSafe(Asset(kResultsPageJs)));
  WriteFileAtomic((dir / "index.html").string(), page);
  report.page_bytes = page.size() + index.size();
  return report;
}

}  // namespace hrisim
