// The command line as a library function (cli/app.h); main.cpp is the stock program.
#include "cli/app.h"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cli/commands.h"
#include "common/build_info.h"
#include "common/config.h"
#include "common/config_error.h"
#include "world/mujoco_errors.h"

namespace hrisim {
namespace {

// In-process code — a controller plugin (docs/external-planners.md), a linked component — can
// end the process with exit() while a command runs. Without this guard that looks like a
// finished command: exit(0) gave status 0 with no message and a partial run. glibc's on_exit
// handlers get the status; the guard is armed while RunCli runs, and an exit() it did not
// choose is reported and turned into status 1 (README "Exit status"). `_exit`, `abort` and
// crashes run no handler: their status or signal is the process's, as the README says.
struct ExitGuard {
  std::atomic<int> depth{0};  // RunCli calls running now (the Python module may nest or repeat them)
};
static_assert(std::is_trivially_destructible_v<ExitGuard>, "must outlive static destructors (see below)");

void OnExitDuringCommand(int status, void* arg) {
  if (static_cast<ExitGuard*>(arg)->depth.load() == 0) return;
  char message[400];
  const int n = std::snprintf(message, sizeof message,
                              "error: something inside hrisim (a controller plugin?) called exit(%d) before the "
                              "command finished; the run is incomplete (manifest.yaml: complete: false; trials.csv "
                              "holds the trials saved before, each complete); exit status 1\n",
                              status);
  std::fflush(stdout);
  if (n > 0) {
    const ssize_t ignored = ::write(2, message, static_cast<std::size_t>(std::min(n, 399)));
    (void)ignored;
  }
  ::_exit(1);  // now: the other threads still run, and static destructors must not race them
}

// The one guard of the process, registered once. glibc's on_exit list is process-wide and its
// handler may run after RunCli has returned, so the guard lives as long as the process; it is
// trivially destructible, so no static destructor can end it before the handler runs.
ExitGuard* ProcessExitGuard() {
  static ExitGuard guard;
  static const bool registered = ::on_exit(OnExitDuringCommand, &guard) == 0;
  (void)registered;
  return &guard;
}

// Arms the process's guard for the lifetime of this object.
class ArmedExitGuard {
 public:
  ArmedExitGuard() : guard_(ProcessExitGuard()) { guard_->depth.fetch_add(1); }
  ~ArmedExitGuard() { guard_->depth.fetch_sub(1); }
  ArmedExitGuard(const ArmedExitGuard&) = delete;
  ArmedExitGuard& operator=(const ArmedExitGuard&) = delete;

 private:
  ExitGuard* guard_;
};

// A message for the terminal, whole: its lines as Printable shows them (an ANSI escape or a
// carriage return as \xNN), so no name or value it quotes reaches the terminal raw.
std::string TerminalSafe(const std::string& text) {
  std::string out;
  std::size_t start = 0;
  while (true) {
    const std::size_t nl = text.find('\n', start);
    out += Printable(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start), std::string::npos);
    if (nl == std::string::npos) return out;
    out += '\n';
    start = nl + 1;
  }
}

}  // namespace

int RunCli(int argc, char** argv) {
  const ArmedExitGuard exit_guard;
  InstallMujocoHandlers();
  CLI::App app{"hrisim: batch experiments for human-aware robot planning on MuJoCo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("hrisim {} (git {}, MuJoCo {})", HrisimVersion(), HrisimGitRevision(),
                                                mj_versionString()));

  std::vector<std::pair<CLI::App*, CommandAction>> commands;
  for (auto add : {AddRunCommand, AddRenderCommand, AddValidateCommand, AddMergeCommand, AddCostmapCommand,
                   AddReproduceCommand, AddCheckCommand, AddEquivalenceCommand, AddListCommand, AddViewCommand,
                   AddImportRecordingCommand, AddScoreHumansCommand}) {
    const std::size_t before = app.get_subcommands({}).size();
    CommandAction action = add(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(action));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // CLI11's own message, but with what the user typed escaped (an ANSI escape in an option).
    std::fprintf(stderr, "%s\nRun with --help for more information.\n", TerminalSafe(e.what()).c_str());
    return kExitBadInput;
  }
  // Every error message goes to the terminal through TerminalSafe: the names and values it
  // quotes come from files, options and planners.
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", TerminalSafe(e.what()).c_str());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", TerminalSafe(e.what()).c_str());
    return 1;
  }
  return 0;
}

}  // namespace hrisim
