#include "BuildProgress.h"

#include <cstdio>

namespace octotrav::cli {

void BuildProgress::inserting(std::size_t done, std::size_t skipped, const std::string& where,
                              std::size_t points) {
  done_ = done;
  std::string text = "inserting: " + where + ", " + std::to_string(points) + " points";
  if (skipped > 0) text += " (" + std::to_string(skipped) + " skipped)";
  draw(text);
}

void BuildProgress::updatingTraversability() { draw("updating traversability"); }

void BuildProgress::saving(const std::string& path) { draw("saving " + path); }

void BuildProgress::end() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

void BuildProgress::draw(const std::string& text) {
  if (!draw_) return;
  // \r and "erase to the end of the line": the line is redrawn in place.
  std::fprintf(stderr, "\r\033[Kscan %zu/%zu %s", done_, total_, text.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace octotrav::cli
