// hrisim view: (re)writes DIR/index.html, the offline results browser, for a run or a
// reproduction directory (docs/results-browser.md).
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "analysis/results_view.h"
#include "cli/commands.h"

namespace hrisim {

int WriteViewAndSay(const std::string& dir) {
  const ResultsViewReport r = WriteResultsView(dir);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  fmt::print("wrote {}/index.html: {} trial(s) in {} results dir(s), {} with a replay; page and index {:.1f} kB\n", dir,
             r.trials, r.experiments, r.series, r.page_bytes / 1000.0);
  return 0;
}

CommandAction AddViewCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "view", "write DIR/index.html: browse the trials, the report and replays of a results directory offline");
  cmd->add_option("dir", *dir, "results directory (of `hrisim run` or `hrisim reproduce`)")->required();
  return [dir] { return WriteViewAndSay(*dir); };
}

}  // namespace hrisim
