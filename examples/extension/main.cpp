// my-hrisim: the stock command line plus this lab's components, registered before anything
// parses a scenario (docs/architecture.md "Adding a component").
#include <cstdlib>

#include <hrisim/agents/components.h>
#include <hrisim/agents/robot_controllers/registry.h>
#include <hrisim/cli/app.h>
#include <hrisim/planning/cost_models/registry.h>

#include "extension.h"

int main(int argc, char** argv) {
  // An installed hrisim finds its data beside bin/hrisim; this binary lives elsewhere, so it
  // names the installed data unless the user set HRISIM_DATA_DIR.
  setenv("HRISIM_DATA_DIR", HRISIM_INSTALLED_DATA_DIR, /*overwrite=*/0);
  hrisim::RegisterBuiltIns();
  hrisim::CostModels().Add(lab::KeepRightCostModel());
  hrisim::RobotControllers().Add(lab::CautiousController());
  return hrisim::RunCli(argc, argv);
}
