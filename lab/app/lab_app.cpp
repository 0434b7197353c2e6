// Placeholder until the interactive lab lands (issue "The interactive lab"): it says so plainly.
#include "lab_app.hpp"

#include <iostream>

namespace lightlab::lab {

int runLab(const std::vector<std::string>&) {
    std::cerr << "The interactive lab is not built yet. Use `lightlab render PRESET -o out.png` "
                 "(see `lightlab presets`).\n";
    return 2;
}

}  // namespace lightlab::lab
