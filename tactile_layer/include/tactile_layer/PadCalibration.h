#pragma once

#include <array>
#include <string>
#include <vector>

#include "octree_trav/Status.h"
#include "tactile_layer/ModuleRegistry.h"
#include "tactile_layer/MonotoneCurve.h"
#include "tactile_layer/PressureMatrix.h"
#include "tactile_layer/TactileFrame.h"

namespace octotrav::tactile {

struct CsvTable;  // private reader of the calibration file

/// Raw value -> pressure through the per-zone response of the paper's Table I.
///
/// The file (RobotParams::calibration_path) has the columns `weight_g` and, per zone NN in
/// {11, 12, 21, 22}, `zoneNN_max` and `zoneNN_avg` (raw units). Each zone's curve maps the zone
/// average raw value to the pressure of the weight spread over the zone (a quarter of the
/// chassis pad): p = weight * g / (A_pad / 4). The maxima are read but not used: they saturate
/// near 145 already at 2.6 kg. Between the measured weights the curve is monotone cubic
/// (MonotoneCurve); where two weights gave the same raw value, the lighter one is kept. A raw
/// value at or above a zone's top knot is saturated: flagged, and given the top pressure.
///
/// Zone NN is row half N (rows with x < 0 in the pad frame are half 1) and column half N
/// (columns with y < 0 are half 1); the centre row and column of an odd-sized pad belong to both
/// halves and take the mean pressure of the zones they belong to. Flipper pads (not in Table I)
/// use the curve of the four zones' mean response.
class PadCalibration {
 public:
  static constexpr int kZones = 4;
  static const std::array<const char*, kZones>& zoneNames();  ///< "11", "12", "21", "22"

  static Result<PadCalibration> loadCsv(const std::string& path);
  static Result<PadCalibration> parseCsv(const std::string& text, const std::string& name);

  /// Pressure of one zone's curve [kPa]; zone in 0..3 (11, 12, 21, 22), 4 = the flipper curve.
  double pressureKpa(int zone, double raw) const;
  /// Raw value at and above which zone's response is saturated.
  double saturationRaw(int zone) const;
  /// The zones (0..3) contact point (r, c) of a rows x cols chassis pad belongs to (1, 2 or 4).
  static std::vector<int> zonesOfCell(int r, int c, int rows, int cols);

  /// Pressure [kPa] that contact point (r, c) of the pad reads at a raw value, exactly as
  /// calibrate() computes it (the mean of its zones' curves; the flipper curve on flipper pads).
  double cellPressureKpa(const PadInfo& pad, int r, int c, double raw) const;
  /// The inverse, for simulated pads: the raw value at which contact point (r, c) reads
  /// pressure_kpa. A pressure at or beyond the top of the response gives the cell's saturation
  /// raw value (the largest of its zones' top knots), which calibrate() flags as saturated;
  /// zero or less gives 0.
  double rawForPressure(const PadInfo& pad, int r, int c, double pressure_kpa) const;
  /// Raw value at and above which contact point (r, c) of the pad is saturated in every zone.
  double cellSaturationRaw(const PadInfo& pad, int r, int c) const;

  /// Calibrates a validated module frame of the given pad.
  PressureMatrix calibrate(const ModuleFrame& frame, const PadInfo& pad) const;

  const std::vector<double>& weightsG() const { return weights_g_; }
  /// The measured zone-average raw values, per zone, at weightsG().
  const std::vector<double>& zoneAverages(int zone) const { return avg_[zone]; }
  /// Pressure of a weight spread over one zone [kPa].
  static double zonePressureKpa(double weight_g);
  static constexpr int kFlipperCurve = 4;

 private:
  static Result<PadCalibration> fromTable(const Result<CsvTable>& table, const std::string& name);
  std::vector<double> weights_g_;
  std::array<std::vector<double>, kZones> avg_;
  std::array<MonotoneCurve, kZones + 1> curves_;
};

}  // namespace octotrav::tactile
