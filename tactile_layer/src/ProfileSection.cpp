#include "tactile_layer/ProfileSection.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace octotrav::tactile {
namespace {

// Samples of one pad's refined rows over the columns whose top-view y passes `keep`.
template <typename Keep>
void addRows(const PadPressure& p, Keep keep, SideProfile& out) {
  const RefinedGrid& g = p.refined;
  // Rows in the order of increasing top-view x (a back flipper's pad x points backwards).
  for (int step = 0; step < g.rows; ++step) {
    const int i = p.sign_x < 0 ? g.rows - 1 - step : step;
    double mx = 0.0, sum = 0.0;
    int n = 0;
    for (int j = 0; j < g.cols; ++j) {
      if (!keep(p.nodeY(j))) continue;
      const double v = g.at(i, j);
      mx = n == 0 ? v : std::max(mx, v);
      sum += v;
      ++n;
    }
    if (n == 0) continue;
    out.x_m.push_back(p.nodeX(i));
    out.max_kpa.push_back(mx);
    out.avg_kpa.push_back(sum / n);
    out.segment.push_back(p.pad.name);
  }
}

}  // namespace

ProfileSection ProfileSection::compute(const RobotPressure& robot) {
  ProfileSection s;
  auto all = [](double) { return true; };
  const PadPressure* chassis = robot.find("chassis");
  // Back to front: back flipper, chassis half, front flipper.
  if (const PadPressure* p = robot.flipper("bl")) addRows(*p, all, s.left);
  if (chassis)
    addRows(
        *chassis, [](double y) { return y > 1e-9; }, s.left);
  if (const PadPressure* p = robot.flipper("fl")) addRows(*p, all, s.left);
  if (const PadPressure* p = robot.flipper("br")) addRows(*p, all, s.right);
  if (chassis)
    addRows(
        *chassis, [](double y) { return y < -1e-9; }, s.right);
  if (const PadPressure* p = robot.flipper("fr")) addRows(*p, all, s.right);
  return s;
}

std::string ProfileSection::toCsv() const {
  std::ostringstream o;
  o << "side,segment,x_m,max_kpa,avg_kpa\n" << std::fixed;
  auto put = [&](const char* side, const SideProfile& p) {
    for (std::size_t k = 0; k < p.x_m.size(); ++k)
      o << side << ',' << p.segment[k] << ',' << std::setprecision(5) << p.x_m[k] << ','
        << std::setprecision(4) << p.max_kpa[k] << ',' << p.avg_kpa[k] << '\n';
  };
  put("left", left);
  put("right", right);
  return o.str();
}

}  // namespace octotrav::tactile
