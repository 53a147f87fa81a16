#include "CsvTable.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "octree_trav/util/AtomicFile.h"

namespace octotrav::tactile {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

Result<CsvTable> CsvTable::parse(const std::string& text, const std::string& name) {
  CsvTable table;
  table.path = name;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (!have_header) {
      table.header = splitCells(t);
      have_header = true;
      continue;
    }
    table.rows.push_back(splitCells(t));
    table.line_numbers.push_back(number);
  }
  if (!have_header) return Status::badFile("'" + name + "' has no header line");
  return table;
}

Result<CsvTable> CsvTable::read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::notFound("cannot open '" + path + "'");
  std::ostringstream text;
  text << f.rdbuf();
  if (f.bad()) return Status::io("error reading '" + path + "'");
  return parse(text.str(), path);
}

Result<double> parseNumber(const std::string& cell, const std::string& where) {
  if (cell.empty()) return Status::badFile(where + ": empty value");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    return Status::badFile(where + ": '" + cell + "' is not a finite number");
  return v;
}

Status writeFileAtomic(const std::string& path, const std::string& text) {
  return util::writeFileAtomically(path, "CSV", text);
}

}  // namespace octotrav::tactile
