// The stock hrisim command: the command line of cli/app.h with the built-in components.
#include "cli/app.h"

int main(int argc, char** argv) { return hrisim::RunCli(argc, argv); }
