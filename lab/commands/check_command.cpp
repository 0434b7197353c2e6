// lightlab check SCENE.json|FILE.ies: validate; exit 0 when valid, else 1 with a clear message.
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "lightlab/scene_io.hpp"

namespace lightlab::cli {

int checkScene(const std::string& path) {
    const Scene scene = loadScene(path);
    std::cout << path << ": ok: " << scene.lights.size() << " light(s), " << scene.objects.size() << " object(s), "
              << scene.variants.size() << " variant(s), model " << toString(scene.model) << ", display "
              << toString(scene.display) << "\n";
    for (const auto& light : scene.lights) std::cout << "  " << describe(light) << "\n";
    return 0;
}

int checkCommand(const std::vector<std::string>& argv) {
    Arguments args(argv);
    const auto files = args.positionals("check");
    if (files.empty()) {
        std::cerr << "usage: lightlab check SCENE.json|FILE.ies ...\n";
        return 2;
    }
    int status = 0;
    for (const auto& file : files) {
        try {
            status = std::max(status, checkScene(file));
        } catch (const InputError& e) {
            std::cerr << "error: " << e.what() << "\n";
            status = 1;
        }
    }
    return status;
}

}  // namespace lightlab::cli
