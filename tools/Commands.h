#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "CliSupport.h"

namespace octotrav::cli {

/// A subcommand of octotrav: its options are declared on the program's parser, and run() does
/// the work after a parse that chose it.
struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// One per subcommand, each in its own file.
Subcommand addBuild(CLI::App& program);
Subcommand addInfo(CLI::App& program);
Subcommand addQuery(CLI::App& program);
Subcommand addExport(CLI::App& program);

// Subcommands of other parts, which parse their own arguments (argv[0] is the subcommand);
// answered "not built" when their library is not in this build.
int runTactile(int argc, char** argv);
int runScenario(int argc, char** argv);

}  // namespace octotrav::cli
