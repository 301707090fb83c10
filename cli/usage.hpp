#pragma once
/// @file
/// Command lines of every jamcampaign binary: a usage error ends with status 2 (bad input, as
/// for a bad campaign or job file), not with CLI11's own codes (105–114).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace jam::cli {

/// Status of a command line that was not accepted.
inline constexpr int usage_error = 2;

/// Gives app its --version flag (version, the text that prints) and a footer that begins
/// "Exit status: " followed by statuses, what each exit status means.
inline void describe_program(CLI::App& app, const std::string& version,
                             const std::string& statuses) {
  app.set_version_flag("--version", version);
  app.footer("Exit status: " + statuses);
}

/// Parses argc/argv into app. Returns nothing when the program should go on; otherwise the
/// status to end with: 0 after printing --help, usage_error after printing what is wrong
/// (printed only when report is true, e.g. on rank 0 of an MPI run).
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv,
                                             bool report = true) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    const int status = report ? app.exit(e) : e.get_exit_code();
    return status == 0 ? 0 : usage_error;
  }
}

}  // namespace jam::cli
