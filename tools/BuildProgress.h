#pragma once

#include <cstddef>
#include <string>

namespace octotrav::cli {

/// The progress line of `octotrav build` on stderr, redrawn in place: "scan i/N" with the
/// phase (inserting, updating traversability, saving). Drawn only when stderr is a terminal:
/// a log file or a pipe gets the summary alone.
class BuildProgress {
 public:
  BuildProgress(std::size_t total_scans, bool draw) : total_(total_scans), draw_(draw) {}

  /// Scan `done` (inserted or skipped, counted from 1) is being inserted.
  void inserting(std::size_t done, std::size_t skipped, const std::string& where,
                 std::size_t points);
  void updatingTraversability();
  void saving(const std::string& path);
  /// Ends the line (before a message or the summary); the next call draws a new one.
  void end();

 private:
  void draw(const std::string& text);

  std::size_t total_;
  std::size_t done_ = 0;
  bool draw_;
  bool drawn_ = false;
};

}  // namespace octotrav::cli
