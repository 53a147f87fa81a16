#include "tactile_layer/FrameValidator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace octotrav::tactile {

const char* refusalName(Refusal r) {
  switch (r) {
    case Refusal::kNone:
      return "none";
    case Refusal::kUnknownModule:
      return "unknown_module";
    case Refusal::kWrongSize:
      return "wrong_size";
    case Refusal::kStampOutlier:
      return "stamp_outlier";
    case Refusal::kValueOutOfRange:
      return "value_out_of_range";
    case Refusal::kNoPose:
      return "no_pose";
    case Refusal::kNoFlipperAngle:
      return "no_flipper_angle";
  }
  return "?";
}

void RefusalCounts::add(Refusal r) {
  switch (r) {
    case Refusal::kNone:
      break;
    case Refusal::kUnknownModule:
      ++unknown_module;
      break;
    case Refusal::kWrongSize:
      ++wrong_size;
      break;
    case Refusal::kStampOutlier:
      ++stamp_outlier;
      break;
    case Refusal::kValueOutOfRange:
      ++value_out_of_range;
      break;
    case Refusal::kNoPose:
      ++no_pose;
      break;
    case Refusal::kNoFlipperAngle:
      ++no_flipper_angle;
      break;
  }
}

std::size_t RefusalCounts::total() const {
  return unknown_module + wrong_size + stamp_outlier + value_out_of_range + no_pose +
         no_flipper_angle;
}

std::string FrameValidator::Config::print() const {
  std::ostringstream s;
  s << "raw_min: " << raw_min << "\nraw_max: " << raw_max
    << "\nmax_stamp_spread_s: " << max_stamp_spread_s << "\n";
  return s.str();
}

FrameValidator::FrameValidator(ModuleRegistry registry, Config config)
    : registry_(std::move(registry)), config_(config) {}

FrameCheck FrameValidator::checkModule(const ModuleFrame& f) const {
  FrameCheck out;
  const std::string where = "tactile frame from module '" + f.module_id + "'";
  const PadInfo* pad = registry_.find(f.module_id);
  if (!pad) {
    out.refusal = Refusal::kUnknownModule;
    out.status = Status::invalid(where + ": unknown module id (not in the robot config)");
    return out;
  }
  const int expect = pad->geometry.cells();
  if (f.rows != pad->geometry.rows || f.cols != pad->geometry.cols ||
      static_cast<int>(f.raw.size()) != f.rows * f.cols) {
    out.refusal = Refusal::kWrongSize;
    std::ostringstream m;
    m << where << " (pad '" << pad->name << "'): wrong size " << f.rows << " x " << f.cols
      << " with " << f.raw.size() << " values, expected " << pad->geometry.rows << " x "
      << pad->geometry.cols << " = " << expect;
    out.status = Status::invalid(m.str());
    return out;
  }
  if (!std::isfinite(f.stamp_s)) {
    out.refusal = Refusal::kStampOutlier;
    out.status = Status::invalid(where + ": time stamp is not a finite number");
    return out;
  }
  for (std::size_t i = 0; i < f.raw.size(); ++i) {
    const double v = f.raw[i];
    if (!(v >= config_.raw_min && v <= config_.raw_max)) {
      out.refusal = Refusal::kValueOutOfRange;
      std::ostringstream m;
      m << where << " (pad '" << pad->name << "'): value " << v << " at contact point (row "
        << i / f.cols << ", col " << i % f.cols << ") is outside the sensor range ["
        << config_.raw_min << ", " << config_.raw_max << "]";
      out.status = Status::invalid(m.str());
      return out;
    }
  }
  out.pad = pad;
  return out;
}

std::vector<FrameCheck> FrameValidator::check(const RobotFrame& frame) const {
  std::vector<FrameCheck> out;
  out.reserve(frame.modules.size());
  std::vector<double> stamps;
  for (const auto& m : frame.modules) {
    out.push_back(checkModule(m));
    if (out.back().pad) stamps.push_back(m.stamp_s);
  }
  if (stamps.size() < 2) return out;
  // The median is robust to the one module whose clock ran away.
  std::sort(stamps.begin(), stamps.end());
  const std::size_t n = stamps.size();
  const double median = n % 2 ? stamps[n / 2] : 0.5 * (stamps[n / 2 - 1] + stamps[n / 2]);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!out[i].pad) continue;
    const double d = frame.modules[i].stamp_s - median;
    if (std::abs(d) > config_.max_stamp_spread_s) {
      std::ostringstream m;
      m << "tactile frame from module '" << frame.modules[i].module_id << "' (pad '"
        << out[i].pad->name << "'): time stamp " << frame.modules[i].stamp_s << " s is " << d
        << " s from the other modules' median " << median << " s (limit "
        << config_.max_stamp_spread_s << " s)";
      out[i].pad = nullptr;
      out[i].refusal = Refusal::kStampOutlier;
      out[i].status = Status::invalid(m.str());
    }
  }
  return out;
}

}  // namespace octotrav::tactile
