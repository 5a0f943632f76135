// The results browser (docs/results-browser.md): DIR/index.html, one self-contained page that
// works from file:// with no network, and its data as script files (browsers refuse fetch and
// XHR from file://, not <script src>): DIR/view/index.js (every trials.csv and summary.csv,
// REPORT.md, the worlds' static footprints, the agents of every configuration) and one
// DIR/view/series/<experiment>/<trial>.js per time series, loaded when a trial is replayed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace hrisim {

struct ResultsViewReport {
  std::size_t experiments = 0;        // results directories (DIR itself, or DIR/<experiment>/)
  std::size_t trials = 0;             // rows of their trials.csv
  std::size_t series = 0;             // time series copied into view/series/
  std::size_t page_bytes = 0;         // index.html + view/index.js: what opening the page loads
  std::vector<std::string> warnings;  // e.g. a world that could not be loaded (no map drawn)
};

// DIR holds a run (DIR/trials.csv, as `hrisim run --out DIR` writes) or a reproduction
// (DIR/<experiment>/trials.csv and DIR/REPORT.md). Throws ConfigError when DIR has neither.
ResultsViewReport WriteResultsView(const std::string& dir);

// The top-down static geometry of a compiled model as JSON: bounds and one entry per static geom
// (name, type, footprint polygon, its radius, vertical extent, visual-only).
std::string FormatWorldJson(const mjModel* model, const std::string& name);

}  // namespace hrisim
