#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace octotrav::scenarios {

/// One scene file of a generated world: its file name and its YAML text.
struct GeneratedSceneFile {
  std::string file_name;
  std::string yaml;
};

/// A multi-level world drawn from a seed, so that no fixed scene can be tuned to
/// (docs/scenarios.md, "Generated worlds"): a floor with a pit, holes, kerbs, tables, beams,
/// walls and rubble; a concrete deck and a steel deck at 2-4 m on pillars, with holes, joined
/// to the floor by a ramp up and a ramp down and by a stair flight; a stair flight down into the
/// pit; a platform with a drop edge reached by a ramp. The robot drives up one ramp, along both
/// decks, down the other, back under the decks and onto the platform. The same seed gives the
/// same bytes.
///
/// Two scene files of the one world: `world_<seed>.yaml` at the robot config's resolution and
/// range (the shipped 0.05 m and 30 m), `world_<seed>_res010.yaml` at 0.1 m.
std::vector<GeneratedSceneFile> generateWorld(uint32_t seed);

}  // namespace octotrav::scenarios
