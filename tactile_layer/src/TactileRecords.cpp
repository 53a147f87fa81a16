#include "tactile_layer/TactileRecords.h"

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "CsvTable.h"

namespace octotrav::tactile {
namespace {

std::string at(const CsvTable& t, std::size_t i) {
  return "'" + t.path + "' line " + std::to_string(t.line_numbers[i]);
}

Status needColumns(const CsvTable& t, const std::vector<std::string>& cols) {
  for (std::size_t k = 0; k < cols.size(); ++k)
    if (k >= t.header.size() || t.header[k] != cols[k]) {
      std::string expect;
      for (const auto& c : cols) expect += (expect.empty() ? "" : ",") + c;
      return Status::badFile("'" + t.path + "': header must be '" + expect + "'");
    }
  return Status::ok();
}

Result<std::vector<double>> numbers(const CsvTable& t, std::size_t i, std::size_t n) {
  const auto& row = t.rows[i];
  if (row.size() != n)
    return Status::badFile(at(t, i) + ": " + std::to_string(row.size()) + " cells, expected " +
                           std::to_string(n));
  std::vector<double> v;
  for (std::size_t k = 0; k < n; ++k) {
    auto x = parseNumber(row[k], at(t, i) + " column " + t.header[k]);
    if (!x) return x.status();
    v.push_back(*x);
  }
  return v;
}

Status prefixed(const Status& s) { return Status(s.code(), "TactileRecords: " + s.message()); }

Result<std::vector<RobotFrame>> framesFrom(const Result<CsvTable>& table) {
  if (!table) return prefixed(table.status());
  const CsvTable& t = table.value();
  if (auto s = needColumns(t, {"stamp", "module", "rows", "cols", "values"}); !s) return s;
  std::vector<RobotFrame> frames;
  std::set<std::string> in_frame;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    if (row.size() != 5)
      return Status::badFile(at(t, i) + ": " + std::to_string(row.size()) +
                             " cells, expected 5 (stamp,module,rows,cols,values)");
    ModuleFrame f;
    auto stamp = parseNumber(row[0], at(t, i) + " column stamp");
    if (!stamp) return stamp.status();
    f.stamp_s = *stamp;
    f.module_id = row[1];
    if (f.module_id.empty()) return Status::badFile(at(t, i) + ": empty module id");
    auto rows = parseNumber(row[2], at(t, i) + " column rows");
    if (!rows) return rows.status();
    auto cols = parseNumber(row[3], at(t, i) + " column cols");
    if (!cols) return cols.status();
    if (*rows < 0 || *cols < 0 || *rows > 1000 || *cols > 1000 || *rows != std::floor(*rows) ||
        *cols != std::floor(*cols))
      return Status::badFile(at(t, i) + ": rows and cols must be whole numbers in 0..1000");
    f.rows = static_cast<int>(*rows);
    f.cols = static_cast<int>(*cols);
    std::istringstream vals(row[4]);
    std::string cell;
    while (vals >> cell) {
      auto v = parseNumber(cell, at(t, i) + " column values");
      if (!v) return v.status();
      f.raw.push_back(*v);
    }
    const std::string key = f.module_id;
    if (frames.empty() || in_frame.count(key)) {
      frames.emplace_back();
      in_frame.clear();
    }
    in_frame.insert(key);
    frames.back().modules.push_back(std::move(f));
  }
  return frames;
}

}  // namespace

Result<std::vector<RobotFrame>> TactileRecords::readTactile(const std::string& path) {
  return framesFrom(CsvTable::read(path));
}

Result<std::vector<RobotFrame>> TactileRecords::parseTactile(const std::string& text,
                                                             const std::string& name) {
  return framesFrom(CsvTable::parse(text, name));
}

Status TactileRecords::readFlippers(const std::string& path, FlipperBuffer& out) {
  auto table = CsvTable::read(path);
  if (!table) return prefixed(table.status());
  const CsvTable& t = *table;
  if (auto s = needColumns(t, {"stamp", "fl", "fr", "bl", "br"}); !s) return s;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    auto v = numbers(t, i, 5);
    if (!v) return v.status();
    const double d2r = M_PI / 180.0;
    const FlipperAngles a{(*v)[1] * d2r, (*v)[2] * d2r, (*v)[3] * d2r, (*v)[4] * d2r};
    if (auto s = out.add((*v)[0], a); !s) return Status::badFile(at(t, i) + ": " + s.message());
  }
  return Status::ok();
}

Status TactileRecords::readBasePoses(const std::string& path, PoseBuffer& out) {
  auto table = CsvTable::read(path);
  if (!table) return prefixed(table.status());
  const CsvTable& t = *table;
  if (auto s = needColumns(t, {"stamp", "x", "y", "z", "qw", "qx", "qy", "qz"}); !s) return s;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    auto v = numbers(t, i, 8);
    if (!v) return v.status();
    const auto& x = *v;
    if (auto s = out.add(x[0], Eigen::Vector3d(x[1], x[2], x[3]),
                         Eigen::Quaterniond(x[4], x[5], x[6], x[7]));
        !s)
      return Status::badFile(at(t, i) + ": " + s.message());
  }
  return Status::ok();
}

Status TactileRecords::writeTactile(const std::string& path,
                                    const std::vector<RobotFrame>& frames) {
  std::ostringstream o;
  o << "stamp,module,rows,cols,values\n";
  for (const auto& f : frames) {
    for (const auto& m : f.modules) {
      o << std::setprecision(12) << m.stamp_s << ',' << m.module_id << ',' << m.rows << ','
        << m.cols << ',';
      for (std::size_t k = 0; k < m.raw.size(); ++k) o << (k ? " " : "") << m.raw[k];
      o << '\n';
    }
  }
  return writeFileAtomic(path, o.str());
}

}  // namespace octotrav::tactile
