// octotrav: the offline command line (DESIGN.md section 5). Each subcommand lives in its own
// file; this only dispatches.
#include <exception>
#include <iostream>
#include <string>

#include "Commands.h"

namespace {

constexpr const char* kHelp =
    R"(usage: octotrav <command> [options]   (octotrav <command> --help for each)

commands:
  build     build a traversability map (.ot) from scans
  info      resolution, bounds and voxel counts of a map
  query     traversability of places on the ground
  export    2D projection PNG, coloured PLY, OctoMap ColorOcTree
  scenario  run scenario files and score them
  tactile   pressure pictures for recorded tactile frames

exit status: 0 ok, 1 a failed check, 2 bad usage or bad input (message on stderr)
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace octotrav::cli;
  if (argc < 2) {
    std::cerr << kHelp;
    return kExitBadInput;
  }
  const std::string command = argv[1];
  if (isHelpFlag(command) || command == "help") {
    std::cout << kHelp;
    return kExitOk;
  }
  try {
    if (command == "tactile") return runTactile(argc - 1, argv + 1);
    if (command == "scenario") return runScenario(argc - 1, argv + 1);
    const Args args(argv + 2, argv + argc);
    if (command == "build") return runBuild(args);
    if (command == "info") return runInfo(args);
    if (command == "query") return runQuery(args);
    if (command == "export") return runExport(args);
  } catch (const std::exception& e) {
    // Input errors are Status values; this is the last guard so that nothing ends in a crash.
    return failUsage(command, std::string("error: ") + e.what());
  }
  return failUsage(command, "unknown command (see octotrav --help)");
}
