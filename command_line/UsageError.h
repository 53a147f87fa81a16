#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace octotrav::command_line {

/// CLI11's parse error in the words the project's messages use: "unknown option '--bogus'",
/// "--map needs a value", "unexpected argument 'b.ot'"; other errors keep CLI11's text.
/// `app` is the program whose parse failed (its left-over arguments name the unknown ones).
std::string describeUsageError(const CLI::ParseError& e, const CLI::App& app);

}  // namespace octotrav::command_line
