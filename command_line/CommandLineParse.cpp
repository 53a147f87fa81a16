#include "command_line/CommandLineParse.h"

#include "command_line/HelpFormatter.h"
#include "command_line/ProjectVersion.h"
#include "command_line/UsageError.h"

namespace octotrav::command_line {

namespace {

/// "octotrav build": the program and the deepest subcommand the parse went into.
std::string selectedName(const CLI::App& app) {
  std::string name = app.get_name();
  const CLI::App* at = &app;
  for (;;) {
    const std::vector<CLI::App*> chosen = at->get_subcommands();
    if (chosen.empty()) return name;
    at = chosen.front();
    name += " " + at->get_name();
  }
}

}  // namespace

void prepareApp(CLI::App& app) {
  app.formatter(std::make_shared<HelpFormatter>());
  app.set_version_flag("--version", projectVersion(), "print the version and exit");
  app.set_help_flag("-h,--help", "print this help and exit");
  // Repeated options: the last one wins, as the options were parsed before.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

ParseOutcome parseArgs(CLI::App& app, const std::vector<std::string>& args) {
  ParseOutcome out;
  // CLI11 takes a vector in reverse order.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out = {ParseOutcome::kHelp, app.help(), selectedName(app)};
  } catch (const CLI::CallForAllHelp&) {
    out = {ParseOutcome::kHelp, app.help("", CLI::AppFormatMode::All), selectedName(app)};
  } catch (const CLI::CallForVersion&) {
    out = {ParseOutcome::kVersion, std::string(projectVersion()) + "\n", app.get_name()};
  } catch (const CLI::ParseError& e) {
    out = {ParseOutcome::kBadUsage, describeUsageError(e, app), selectedName(app)};
  }
  return out;
}

}  // namespace octotrav::command_line
