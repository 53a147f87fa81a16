#pragma once

#include <gtest/gtest.h>

#include "TempDir.h"

#include <fstream>
#include <sstream>
#include <string>

namespace octotrav::robot::test {

using octotrav::test::TempDir;

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string shippedConfigDir() { return OCTOTRAV_TEST_CONFIG_DIR; }
inline std::string shippedYaml() { return shippedConfigDir() + "/robots/tracked_rescue.yaml"; }
inline std::string shippedUrdf() { return shippedConfigDir() + "/robots/tracked_rescue.urdf"; }

}  // namespace octotrav::robot::test
