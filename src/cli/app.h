// The whole `hrisim` command line, callable from another program's main: a lab's executable
// registers its own components (e.g. hrisim::CostModels().Add(...)) and then calls RunCli, and
// gets every subcommand with its components available by name (examples/extension/).
#pragma once

namespace hrisim {

// Parses argv and runs the chosen subcommand. Exit status: 0 success, 1 a trial failed to run,
// 2 bad input.
int RunCli(int argc, char** argv);

}  // namespace hrisim
