// The whole `hrisim` command line, callable from another program's main: a lab's executable
// registers the built-in components (hrisim::RegisterBuiltIns(), agents/components.h) and its own
// (e.g. hrisim::CostModels().Add(...)), then calls RunCli, and gets every subcommand with all of
// them available by name (examples/extension/).
#pragma once

namespace hrisim {

// Parses argv and runs the chosen subcommand with the components registered so far. Exit status:
// 0 success, 1 a trial failed to run, 2 bad input.
int RunCli(int argc, char** argv);

}  // namespace hrisim
