#include "app/ui/x_display.hpp"

#include <cstdlib>
#include <memory>

// Xlib's macros (None, Bool, Status) clash with the lab's names, so it is included here only.
#include <X11/Xlib.h>

namespace lightlab::lab::ui {

std::optional<std::string> xDisplayProblem() {
    const char* name = std::getenv("DISPLAY");
    // The connection stays open until the program ends. An X server such as Xvfb resets itself when
    // its last client disconnects, and a connection attempted during that reset fails: closing this
    // one here would let SFML's own connection, opened a moment later, fail and abort the process.
    static const std::unique_ptr<Display, int (*)(Display*)> held(XOpenDisplay(nullptr), XCloseDisplay);
    if (held) return std::nullopt;
    std::string message = "error: cannot open the X display ";
    if (name && *name)
        message.append("\"").append(name).append("\"");
    else
        message.append("(DISPLAY is not set)");
    message.append(
        ": the lab needs a graphical display (a desktop session, or xvfb-run lightlab ...); "
        "the headless commands (lightlab render, shade, check, presets) need none");
    return message;
}

}  // namespace lightlab::lab::ui
