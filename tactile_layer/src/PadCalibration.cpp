#include "tactile_layer/PadCalibration.h"

#include <algorithm>
#include <numeric>

#include "CsvTable.h"
#include "tactile_layer/PadGeometry.h"

namespace octotrav::tactile {

double PressureMatrix::maxPressure() const {
  return pressure_kpa.empty() ? 0.0 : *std::max_element(pressure_kpa.begin(), pressure_kpa.end());
}

double PressureMatrix::sumForce() const {
  return std::accumulate(force_n.begin(), force_n.end(), 0.0);
}

namespace {

constexpr double kGravity = 9.80665;  // m/s^2

// Knots of one zone: raw strictly increasing (repeats keep the lighter weight), pressure.
Result<MonotoneCurve> zoneCurve(const std::vector<double>& raw, const std::vector<double>& w_g,
                                const std::string& where) {
  std::vector<double> x, y;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    if (!x.empty() && raw[k] < x.back())
      return Status::badFile(where + ": the zone average falls from " + std::to_string(x.back()) +
                             " to " + std::to_string(raw[k]) + " at weight " +
                             std::to_string(w_g[k]) + " g (the response must be monotone)");
    if (!x.empty() && raw[k] == x.back()) continue;
    x.push_back(raw[k]);
    y.push_back(PadCalibration::zonePressureKpa(w_g[k]));
  }
  auto c = MonotoneCurve::fit(x, y);
  if (!c) return Status::badFile(where + ": " + c.status().message());
  return c;
}

}  // namespace

const std::array<const char*, PadCalibration::kZones>& PadCalibration::zoneNames() {
  static const std::array<const char*, kZones> names = {"11", "12", "21", "22"};
  return names;
}

double PadCalibration::zonePressureKpa(double weight_g) {
  const double zone_area_m2 = kChassisSizeXm * kChassisSizeYm / 4.0;
  return weight_g * 1e-3 * kGravity / zone_area_m2 * 1e-3;
}

Result<PadCalibration> PadCalibration::loadCsv(const std::string& path) {
  return fromTable(CsvTable::read(path), path);
}

Result<PadCalibration> PadCalibration::parseCsv(const std::string& text, const std::string& name) {
  return fromTable(CsvTable::parse(text, name), name);
}

Result<PadCalibration> PadCalibration::fromTable(const Result<CsvTable>& table,
                                                 const std::string& name) {
  if (!table) return Status(table.status().code(), "PadCalibration: " + table.status().message());
  const CsvTable& t = table.value();
  const std::string where = "PadCalibration: '" + name + "'";
  const int cw = t.column("weight_g");
  if (cw < 0) return Status::badFile(where + ": no column 'weight_g'");
  std::array<int, kZones> cz{};
  for (int z = 0; z < kZones; ++z) {
    cz[z] = t.column(std::string("zone") + zoneNames()[z] + "_avg");
    if (cz[z] < 0) return Status::badFile(where + ": no column 'zone" + zoneNames()[z] + "_avg'");
  }
  if (t.rows.size() < 2) return Status::badFile(where + ": fewer than two calibration rows");
  PadCalibration cal;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    const std::string at = where + " line " + std::to_string(t.line_numbers[i]);
    if (row.size() != t.header.size())
      return Status::badFile(at + ": " + std::to_string(row.size()) + " cells, header has " +
                             std::to_string(t.header.size()));
    auto w = parseNumber(row[cw], at + " column weight_g");
    if (!w) return w.status();
    if (!cal.weights_g_.empty() && !(*w > cal.weights_g_.back()))
      return Status::badFile(at + ": weights must increase");
    cal.weights_g_.push_back(*w);
    for (int z = 0; z < kZones; ++z) {
      auto v = parseNumber(row[cz[z]], at + " column " + t.header[cz[z]]);
      if (!v) return v.status();
      cal.avg_[z].push_back(*v);
    }
  }
  std::vector<double> mean(cal.weights_g_.size(), 0.0);
  for (int z = 0; z < kZones; ++z) {
    auto c = zoneCurve(cal.avg_[z], cal.weights_g_, where + " zone " + zoneNames()[z]);
    if (!c) return c.status();
    cal.curves_[z] = *c;
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] += cal.avg_[z][k] / kZones;
  }
  auto c = zoneCurve(mean, cal.weights_g_, where + " mean of the zones");
  if (!c) return c.status();
  cal.curves_[kFlipperCurve] = *c;
  return cal;
}

