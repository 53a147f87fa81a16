#pragma once

#include <string>
#include <vector>

#include "octree_trav/Status.h"
#include "scenarios/ScenarioRunner.h"

namespace octotrav::scenarios {

/// The table of scores `octotrav scenario run` prints: one row per scenario (and per level of a
/// multi-level one), fixed-width columns.
std::string formatScoreTable(const std::vector<const ScenarioResult*>& results);

/// The scores and the verdict of one run as one JSON object.
std::string scoresJson(const Scene& scene, const ScenarioResult& result);

/// Writes into dir (created when missing): <scene>.ot, per level <scene>_<level>_map.png (the
/// 2D projection), <scene>_<level>_truth.png and <scene>_<level>_errors.png, and
/// <scene>_scores.json. Every file is written atomically.
Status writeReport(const std::string& dir, const Scene& scene, const ScenarioResult& result);

}  // namespace octotrav::scenarios
