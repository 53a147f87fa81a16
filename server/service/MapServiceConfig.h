#pragma once

#include <cstdint>
#include <sstream>
#include <string>

namespace octotrav::server {

/// Settings of the MapService; the command line fills them.
struct MapServiceConfig {
  std::string save_to;                       ///< default file of save requests and autosave
  uint32_t box_page_limit = 100000;          ///< voxels in one query_box page at most
  uint64_t grid_max_cells = 16u << 20;       ///< larger grid2d requests are refused
  uint32_t query_max_points = 1000000;       ///< larger query_points requests are refused
  double stamp_backwards_tolerance_s = 1.0;  ///< inputs older than the last by more: refused
  double quaternion_tolerance = 1e-3;        ///< | |q| - 1 | above it: refused
  /// The traversability update runs once every refresh_every scans (1: after each; 0 is
  /// refused: nothing else would bound how stale the scores get).
  unsigned refresh_every = 1;
  /// Scans still pending when no scan came for this long are folded in (0: never).
  unsigned refresh_idle_ms = 200;
  /// Threads of a scan's insertion and traversability update (the result is the same on any
  /// number). 0: chosen per scan (ScanThreadPolicy), one or kAutoMaxThreads.
  unsigned threads = 0;
  static constexpr unsigned kAutoMaxThreads = 2;
  /// Predictions kept for the queries that follow until a change near them (PredictionMemo);
  /// off, every prediction is made anew (each copy of the map keeps up to about 10 MB).
  bool prediction_memo = true;

  std::string print() const {
    std::ostringstream s;
    s << "save_to: " << save_to << "\nbox_page_limit: " << box_page_limit
      << "\ngrid_max_cells: " << grid_max_cells << "\nquery_max_points: " << query_max_points
      << "\nstamp_backwards_tolerance_s: " << stamp_backwards_tolerance_s
      << "\nquaternion_tolerance: " << quaternion_tolerance << "\nrefresh_every: " << refresh_every
      << "\nrefresh_idle_ms: " << refresh_idle_ms
      << "\nthreads: " << (threads == 0 ? std::string("auto") : std::to_string(threads))
      << "\nprediction_memo: " << (prediction_memo ? "on" : "off") << "\n";
    return s.str();
  }
};

}  // namespace octotrav::server
