#pragma once
#include <string>
#include <vector>

namespace lightlab::lab {

/// Open the lab window with the command line's options (--preset, --lang, --screenshot, --frames,
/// --script). Returns the exit code.
int runLab(const std::vector<std::string>& args);

}  // namespace lightlab::lab
