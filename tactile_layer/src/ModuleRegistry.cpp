#include "tactile_layer/ModuleRegistry.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace octotrav::tactile {

const std::vector<std::string>& flipperNames() {
  static const std::vector<std::string> names = {"fl", "fr", "bl", "br"};
  return names;
}

std::string ModuleRegistry::normaliseId(const std::string& id) {
  std::string out = id;
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return out;
}

Result<ModuleRegistry> ModuleRegistry::fromParams(const RobotParams& params) {
  ModuleRegistry reg;
  for (const auto& m : params.tactile_modules) {
    const std::string where = "ModuleRegistry: tactile module '" + m.name + "' (id '" + m.id + "')";
    if (m.id.empty()) return Status::invalid(where + ": empty id");
    if (reg.find(m.id)) return Status::invalid(where + ": id used by two modules");
    if (reg.findByName(m.name)) return Status::invalid(where + ": pad name used twice");
    PadInfo p;
    p.id = normaliseId(m.id);
    p.name = m.name;
    p.link = m.link;
    p.geometry = PadGeometry{m.rows, m.cols, m.size_x_m, m.size_y_m};
    if (m.name == "chassis") {
      p.kind = PadKind::kChassis;
    } else {
      const auto us = m.name.find('_');
      const std::string fl = m.name.substr(0, us);
      const std::string side = us == std::string::npos ? "" : m.name.substr(us + 1);
      const auto& names = flipperNames();
      if (std::find(names.begin(), names.end(), fl) == names.end() ||
          (side != "top" && side != "bottom"))
        return Status::invalid(where +
                               ": pad name must be 'chassis' or '<fl|fr|bl|br>_<top|bottom>'");
      p.kind = PadKind::kFlipper;
      p.flipper = fl;
      p.side = side == "top" ? PadSide::kTop : PadSide::kBottom;
    }
    if (m.rows <= 0 || m.cols <= 0)
      return Status::invalid(where + ": rows and cols must be positive");
    if (!(m.size_x_m > 0.0) || !(m.size_y_m > 0.0) || !std::isfinite(m.size_x_m) ||
        !std::isfinite(m.size_y_m))
      return Status::invalid(where + ": size_x_m and size_y_m must be positive");
    if (m.link.empty()) return Status::invalid(where + ": no URDF link");
    reg.pads_.push_back(p);
  }
  return reg;
}

const PadInfo* ModuleRegistry::find(const std::string& id) const {
  const std::string n = normaliseId(id);
  for (const auto& p : pads_)
    if (p.id == n) return &p;
  return nullptr;
}

const PadInfo* ModuleRegistry::findByName(const std::string& name) const {
  for (const auto& p : pads_)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace octotrav::tactile
