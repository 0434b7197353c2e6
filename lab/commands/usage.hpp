#pragma once
// The usage text of `lightlab` and of each subcommand, and the exit-code contract every command keeps
// (README.md, "The `lightlab` command"): 0 success, 1 bad input, 2 wrong usage. `--help` prints the
// usage on stdout and exits 0; a usage error prints the message and the usage on stderr and exits 2.
#include <iosfwd>
#include <string>
#include <vector>

namespace lightlab::cli {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitUsage = 2;

/// Every command, one synopsis each.
void printUsage(std::ostream& out);
/// The synopsis of one subcommand ("render", "shade", "check", "presets"); the whole usage for
/// anything else (the lab's options included).
void printCommandUsage(std::ostream& out, const std::string& command);
/// Whether `--help` or `-h` is among the arguments.
bool asksForHelp(const std::vector<std::string>& args);
/// "lightlab 0.1.0" and the build type.
void printVersion(std::ostream& out);

}  // namespace lightlab::cli
