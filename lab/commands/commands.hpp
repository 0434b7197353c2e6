#pragma once
// The headless subcommands of `lightlab` (usage.hpp). Each returns the process exit code:
// 0 success, 1 bad input (with a message on stderr), 2 wrong usage.
#include <string>
#include <vector>

namespace lightlab::cli {

int renderCommand(const std::vector<std::string>& args);
int shadeCommand(const std::vector<std::string>& args);
int checkCommand(const std::vector<std::string>& args);
int presetsCommand(const std::vector<std::string>& args);

}  // namespace lightlab::cli
