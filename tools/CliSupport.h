#pragma once

#include <string>
#include <vector>

#include "command_line/ExitStatus.h"

namespace octotrav::cli {

/// Exit codes of every subcommand (docs/cli.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitFailedCheck = 1,
  kExitBadInput = command_line::kExitBadUsage,
};

/// Prints "octotrav <command>: <message>" on stderr and returns kExitBadInput.
int failUsage(const std::string& command, const std::string& message);

/// Parses a whole string as a finite decimal number; false for trailing text, NaN or infinity.
bool parseFiniteDouble(const std::string& text, double& out);

/// Parses a positive finite number given to `option` (e.g. "--resolution"); on failure fills
/// `error` with a message naming the option and the value.
bool parsePositiveOption(const std::string& option, const std::string& text, double& out,
                         std::string& error);

/// Splits "a,b,c" at commas.
std::vector<std::string> splitCommas(const std::string& text);

bool endsWith(const std::string& s, const std::string& suffix);

/// True when stderr is a terminal (progress lines are drawn only then).
bool stderrIsTerminal();

}  // namespace octotrav::cli
