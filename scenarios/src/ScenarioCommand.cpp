#include "scenarios/ScenarioCommand.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "octree_trav/robot/RobotConfig.h"
#include "octree_trav/util/AtomicFile.h"
#include "scenarios/ScenarioReport.h"
#include "scenarios/ScenarioRunner.h"
#include "scenarios/SceneFiles.h"
#include "scenarios/SceneLoader.h"
#include "scenarios/WorldGenerator.h"

namespace octotrav::scenarios {

namespace {

constexpr const char* kUsage =
    "usage: octotrav scenario run FILE.yaml [--report DIR] [--robot CONFIG] [--max-scans N]\n"
    "                             [--smoke] [--quiet] [--json]\n"
    "       octotrav scenario run --all [--report DIR] [--robot CONFIG] [--smoke] [--quiet]\n"
    "                             [--json]\n"
    "       octotrav scenario generate --seed N --out DIR\n"
    "       octotrav scenario list\n"
    "\n"
    "Runs simulated scenarios: a VLP-16 is driven along each scene's path, its scans are\n"
    "inserted into a fresh map, and the map is scored against ground truth computed from the\n"
    "scene's exact geometry. Prints a table of the scores on stdout.\n"
    "\n"
    "  FILE.yaml        a scene file, or the name of a shipped scene (see 'list')\n"
    "  --all            every shipped scene\n"
    "  --report DIR     write the .ot map, PNGs (map, truth, errors) and a JSON of the scores\n"
    "  --robot CONFIG   robot YAML (default: the shipped tracked_rescue.yaml)\n"
    "  --max-scans N    stop after N scans (scores the part of the path driven)\n"
    "  --smoke          each scene's short test run (its test_scans), as ctest runs it\n"
    "  --quiet          no progress line\n"
    "  --json           the scores as JSON (a list, one object per scene) instead of the table\n"
    "\n"
    "generate writes the scene files of the world drawn from seed N (0-4294967295) into DIR\n"
    "(made if missing): world_N.yaml at the robot config's resolution and range, and\n"
    "world_N_res010.yaml at 0.1 m; run each with 'octotrav scenario run DIR/FILE.yaml'. The\n"
    "same seed writes the same files. Prints the files written.\n"
    "\n"
    "Exit status: 0 all expectations met, 1 one was missed, 2 bad usage or bad input.\n";

int usageError(const std::string& msg) {
  std::cerr << "octotrav scenario: " << msg << " (see 'octotrav scenario --help')\n";
  return 2;
}

bool parseCount(const std::string& s, int& out) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  out = std::atoi(s.c_str());
  return out > 0;
}

int runCommand(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  bool all = false, smoke = false, quiet = false, json = false;
  std::string report, robot_file;
  int max_scans = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--all") {
      all = true;
    } else if (a == "--smoke") {
      smoke = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--report") {
      if (!value(report)) return usageError("--report needs a folder");
    } else if (a == "--robot") {
      if (!value(robot_file)) return usageError("--robot needs a file");
    } else if (a == "--max-scans") {
      std::string v;
      if (!value(v) || !parseCount(v, max_scans)) {
        return usageError("--max-scans needs a positive whole number");
      }
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'");
    } else {
      files.push_back(a);
    }
  }
  if (all && !files.empty()) return usageError("give scene files or --all, not both");
  if (!all && files.empty()) return usageError("no scene given (FILE.yaml or --all)");
  if (all) {
    files = listSceneFiles();
    if (files.empty()) {
      std::cerr << "octotrav scenario: no scene files in '" << sceneDirectory() << "'\n";
      return 2;
    }
  }

  if (robot_file.empty()) robot_file = robot::defaultRobotConfigPath();
  auto robot = robot::loadRobotConfig(robot_file);
  if (!robot) {
    std::cerr << "octotrav scenario: " << robot.status().message() << "\n";
    return 2;
  }

  // Load every scene first: a bad file fails the command before minutes of simulation.
  std::vector<Scene> scenes;
  for (const std::string& f : files) {
    const std::string path = resolveSceneFile(f);
    if (path.empty()) {
      std::cerr << "octotrav scenario: no scene file '" << f << "' (not a file, nor a scene in '"
                << sceneDirectory() << "')\n";
      return 2;
    }
    auto scene = loadScene(path);
    if (!scene) {
      std::cerr << "octotrav scenario: " << scene.status().message() << "\n";
      return 2;
    }
    scenes.push_back(std::move(*scene));
  }

  std::vector<ScenarioResult> results;
  std::vector<std::string> json_scores;
  RunOptions opt;
  opt.progress = !quiet && isatty(STDERR_FILENO);
  for (const Scene& scene : scenes) {
    opt.max_scans = max_scans > 0 ? max_scans : (smoke ? scene.test_scans : 0);
    auto r = runScenario(scene, *robot, opt);
    if (!r) {
      std::cerr << "octotrav scenario: " << r.status().message() << "\n";
      return 2;
    }
    if (!report.empty()) {
      if (Status st = writeReport(report, scene, *r); !st) {
        std::cerr << "octotrav scenario: " << st.message() << "\n";
        return 2;
      }
    }
    if (json) json_scores.push_back(scoresJson(scene, *r));
    // Keep the scores, drop the map and truth: a suite run holds one map at a time.
    r->map.reset();
    r->truth.reset();
    results.push_back(std::move(*r));
  }
  std::vector<const ScenarioResult*> rows;
  bool passed = true;
  for (const auto& r : results) {
    rows.push_back(&r);
    passed = passed && r.passed();
  }
  if (json) {
    std::cout << "[\n";
    for (std::size_t i = 0; i < json_scores.size(); ++i) {
      std::cout << json_scores[i] << (i + 1 < json_scores.size() ? ",\n" : "");
    }
    std::cout << "]\n";
  } else {
    std::cout << formatScoreTable(rows);
  }
  return passed ? 0 : 1;
}

