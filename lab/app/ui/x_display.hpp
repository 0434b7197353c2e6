#pragma once
/// \file x_display.hpp
/// Whether the lab's window can open at all: SFML aborts the process when it cannot connect to the
/// X server, so the lab asks first and leaves with a message instead (docs/lab.md#starting-it).
#include <optional>
#include <string>

namespace lightlab::lab::ui {

/// nullopt when a connection to the X display named by $DISPLAY opens (held open until the program
/// ends, so the server never sees its last client leave before the window opens); else the message
/// for stderr.
std::optional<std::string> xDisplayProblem();

}  // namespace lightlab::lab::ui
