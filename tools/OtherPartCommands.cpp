// Subcommands that other parts of the project implement; linked in when they are built.
#include <iostream>

#include "Commands.h"

#ifdef OCTOTRAV_HAVE_TACTILE_TOOLS
#include "tactile_layer/TactileCommand.h"
#endif
#ifdef OCTOTRAV_HAVE_SCENARIOS
#include "scenarios/ScenarioCommand.h"
#endif

namespace octotrav::cli {

int runTactile(int argc, char** argv) {
#ifdef OCTOTRAV_HAVE_TACTILE_TOOLS
  return octotrav::tactile::tactileCommandMain(argc, argv);
#else
  (void)argc;
  (void)argv;
  return failUsage("tactile",
                   "not built: this build has no tactile layer (octotrav_tactile_tools)");
#endif
}

int runScenario(int argc, char** argv) {
#ifdef OCTOTRAV_HAVE_SCENARIOS
  return octotrav::scenarios::scenarioCommandMain(argc, argv);
#else
  (void)argc;
  (void)argv;
  return failUsage("scenario",
                   "not built: this build has no scenarios library (octotrav_scenarios)");
#endif
}

}  // namespace octotrav::cli
