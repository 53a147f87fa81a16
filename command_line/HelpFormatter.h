#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>

namespace octotrav::command_line {

/// The help of every program of the project: the usage line first, then the description, the
/// options and the footer; descriptions wrapped to fit 100 columns.
class HelpFormatter : public CLI::Formatter {
 public:
  static constexpr std::size_t kWidth = 100;
  static constexpr std::size_t kOptionColumn = 28;

  HelpFormatter();
  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override;
  std::string make_description(const CLI::App* app) const override;
  std::string make_option_desc(const CLI::Option* opt) const override;
  /// A command in --help-all: a "Command NAME:" heading (a subsection of the help2man page),
  /// its arguments and options (without the help flags), its description and footer.
  std::string make_expanded(const CLI::App* sub) const override;
};

/// `text` with its lines broken at spaces so that none is longer than `width` (a longer word
/// keeps its own line); the line breaks it has stay.
std::string wrapText(const std::string& text, std::size_t width);

}  // namespace octotrav::command_line