// A seed: decimal digits only, within 32 bits.
bool parseSeed(const std::string& s, uint32_t& out) {
  if (s.empty() || s.size() > 10) return false;
  uint64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<uint64_t>(c - '0');
  }
  if (v > 0xffffffffull) return false;
  out = static_cast<uint32_t>(v);
  return true;
}

int generateCommand(const std::vector<std::string>& args) {
  std::string seed_text, out;
  bool have_seed = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--seed") {
      if (i + 1 >= args.size()) return usageError("--seed needs a number");
      seed_text = args[++i];
      have_seed = true;
    } else if (a == "--out") {
      if (i + 1 >= args.size()) return usageError("--out needs a folder");
      out = args[++i];
    } else {
      return usageError("generate: unexpected argument '" + a + "'");
    }
  }
  uint32_t seed = 0;
  if (!have_seed) return usageError("generate: --seed N is missing");
  if (!parseSeed(seed_text, seed)) {
    return usageError("generate: bad seed '" + seed_text +
                      "': a whole number from 0 to 4294967295");
  }
  if (out.empty()) return usageError("generate: --out DIR is missing");
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    std::cerr << "octotrav scenario: generate: cannot make the folder '" << out
              << "': " << (ec ? ec.message() : std::string("a file is in the way")) << "\n";
    return 2;
  }
  for (const GeneratedSceneFile& f : generateWorld(seed)) {
    // A world the loader refuses is a fault of the generator: never write it.
    if (auto scene = parseScene(f.yaml, f.file_name); !scene) {
      std::cerr << "octotrav scenario: generate: seed " << seed
                << " drew a scene the loader refuses: " << scene.status().message() << "\n";
      return 2;
    }
    const std::string path = (fs::path(out) / f.file_name).string();
    const Status st = util::writeFileAtomically(path, "scene", [&](const std::string& tmp) {
      std::ofstream o(tmp, std::ios::binary);
      o << f.yaml;
      o.close();
      return o ? Status::ok() : Status::io("cannot write '" + tmp + "'");
    });
    if (!st) {
      std::cerr << "octotrav scenario: generate: " << st.message() << "\n";
      return 2;
    }
    std::cout << path << "\n";
  }
  return 0;
}

}  // namespace

int scenarioCommandMain(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  if (args.empty()) return usageError("missing subcommand (run, generate, list)");
  const std::string sub = args.front();
  args.erase(args.begin());
  if (sub == "--help" || sub == "-h" || sub == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (sub == "list") {
    for (const std::string& f : listSceneFiles()) {
      auto scene = loadScene(f);
      if (!scene) {
        std::cerr << "octotrav scenario: " << scene.status().message() << "\n";
        return 2;
      }
      std::printf("%-22s %-12s %s\n", scene->name.c_str(), toString(scene->kind),
                  scene->description.c_str());
    }
    return 0;
  }
  if (sub == "run") return runCommand(args);
  if (sub == "generate") return generateCommand(args);
  return usageError("unknown subcommand '" + sub + "'");
}

}  // namespace octotrav::scenarios
