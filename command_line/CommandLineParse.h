#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "command_line/ExitStatus.h"

namespace octotrav::command_line {

/// Settings every parser of the project shares: `-h, --help` on the program and each
/// subcommand, `--version` on the program, the last of repeated options wins, and help whose
/// first line is "usage: ...".
void prepareApp(CLI::App& app);

/// What a parse came to.
struct ParseOutcome {
  enum Kind { kRun, kHelp, kVersion, kBadUsage };
  Kind kind = kRun;
  /// The help or the version (for stdout), or the problem (for stderr, see `where`).
  std::string text;
  /// The program and subcommand the help or the problem is about ("octotrav build").
  std::string where;
  /// 0 after help or version, kExitBadUsage after bad usage (meaningless for kRun).
  int exitCode() const { return kind == kBadUsage ? kExitBadUsage : 0; }
};

/// Parses args (without the program's name) with app. Never throws CLI11's parse errors: they
/// come back as kBadUsage with a message naming the problem.
ParseOutcome parseArgs(CLI::App& app, const std::vector<std::string>& args);

}  // namespace octotrav::command_line
