#include "usage.hpp"

#include <ostream>

#ifndef LIGHTLAB_VERSION
#define LIGHTLAB_VERSION "unknown"
#endif

namespace lightlab::cli {

namespace {
constexpr const char* kLab =
    "  lightlab [--preset NAME | --scene FILE] [--lang en|de] [--window WxH] [--presentation] [--student]\n"
    "           [--screenshot FILE.png --frames N] [--script FILE]\n"
    "                                       open the lab (a window)\n";
constexpr const char* kRender =
    "  lightlab render SCENE -o OUT.png [--size WxH] [--term ambient|diffuse|specular|total]\n"
    "                  [--impl explained|fast|student] [--variant NAME] [--passes N]\n";
constexpr const char* kShade =
    "  lightlab shade SCENE --pixel X,Y [--size WxH] [--variant NAME]\n"
    "  lightlab shade SCENE --at X,Y,Z --normal X,Y,Z [--object NAME] [--variant NAME]\n";
constexpr const char* kCheck = "  lightlab check SCENE.json|FILE.ies ...\n";
constexpr const char* kPresets = "  lightlab presets [--lang en|de]\n";
constexpr const char* kBench =
    "  lightlab bench [--quick] [--csv FILE] [--plot FILE.png] (lightlab bench --help: every option)\n";
constexpr const char* kOthers =
    "  lightlab help | --help | -h          this text\n"
    "  lightlab --version                   the version\n";
constexpr const char* kFooter =
    "\n"
    "SCENE is a scene file or the name of a preset (see `lightlab presets`).\n"
    "Exit status: 0 success, 1 bad input (a scene, an IES file, a preset that does not exist),\n"
    "2 wrong usage (an unknown command or option, a missing or malformed value).\n";
}  // namespace

void printUsage(std::ostream& out) {
    out << "LightLab: the local lighting models of the lecture (Phong, Blinn-Phong), explorable.\n"
           "\n"
           "usage:\n"
        << kLab << kRender << kShade << kCheck << kPresets << kBench << kOthers << kFooter;
}

void printCommandUsage(std::ostream& out, const std::string& command) {
    const char* synopsis = command == "render"    ? kRender
                           : command == "shade"   ? kShade
                           : command == "check"   ? kCheck
                           : command == "presets" ? kPresets
                                                  : nullptr;
    if (!synopsis) return printUsage(out);
    out << "usage:\n" << synopsis << kFooter;
}

bool asksForHelp(const std::vector<std::string>& args) {
    for (const auto& a : args)
        if (a == "--help" || a == "-h") return true;
    return false;
}

void printVersion(std::ostream& out) { out << "lightlab " << LIGHTLAB_VERSION << "\n"; }

}  // namespace lightlab::cli
