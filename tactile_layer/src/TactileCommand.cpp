#include "tactile_layer/TactileCommand.h"

#include <sys/stat.h>

#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "CsvTable.h"
#include "octree_trav/robot/RobotConfig.h"
#include "octree_trav/robot/RobotModel.h"
#include "tactile_layer/ContactKinematics.h"
#include "tactile_layer/FrameValidator.h"
#include "tactile_layer/PadCalibration.h"
#include "tactile_layer/PressureRenderer.h"
#include "tactile_layer/ProfileSection.h"
#include "tactile_layer/RobotPressure.h"
#include "tactile_layer/TactileRecords.h"

namespace octotrav::tactile {
namespace {

constexpr const char* kUsage =
    "usage: octotrav tactile render FRAME_FILE --out DIR [--method nearest|linear|cubic]\n"
    "                               [--robot CONFIG]\n"
    "\n"
    "Draws the pressure pictures of a recorded tactile frame: for the last frame of each\n"
    "module in FRAME_FILE (the tactile.csv format: stamp,module,rows,cols,values), writes\n"
    "  DIR/pressure.png         the whole robot's pressure distribution with a colour scale\n"
    "  DIR/profile.png          maximum and mean pressure along the left and right sides\n"
    "  DIR/profile.csv          the same as data (side,segment,x_m,max_kpa,avg_kpa)\n"
    "  DIR/pressure_<pad>.csv   each pad's pressure refined on the 0.25 query grid [kPa]\n"
    "and lists the files written on stdout.\n"
    "\n"
    "  --method M     interpolation: nearest, linear or cubic (monotone, default)\n"
    "  --robot FILE   robot config (default: the shipped tracked_rescue.yaml)\n";

int fail(const std::string& message) {
  std::cerr << "octotrav tactile: " << message << "\n";
  return 2;
}

bool isDirectory(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string gridCsv(const PadPressure& p) {
  std::ostringstream o;
  o << "# pad " << p.pad.name << ", " << p.refined.rows << " x " << p.refined.cols << " nodes at 1/"
    << p.refined.subdivisions << " contact-point spacing, pressure [kPa]\n"
    << std::fixed << std::setprecision(4);
  for (int i = 0; i < p.refined.rows; ++i) {
    for (int j = 0; j < p.refined.cols; ++j) o << (j ? "," : "") << p.refined.at(i, j);
    o << "\n";
  }
  return o.str();
}

int render(const std::vector<std::string>& args) {
  std::string frame_file, out_dir, robot_path;
  InterpolationMethod method = InterpolationMethod::kCubic;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& dst) {
      if (i + 1 >= args.size()) return false;
      dst = args[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--out") {
      if (!value(out_dir)) return fail("--out needs a directory");
    } else if (a == "--robot") {
      if (!value(robot_path)) return fail("--robot needs a file");
    } else if (a == "--method") {
      std::string m;
      if (!value(m)) return fail("--method needs nearest, linear or cubic");
      auto parsed = parseInterpolationMethod(m);
      if (!parsed) return fail(parsed.status().message());
      method = *parsed;
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + a + "' (see --help)");
    } else if (frame_file.empty()) {
      frame_file = a;
    } else {
      return fail("unexpected argument '" + a + "' (one FRAME_FILE only)");
    }
  }
  if (frame_file.empty()) return fail("render needs a FRAME_FILE (see --help)");
  if (out_dir.empty()) return fail("render needs --out DIR");
  if (!isDirectory(out_dir)) {
    if (::mkdir(out_dir.c_str(), 0777) != 0 && !isDirectory(out_dir))
      return fail("cannot create the output directory '" + out_dir + "'");
  }

  if (robot_path.empty()) robot_path = robot::defaultRobotConfigPath();
  auto params = robot::loadRobotConfig(robot_path);
  if (!params) return fail(params.status().message());
  auto registry = ModuleRegistry::fromParams(*params);
  if (!registry) return fail(registry.status().message());
  auto calibration = PadCalibration::loadCsv(params->calibration_path);
  if (!calibration) return fail(calibration.status().message());
  std::optional<ContactKinematics> kinematics;
  if (auto model = robot::RobotModel::fromUrdfFile(params->urdf_path); model) {
    auto k = ContactKinematics::create(model.value(), *registry);
    if (k) kinematics = std::move(k.value());
  }
  if (!kinematics) std::cerr << "octotrav tactile: no usable URDF; drawing the nominal layout\n";

  auto frames = TactileRecords::readTactile(frame_file);
  if (!frames) return fail(frames.status().message());
  const FrameValidator validator(registry.value());
  std::vector<std::pair<const PadInfo*, ModuleFrame>> valid;
  std::size_t refused = 0;
  for (const auto& f : *frames) {
    const auto checks = validator.check(f);
    for (std::size_t i = 0; i < checks.size(); ++i) {
      if (!checks[i].pad) {
        std::cerr << "octotrav tactile: refused: " << checks[i].status.message() << "\n";
        ++refused;
        continue;
      }
      valid.emplace_back(validator.registry().find(f.modules[i].module_id), f.modules[i]);
    }
  }
  if (valid.empty())
    return fail("'" + frame_file + "' holds no usable module frame (" + std::to_string(refused) +
                " refused)");

  const RobotPressure robot = RobotPressure::build(valid, *calibration, method, std::nullopt,
                                                   kinematics ? &*kinematics : nullptr);
  const ProfileSection profile = ProfileSection::compute(robot);
  std::vector<std::string> written;
  const std::string dir = out_dir.back() == '/' ? out_dir : out_dir + "/";
  if (auto s = PressureRenderer::writeRobotPng(robot, dir + "pressure.png", {}); !s)
    return fail(s.message());
  written.push_back(dir + "pressure.png");
  if (auto s = PressureRenderer::writeProfilePng(profile, dir + "profile.png"); !s)
    return fail(s.message());
  written.push_back(dir + "profile.png");
  if (auto s = writeFileAtomic(dir + "profile.csv", profile.toCsv()); !s) return fail(s.message());
  written.push_back(dir + "profile.csv");
  for (const auto& p : robot.pads) {
    const std::string path = dir + "pressure_" + p.pad.name + ".csv";
    if (auto s = writeFileAtomic(path, gridCsv(p)); !s) return fail(s.message());
    written.push_back(path);
  }
  for (const auto& w : written) std::cout << w << "\n";
  return 0;
}

}  // namespace

int tactileCommandMain(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  if (args.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return 0;
  }
  if (args[0] != "render") return fail("unknown subcommand '" + args[0] + "' (expected render)");
  args.erase(args.begin());
  return render(args);
}

}  // namespace octotrav::tactile
