#pragma once
/// \file lab_options.hpp
/// The lab's command line (docs/design.md#command-line):
///   lightlab [--preset NAME | --scene FILE] [--lang en|de] [--screenshot FILE.png --frames N]
///            [--script FILE] [--window WxH] [--presentation] [--student]
#include <string>
#include <vector>

#include "app/i18n/i18n.hpp"

namespace lightlab::lab {

struct LabOptions {
    std::string preset;                     ///< --preset NAME
    std::string sceneFile;                  ///< --scene FILE
    Lang lang = Lang::En;                   ///< --lang en|de
    std::string screenshot;                 ///< --screenshot FILE.png: save the window after the last frame, then exit
    int frames = -1;                        ///< --frames N: run N frames (then screenshot, if asked) and exit
    std::string script;                     ///< --script FILE
    int windowWidth = 0, windowHeight = 0;  ///< --window WxH (default: 1600x900, or the screen if smaller)
    bool presentation = false;              ///< --presentation
    bool student = false;  ///< --student: student mode (the student's exercise functions, docs/exercises.md)
};

/// Throws InputError("command line", "--option", problem) for a bad or unknown option.
LabOptions parseLabOptions(const std::vector<std::string>& args);

}  // namespace lightlab::lab
