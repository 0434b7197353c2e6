// lightlab check SCENE.json|FILE.ies: validate; exit 0 when valid, else 1 with a clear message.
#include <cctype>
#include <iostream>

#include "check_spectrum.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "lightlab/photometry/ies_summary.hpp"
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

/// An IES LM-63 file: its facts and the integrated luminous flux next to the declared lamp lumens.
int checkIes(const std::string& path) {
    const IesFile ies = loadIes(path);
    std::cout << path << ": ok: " << iesHeadline(ies) << "\n";
    for (const auto& line : iesFacts(ies)) std::cout << "  " << line << "\n";
    return 0;
}

bool hasIesExtension(const std::string& path) {
    if (path.size() < 4) return false;
    std::string ext = path.substr(path.size() - 4);
    for (char& c : ext) c = char(std::tolower((unsigned char)c));
    return ext == ".ies";
}

int checkCommand(const std::vector<std::string>& argv) {
    Arguments args(argv);
    const auto files = args.positionals("check");
    if (files.empty()) usageError("SCENE", "check needs at least one file");
    int status = 0;
    for (const auto& file : files) {
        try {
            status = std::max(status, isSpectrumArgument(file) ? checkSpectrum(file)
                                      : hasIesExtension(file)  ? checkIes(file)
                                                               : checkScene(file));
        } catch (const InputError& e) {
            std::cerr << "error: " << e.what() << "\n";
            status = 1;
        }
    }
    return status;
}

}  // namespace lightlab::cli
