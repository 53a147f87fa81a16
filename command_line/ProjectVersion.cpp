#include "command_line/ProjectVersion.h"

namespace octotrav::command_line {

const char* projectVersion() { return OCTOTRAV_PROJECT_VERSION; }

}  // namespace octotrav::command_line
