#include "ScanSequence.h"

#include <fstream>

#include "CliSupport.h"
#include "SensorPose.h"

namespace octotrav::cli {

namespace {

std::string trimLineEnd(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  return s;
}

}  // namespace

Result<std::vector<SequenceEntry>> readScanSequence(const std::string& folder) {
  const std::string csv = folder + (endsWith(folder, "/") ? "" : "/") + "poses.csv";
  std::ifstream in(csv);
  if (!in) return Status::notFound("scan sequence '" + folder + "' has no readable poses.csv");
  std::string line;
  if (!std::getline(in, line) || trimLineEnd(line) != kPosesHeader) {
    return Status::badFile(csv + ":1: the header must be '" + kPosesHeader + "', got '" +
                           trimLineEnd(line) + "'");
  }
  std::vector<SequenceEntry> entries;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    line = trimLineEnd(line);
    if (line.empty()) continue;
    SequenceEntry e;
    e.where = csv + ":" + std::to_string(line_no);
    const std::vector<std::string> f = splitCommas(line);
    if (f.size() != 9) {
      e.problem = Status::invalid(e.where + ": expected 9 comma-separated fields, got " +
                                  std::to_string(f.size()));
      entries.push_back(e);
      continue;
    }
    if (f[0].empty()) {
      e.problem = Status::invalid(e.where + ": empty file name");
    } else {
      e.path = f[0][0] == '/' ? f[0] : csv.substr(0, csv.size() - 9) + f[0];
    }
    if (e.problem.isOk() && !parseFiniteDouble(f[1], e.stamp_s)) {
      e.problem = Status::invalid(e.where + ": stamp is not a finite number: '" + f[1] + "'");
    }
    if (e.problem.isOk()) {
      Result<octomap::pose6d> pose =
          parseSensorPose(std::vector<std::string>(f.begin() + 2, f.end()));
      if (pose.isOk()) {
        e.T_W_S = pose.value();
      } else {
        e.problem = Status::invalid(e.where + ": " + pose.status().message());
      }
    }
    entries.push_back(e);
  }
  if (in.bad()) return Status::io("cannot read '" + csv + "'");
  return entries;
}

}  // namespace octotrav::cli
