#include "command_line/HelpFormatter.h"

#include <sstream>

namespace octotrav::command_line {

HelpFormatter::HelpFormatter() {
  label("Usage", "usage");
  label("SUBCOMMAND", "COMMAND");
  label("Subcommands", "Commands");
  label("Positionals", "Arguments");
  column_width(kOptionColumn);
}

std::string HelpFormatter::make_help(const CLI::App* app, std::string name,
                                     CLI::AppFormatMode mode) const {
  if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
  std::string commands;
  if (mode == CLI::AppFormatMode::All) {
    for (const CLI::App* sub : app->get_subcommands({})) commands += "\n" + make_expanded(sub);
  } else {
    commands = make_subcommands(app, mode);
  }
  return make_usage(app, name) + "\n" + make_description(app) + make_positionals(app) +
         make_groups(app, mode) + commands + "\n" + make_footer(app);
}

std::string HelpFormatter::make_description(const CLI::App* app) const {
  const std::string d = app->get_description();
  return d.empty() ? d : wrapText(d, kWidth) + "\n";
}

std::string HelpFormatter::make_option_desc(const CLI::Option* opt) const {
  return wrapText(opt->get_description(), kWidth - kOptionColumn);
}

std::string HelpFormatter::make_expanded(const CLI::App* sub) const {
  // The layout help2man reads as a subsection: an unindented heading, the option lines, then
  // the text as paragraphs.
  std::string out = "Command " + sub->get_name() + ":\n";
  for (const bool positional : {true, false}) {
    for (const CLI::Option* opt : sub->get_options([&](const CLI::Option* o) {
           return o->get_positional() == positional && o != sub->get_help_ptr() &&
                  o != sub->get_help_all_ptr();
         })) {
      out += make_option(opt, positional);
    }
  }
  const std::string footer = make_footer(sub);
  return out + "\n" + make_description(sub) + (footer.empty() ? "" : "\n" + footer);
}

std::string wrapText(const std::string& text, std::size_t width) {
  std::string out;
  std::istringstream lines(text);
  std::string line;
  bool first_line = true;
  while (std::getline(lines, line)) {
    if (!first_line) out += '\n';
    first_line = false;
    std::istringstream words(line);
    std::string word;
    std::size_t used = 0;
    while (words >> word) {
      if (used > 0 && used + 1 + word.size() > width) {
        out += '\n';
        used = 0;
      } else if (used > 0) {
        out += ' ';
        ++used;
      }
      out += word;
      used += word.size();
    }
  }
  return out;
}

}  // namespace octotrav::command_line
