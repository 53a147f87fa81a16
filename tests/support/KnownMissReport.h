#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

#include "octree_trav/Status.h"
#include "scenarios/KnownMisses.h"
#include "scenarios/ScenarioRunner.h"

namespace octotrav::test {

/// The known-miss list of a run: the file's, or an empty list when no file is given (every
/// check a gate).
inline Result<scenarios::KnownMisses> knownMissesFrom(const std::string& path) {
  if (path.empty()) return scenarios::KnownMisses();
  return scenarios::KnownMisses::load(path);
}

/// Sorts a run's misses against the list: a listed miss is printed `KNOWN MISS` with its
/// figures, any other fails the test, and a listed check the run met is printed `MET NOW`.
/// Returns how many misses were listed: the caller reports the run skipped when some were and
/// nothing failed (GTEST_SKIP has to be in the test's own body).
inline std::size_t reportKnownMisses(const scenarios::KnownMisses& known, const std::string& scene,
                                     const std::vector<std::string>& failures) {
  std::size_t listed = 0;
  for (const std::string& f : failures) {
    if (known.contains(scene, scenarios::missedCheck(f))) {
      std::cout << "KNOWN MISS " << scene << ": " << f << "\n";
      ++listed;
    } else {
      ADD_FAILURE() << scene << ": " << f;
    }
  }
  for (const std::string& check : known.checksOf(scene)) {
    bool missed = false;
    for (const std::string& f : failures) missed = missed || scenarios::missedCheck(f) == check;
    if (!missed) {
      std::cout << "MET NOW " << scene << ": " << check
                << " is listed as a known miss but was met: remove its line\n";
    }
  }
  return listed;
}

}  // namespace octotrav::test
