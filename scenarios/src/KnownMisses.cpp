#include "scenarios/KnownMisses.h"

#include <fstream>
#include <sstream>

namespace octotrav::scenarios {

Result<KnownMisses> KnownMisses::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::notFound("known misses: cannot open '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

Result<KnownMisses> KnownMisses::parse(const std::string& text, const std::string& where) {
  KnownMisses out;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string scene, check, extra;
    if (!(words >> scene)) continue;
    if (!(words >> check) || (words >> extra)) {
      return Status::badFile(where + ":" + std::to_string(number) +
                             ": a line is 'SCENE CHECK' (e.g. 'world_3 f1:deck')");
    }
    out.entries_.insert({scene, check});
  }
  return out;
}

std::set<std::string> KnownMisses::checksOf(const std::string& scene) const {
  std::set<std::string> out;
  for (const auto& [s, c] : entries_) {
    if (s == scene) out.insert(c);
  }
  return out;
}

}  // namespace octotrav::scenarios
