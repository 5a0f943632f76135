// The stock hrisim command: the built-in components and the command line of cli/app.h.
#include "agents/components.h"
#include "cli/app.h"

int main(int argc, char** argv) {
  hrisim::RegisterBuiltIns();
  return hrisim::RunCli(argc, argv);
}
