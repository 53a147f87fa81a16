#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"

namespace octotrav::cli {

/// The robot parameters for a subcommand: loaded from `robot_path`, or from the shipped default
/// configuration (found relative to the program) when it is empty.
Result<RobotParams> loadRobotParams(const std::string& robot_path);

/// Declares `--robot CONFIG` on a subcommand, its value going to `robot_path`.
void addRobotOption(CLI::App& app, std::string& robot_path);

}  // namespace octotrav::cli
