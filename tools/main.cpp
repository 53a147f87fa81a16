// octotrav: the offline command line (docs/cli.md). Each subcommand lives in its own file;
// this only declares them on the parser and dispatches.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "Commands.h"
#include "command_line/CommandLineParse.h"

namespace {

using octotrav::cli::failUsage;
using octotrav::cli::kExitBadInput;
namespace command_line = octotrav::command_line;

constexpr const char* kFooter =
    "Every command has --help; --help-all prints them all.\n"
    "Exit status: 0 ok, 1 a failed check, 2 bad usage or bad input (message on stderr).";

bool isCommand(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == name) return true;
  }
  return false;
}

/// Prints the outcome of a parse that stops the program and returns its exit code.
int finish(const command_line::ParseOutcome& parsed) {
  if (parsed.kind == command_line::ParseOutcome::kBadUsage) {
    std::cerr << parsed.where << ": " << parsed.text << "\n(see " << parsed.where << " --help)\n";
  } else {
    std::cout << parsed.text;
  }
  return parsed.exitCode();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace octotrav::cli;
  CLI::App app{
      "OctoTrav's offline tool: builds traversability maps from recorded scans, answers "
      "queries on them and exports them for other programs.",
      "octotrav"};
  command_line::prepareApp(app);
  const std::vector<Subcommand> commands = {addBuild(app), addInfo(app), addQuery(app),
                                            addExport(app)};
  // Listed in the help; their parts parse their arguments themselves.
  app.add_subcommand("scenario", "run scenario files and score them (octotrav scenario --help)")
      ->allow_extras()
      ->set_help_flag();
  app.add_subcommand("tactile", "pressure pictures for recorded tactile frames")
      ->allow_extras()
      ->set_help_flag();
  // After the commands, which would take them as theirs.
  app.set_help_all_flag("--help-all", "print the help of every command and exit");
  app.footer(kFooter);

  if (argc < 2) {
    std::cerr << app.help();
    return kExitBadInput;
  }
  const std::string command = argv[1];
  try {
    if (command == "tactile") return runTactile(argc - 1, argv + 1);
    if (command == "scenario") return runScenario(argc - 1, argv + 1);
    if (command == "help") return finish(command_line::parseArgs(app, {"--help"}));
    if (command[0] != '-' && !isCommand(app, command)) {
      return failUsage(command, "unknown command (see octotrav --help)");
    }
    const command_line::ParseOutcome parsed =
        command_line::parseArgs(app, std::vector<std::string>(argv + 1, argv + argc));
    if (parsed.kind != command_line::ParseOutcome::kRun) return finish(parsed);
    for (const Subcommand& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    return failUsage(command, "no command given (see octotrav --help)");
  } catch (const std::exception& e) {
    // Input errors are Status values; this is the last guard so that nothing ends in a crash.
    return failUsage(command, std::string("error: ") + e.what());
  }
}
