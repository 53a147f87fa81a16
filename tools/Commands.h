#pragma once

#include "CliSupport.h"

namespace octotrav::cli {

// One entry point per subcommand, each in its own file. `args` excludes "octotrav <command>".
int runBuild(const Args& args);
int runInfo(const Args& args);
int runQuery(const Args& args);
int runExport(const Args& args);

// Subcommands of other parts, answered "not built" when their library is not in this build.
int runTactile(int argc, char** argv);
int runScenario(int argc, char** argv);

}  // namespace octotrav::cli
