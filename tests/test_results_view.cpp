// The results browser's data (docs/results-browser.md): the plans and velocity phases in the
// time series and what they cost in size, the static footprints as JSON, `hrisim view` on a run
// and a reproduction-shaped directory, and the page and index size for 2,000 trials. The page
// itself runs in a real browser in tests/browser/ (ctest results_browser).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/results_view.h"
#include "batch/runner.h"
#include "batch/sweep.h"
#include "common/config.h"
#include "planning/grid.h"
#include "results/csv_table.h"
#include "results/timeseries.h"
#include "fixture.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every trial of the sweep into dir, as `hrisim run` would.
void RunInto(const Sweep& sweep, const std::string& dir, bool timeseries) {
  RunnerOptions o;
  o.out_dir = dir;
  o.timeseries = timeseries;
  o.progress = false;
  RunSweep(sweep, o);
}

// The CSV without the columns this change added (.phase, .plan): the file as it was before.
std::size_t BytesWithoutNewColumns(const std::string& csv) {
  const CsvTable t = ParseCsv(csv, "timeseries");
  std::vector<bool> keep;
  for (const std::string& h : t.header) keep.push_back(!h.ends_with(".phase") && !h.ends_with(".plan"));
  std::size_t bytes = 0;
  auto line = [&](const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (keep[i]) bytes += fields[i].size() + 1;  // the field and its comma or newline
  };
  line(t.header);
  for (const CsvRecord& r : t.rows) line(r.fields);
  return bytes;
}

TEST(ResultsView, SimplifyPolylineDropsPointsOnTheLineOnly) {
  const std::vector<Vec2> path = {{0, 0}, {0.5, 0.002}, {1, 0}, {1, 1}, {1, 2}};
  const std::vector<Vec2> s = SimplifyPolyline(path, 0.01);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], Vec2(0, 0));
  EXPECT_EQ(s[1], Vec2(1, 0));  // the corner stays
  EXPECT_EQ(s[2], Vec2(1, 2));
  EXPECT_EQ(SimplifyPolyline(path, 0.001).size(), 4u);  // 2 mm off the line is more than 1 mm
}

// E1 and E5 (replanning at 1 Hz and 10 Hz): every plan change is in the file, with its
// waypoints, and the file stays within twice its size without plans and phases.
TEST(ResultsView, TimeseriesRecordsPlansAndPhasesWithinTwiceTheSize) {
  for (const char* name : {"e1-crossing", "e5-lab-crossing"}) {
    const Sweep sweep = LoadSweep(test::SourceDir() + "/scenarios/" + name + ".yaml", {{}, 1, {}});
    const SweepConfiguration& c = sweep.configurations.front();
    const TrialResult r = RunTrial(c.scenario, 1, {.record_trajectory = true});
    const std::string csv = FormatTimeseriesCsv(c.scenario, r);
    const CsvTable t = ParseCsv(csv, name);
    const int plan = ColumnIndex(t, "robot.plan"), id = ColumnIndex(t, "robot.plan_id");
    const int phase = ColumnIndex(t, "robot.phase");
    ASSERT_GE(plan, 0) << name;
    ASSERT_GE(phase, 0) << name;
    int plans = 0, last_id = -1;
    for (const CsvRecord& row : t.rows) {
      const std::string& p = row.fields[plan];
      const int now = std::stoi(row.fields[id]);
      EXPECT_TRUE(row.fields[phase] == "cruise" || row.fields[phase] == "brake" || row.fields[phase] == "wait" ||
                  row.fields[phase] == "restart")
          << row.fields[phase];
      if (p.empty()) {
        EXPECT_TRUE(now == last_id || last_id < 0) << name << ": plan " << now << " adopted without its waypoints";
        continue;
      }
      ++plans;
      last_id = now;
      if (p == "-") continue;
      std::istringstream in(p);
      std::vector<double> xy;
      for (double v; in >> v;) xy.push_back(v);
      EXPECT_TRUE(in.eof()) << p;
      EXPECT_GE(xy.size(), 4u) << p;
      EXPECT_EQ(xy.size() % 2, 0u) << p;
    }
    EXPECT_GE(plans, 2) << name << ": at least the first plan and one replan";
    const double ratio = static_cast<double>(csv.size()) / BytesWithoutNewColumns(csv);
    EXPECT_LE(ratio, 2.0) << name;
    std::printf("%s: %zu samples, %d plans, time series %zu B, %.2f x its size without plans and phases\n", name,
                t.rows.size(), plans, csv.size(), ratio);
  }
}

