#pragma once

namespace octotrav::command_line {

/// The exit status of bad usage and bad input in every program of the project (CLI11's own
/// codes, 100 and up, are never used).
constexpr int kExitBadUsage = 2;

}  // namespace octotrav::command_line
