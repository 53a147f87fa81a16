#pragma once

namespace octotrav::command_line {

/// The project version ("0.1.0"), from the CMake project version; `--version` prints it.
const char* projectVersion();

}  // namespace octotrav::command_line