TEST(ResultsView, WorldJsonHasTheStaticGeometryTopDown) {
  const Scenario s = LoadSweep(test::SourceDir() + "/scenarios/e1-crossing.yaml").configurations[0].scenario;
  const std::vector<StaticGeomFootprint> geoms = StaticFootprints(s.world->model());
  ASSERT_FALSE(geoms.empty());
  const std::string json = FormatWorldJson(s.world->model(), "crossing_room.xml");
  // Every static geom with a footprint is listed, one per line; the agents' bodies are not.
  EXPECT_EQ(static_cast<std::size_t>(std::count(json.begin(), json.end(), '\n')), geoms.size());
  EXPECT_EQ(json.find("robot_base"), std::string::npos);
  const std::smatch m = [&] {
    std::smatch out;
    std::regex_search(json, out, std::regex(R"("bounds":\[([-0-9.e]+),([-0-9.e]+),([-0-9.e]+),([-0-9.e]+)\])"));
    return out;
  }();
  ASSERT_EQ(m.size(), 5u) << json.substr(0, 200);
  // The robot's start lies inside the room.
  const Pose2 start = s.world->SitePose("robot_start");
  EXPECT_LT(std::stod(m[1]), start.x_m);
  EXPECT_LT(std::stod(m[2]), start.y_m);
  EXPECT_GT(std::stod(m[3]), start.x_m);
  EXPECT_GT(std::stod(m[4]), start.y_m);
}

// A run with time series: the page, the index with every trial and the configuration's agents,
// one script per time series holding that CSV.
TEST(ResultsView, ViewOfARunHasEveryTrialAndItsSeries) {
  const std::string dir = test::TempDir() + "/run";
  const Sweep sweep = LoadSweep(test::SourceDir() + "/tests/data/sweep-crossing.yaml", {{}, 1, {}});
  RunInto(sweep, dir, true);
  const ResultsViewReport r = WriteResultsView(dir);
  EXPECT_EQ(r.experiments, 1u);
  EXPECT_EQ(r.trials, 4u);
  EXPECT_EQ(r.series, 4u);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  const std::string page = Read(dir + "/index.html");
  EXPECT_EQ(page.find("/*@JS@*/"), std::string::npos);
  EXPECT_NE(page.find("function HRISIM_INDEX"), std::string::npos);
  EXPECT_NE(page.find("<script src=\"view/index.js\""), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos) << "the page loads nothing from the network";
  EXPECT_EQ(page.find("https://"), std::string::npos) << "the page loads nothing from the network";
  const std::string index = Read(dir + "/view/index.js");
  ASSERT_TRUE(index.starts_with("HRISIM_INDEX({"));
  for (const char* id : {"slow/0/0", "slow/1/0", "fast/0/0", "fast/1/0"})
    EXPECT_NE(index.find(id), std::string::npos) << id;
  EXPECT_NE(index.find("\"slow/1\":{\"world\":0"), std::string::npos);
  EXPECT_NE(index.find("\"name\":\"interferer\",\"kind\":\"human\",\"radius_m\":"), std::string::npos);
  EXPECT_EQ(index.find("\"report_md\":null"), index.find("\"report_md\""));
  // The Compare tab's file is always there, so the page's <script src> always finds it: null
  // without a COMPARE.md, the file's text with one (rewritten by the next view).
  EXPECT_EQ(Read(dir + "/view/compare.js"), "HRISIM_COMPARE(null);\n");
  EXPECT_NE(page.find("<script src=\"view/compare.js\">"), std::string::npos);
  test::WriteFile(dir, "COMPARE.md", "## Compare\n\n| a |\n|---|\n| </script> |\n\n![box](compare/spl.svg)\n");
  WriteResultsView(dir);
  const std::string compare = Read(dir + "/view/compare.js");
  EXPECT_TRUE(compare.starts_with("HRISIM_COMPARE(\"## Compare\\n")) << compare;
  EXPECT_NE(compare.find("compare/spl.svg"), std::string::npos);
  EXPECT_EQ(compare.find("</script>"), std::string::npos) << "'<' is escaped in the data";
  fs::remove(dir + "/COMPARE.md");
  const std::string series = Read(dir + "/view/series/run/slow_0_0.js");
  const std::string csv = Read(dir + "/timeseries/slow_0_0.csv");
  ASSERT_TRUE(series.starts_with("HRISIM_SERIES(\"run/slow_0_0\",\"t_s,robot.x_m,"));
  EXPECT_GT(series.size(), csv.size());
  EXPECT_EQ(Read(dir + "/view/worlds.json").front(), '[');
  EXPECT_EQ(static_cast<std::size_t>(fs::file_size(dir + "/index.html") + fs::file_size(dir + "/view/index.js")),
            r.page_bytes);
}

