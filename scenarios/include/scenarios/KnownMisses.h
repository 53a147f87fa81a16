#pragma once

#include <set>
#include <string>
#include <utility>

#include "octree_trav/Status.h"

namespace octotrav::scenarios {

/// The checks that scenes are known to miss today: a text file of lines `SCENE CHECK` (a
/// scene's name, a check as checkExpectations names it: unsafe_share, hazard_recall, f1:deck,
/// ...), `#` to the end of a line a comment. The suite's runs print a listed miss with its
/// figures and report the run skipped instead of failed; any other miss fails. It is the list
/// of what the estimator does not meet yet, kept in the open (docs/scenarios.md, "Known
/// misses"), never a looser threshold.
class KnownMisses {
 public:
  KnownMisses() = default;
  /// Reads the file; a line that is not two words is refused with its number.
  static Result<KnownMisses> load(const std::string& path);
  static Result<KnownMisses> parse(const std::string& text, const std::string& where);

  bool contains(const std::string& scene, const std::string& check) const {
    return entries_.count({scene, check}) != 0;
  }
  /// The checks listed for a scene.
  std::set<std::string> checksOf(const std::string& scene) const;

 private:
  std::set<std::pair<std::string, std::string>> entries_;
};

}  // namespace octotrav::scenarios
