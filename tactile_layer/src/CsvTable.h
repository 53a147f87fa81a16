#pragma once

#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::tactile {

/// A comma-separated file read whole: a header line and data rows. Blank lines and lines that
/// start with '#' are skipped; cells are trimmed. Private to the tactile layer.
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> line_numbers;  ///< 1-based line of each row in the file, for messages

  /// Index of a header column, -1 when absent.
  int column(const std::string& name) const;

  static Result<CsvTable> read(const std::string& path);
  static Result<CsvTable> parse(const std::string& text, const std::string& name);
};

/// Parses a finite decimal; the message names the file, line and column.
Result<double> parseNumber(const std::string& cell, const std::string& where);

/// Writes a CSV text to path atomically (util::writeFileAtomically).
Status writeFileAtomic(const std::string& path, const std::string& text);

}  // namespace octotrav::tactile
