// lab::runLab of a lightlab built with -DLIGHTLAB_BUILD_LAB=OFF: no window, no UI library linked.
// The headless commands are unchanged; asking for the lab is a usage error (exit code 2, README
// "The `lightlab` command").
#include <iostream>

#include "app/lab_app.hpp"

namespace lightlab::lab {

int runLab(const std::vector<std::string>&) {
    std::cerr << "error: this lightlab was built without the interactive lab (LIGHTLAB_BUILD_LAB=OFF); "
                 "the commands render, shade, check, presets and bench work\n";
    return 2;
}

}  // namespace lightlab::lab
