#pragma once

#include <string>
#include <utility>
#include <vector>

#include "octree_trav/Status.h"
#include "tactile_layer/ModuleRegistry.h"
#include "tactile_layer/TactileFrame.h"

namespace octotrav::tactile {

/// Why a module frame was refused. Each reason has its own counter (RefusalCounts).
enum class Refusal {
  kNone,
  kUnknownModule,    ///< the id is not one of the robot config's modules
  kWrongSize,        ///< rows x cols, or the number of values, differs from the module's pad
  kStampOutlier,     ///< non-finite stamp, or too far from the other modules' stamps
  kValueOutOfRange,  ///< a raw value outside the sensor's range (or not finite)
  kNoPose,           ///< no base pose near enough in time
  kNoFlipperAngle,   ///< a flipper pad with no flipper angle near enough in time
};

const char* refusalName(Refusal r);

/// Refusals by reason, summed over every frame a fuser or a reader saw.
struct RefusalCounts {
  std::size_t unknown_module = 0;
  std::size_t wrong_size = 0;
  std::size_t stamp_outlier = 0;
  std::size_t value_out_of_range = 0;
  std::size_t no_pose = 0;
  std::size_t no_flipper_angle = 0;

  void add(Refusal r);
  std::size_t total() const;
};

/// The verdict on one module frame: its pad when accepted, or the reason and a message.
struct FrameCheck {
  const PadInfo* pad = nullptr;
  Refusal refusal = Refusal::kNone;
  Status status;
};

/// Checks module frames against the robot's modules before anything uses them.
class FrameValidator {
 public:
  struct Config {
    double raw_min = 0.0;    ///< lowest raw value the sensor can send
    double raw_max = 255.0;  ///< highest raw value the sensor can send (8-bit ADC)
    /// A module frame whose stamp differs from the median stamp of its robot frame by more than
    /// this is refused [s].
    double max_stamp_spread_s = 0.5;
    std::string print() const;
  };

  FrameValidator(ModuleRegistry registry, Config config);
  explicit FrameValidator(ModuleRegistry registry)
      : FrameValidator(std::move(registry), Config()) {}
  const ModuleRegistry& registry() const { return registry_; }

  /// One verdict per module frame, in order. Checks: known id, size, stamp, values.
  std::vector<FrameCheck> check(const RobotFrame& frame) const;
  /// One module frame alone (no stamp-spread check).
  FrameCheck checkModule(const ModuleFrame& frame) const;

  const Config& config() const { return config_; }

 private:
  ModuleRegistry registry_;
  Config config_;
};

}  // namespace octotrav::tactile