// A reproduction's directory: one experiment per folder, REPORT.md in the index.
TEST(ResultsView, ViewOfAReproductionHasEachExperimentAndTheReport) {
  const std::string root = test::TempDir();
  const Sweep sweep = LoadSweep(test::SourceDir() + "/tests/data/sweep-crossing.yaml", {{}, 1, {}});
  for (const char* e : {"a-first", "b-second"}) {
    RunInto(sweep, root + "/" + e, false);
  }
  test::WriteFile(root, "REPORT.md", "# Report\n\n| a | b |\n|---|---|\n| 1 | </script> |\n\n![fig](plots/x.png)\n");
  const ResultsViewReport r = WriteResultsView(root);
  EXPECT_EQ(r.experiments, 2u);
  EXPECT_EQ(r.trials, 8u);
  EXPECT_EQ(r.series, 0u);
  const std::string index = Read(root + "/view/index.js");
  EXPECT_NE(index.find("\"id\":\"a-first\""), std::string::npos);
  EXPECT_NE(index.find("\"id\":\"b-second\""), std::string::npos);
  EXPECT_NE(index.find("\"report_md\":\"# Report\\n"), std::string::npos);
  EXPECT_EQ(index.find("</script>"), std::string::npos) << "'<' is escaped in the data";
}

TEST(ResultsView, ADirectoryWithoutResultsIsRefused) {
  const std::string dir = test::TempDir();
  EXPECT_NE(test::ConfigErrorOf([&] { WriteResultsView(dir); }).find("no results here"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/index.html"));
}

// 2,000 trials (a real run's rows repeated with distinct ids): the page and its index, which
// the browser loads on opening, stay under 5 MB; time series are separate files.
TEST(ResultsView, PageAndIndexForTwoThousandTrialsUnderFiveMegabytes) {
  const std::string dir = test::TempDir() + "/big";
  const Sweep sweep = LoadSweep(test::SourceDir() + "/scenarios/e1-crossing.yaml", {{}, 1, {}});
  RunInto(sweep, dir, false);
  const CsvTable t = ParseCsv(Read(dir + "/trials.csv"), "trials.csv");
  std::string csv = Read(dir + "/trials.csv");
  csv = csv.substr(0, csv.find('\n') + 1);
  for (int i = 0; i < 2000; ++i) {
    std::string line = t.rows[i % t.rows.size()].text;
    const std::string id = t.rows[i % t.rows.size()].fields[0];
    const std::string variant = id.substr(0, id.find('/'));
    line.replace(0, id.size(), variant + "/0/" + std::to_string(i / t.rows.size()));
    csv += line;
  }
  test::WriteFile(dir, "trials.csv", csv);
  const ResultsViewReport r = WriteResultsView(dir);
  EXPECT_EQ(r.trials, 2000u);
  EXPECT_LT(r.page_bytes, 5u * 1000 * 1000);
  std::printf("2000 trials, %zu columns: page and index %.2f MB (trials.csv %.2f MB)\n", t.header.size(),
              r.page_bytes / 1e6, csv.size() / 1e6);
}

}  // namespace
}  // namespace hrisim