double PadCalibration::pressureKpa(int zone, double raw) const { return curves_[zone](raw); }

double PadCalibration::saturationRaw(int zone) const { return curves_[zone].back(); }

std::vector<int> PadCalibration::zonesOfCell(int r, int c, int rows, int cols) {
  // Half 1 below the pad's centre line, half 2 above it, both on an odd pad's centre line.
  auto halves = [](int i, int n) {
    std::vector<int> h;
    if (2 * i + 1 <= n) h.push_back(0);
    if (2 * i + 1 >= n) h.push_back(1);
    return h;
  };
  std::vector<int> zones;
  for (int hr : halves(r, rows))
    for (int hc : halves(c, cols)) zones.push_back(2 * hr + hc);
  return zones;
}

namespace {
std::vector<int> zonesOf(const PadInfo& pad, int r, int c) {
  return pad.kind == PadKind::kChassis
             ? PadCalibration::zonesOfCell(r, c, pad.geometry.rows, pad.geometry.cols)
             : std::vector<int>{PadCalibration::kFlipperCurve};
}
}  // namespace

double PadCalibration::cellPressureKpa(const PadInfo& pad, int r, int c, double raw) const {
  const std::vector<int> zones = zonesOf(pad, r, c);
  double p = 0.0;
  for (int z : zones) p += pressureKpa(z, raw);
  return p / static_cast<double>(zones.size());
}

double PadCalibration::cellSaturationRaw(const PadInfo& pad, int r, int c) const {
  double top = 0.0;
  for (int z : zonesOf(pad, r, c)) top = std::max(top, saturationRaw(z));
  return top;
}

double PadCalibration::rawForPressure(const PadInfo& pad, int r, int c, double pressure_kpa) const {
  if (!(pressure_kpa > 0.0)) return 0.0;
  const std::vector<int> zones = zonesOf(pad, r, c);
  const double top = cellSaturationRaw(pad, r, c);
  if (pressure_kpa >= cellPressureKpa(pad, r, c, top)) return top;
  if (zones.size() == 1) return curves_[zones.front()].inverse(pressure_kpa);
  // A cell on the centre line reads the mean of its zones' curves, itself monotone: bisection.
  double lo = 0.0, hi = top;
  while (hi - lo > 1e-9 * top) {
    const double mid = 0.5 * (lo + hi);
    if (cellPressureKpa(pad, r, c, mid) >= pressure_kpa) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

PressureMatrix PadCalibration::calibrate(const ModuleFrame& frame, const PadInfo& pad) const {
  PressureMatrix m;
  m.pad = pad.name;
  m.stamp_s = frame.stamp_s;
  m.rows = pad.geometry.rows;
  m.cols = pad.geometry.cols;
  const std::size_t n = static_cast<std::size_t>(m.rows * m.cols);
  m.pressure_kpa.assign(n, 0.0);
  m.force_n.assign(n, 0.0);
  m.saturated.assign(n, 0);
  const double cell_area = pad.geometry.cellArea();
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r * m.cols + c);
      const double raw = frame.raw[i];
      std::vector<int> zones = pad.kind == PadKind::kChassis ? zonesOfCell(r, c, m.rows, m.cols)
                                                             : std::vector<int>{kFlipperCurve};
      double p = 0.0;
      for (int z : zones) {
        p += pressureKpa(z, raw);
        if (raw >= saturationRaw(z)) m.saturated[i] = 1;
      }
      p /= static_cast<double>(zones.size());
      m.pressure_kpa[i] = p;
      m.force_n[i] = p * 1e3 * cell_area;
    }
  }
  return m;
}

}  // namespace octotrav::tactile
