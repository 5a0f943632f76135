// The command line as a library function (cli/app.h); main.cpp is the stock program.
#include "cli/app.h"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.h"
#include "common/build_info.h"
#include "common/config_error.h"
#include "world/mujoco_errors.h"

namespace hrisim {

int RunCli(int argc, char** argv) {
  InstallMujocoHandlers();
  CLI::App app{"hrisim: batch experiments for human-aware robot planning on MuJoCo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("hrisim {} (git {}, MuJoCo {})", HrisimVersion(), HrisimGitRevision(),
                                                mj_versionString()));

  std::vector<std::pair<CLI::App*, CommandAction>> commands;
  for (auto add :
       {AddRunCommand, AddRenderCommand, AddValidateCommand, AddMergeCommand, AddCostmapCommand, AddReproduceCommand,
        AddCheckCommand, AddListCommand, AddViewCommand, AddImportRecordingCommand, AddScoreHumansCommand}) {
    const std::size_t before = app.get_subcommands({}).size();
    CommandAction action = add(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(action));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace hrisim
