// lightlab: one program. With a subcommand it works headless (render, shade, check, presets, bench);
// without one it opens the lab (DESIGN section 4).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/lab_app.hpp"
#include "commands/commands.hpp"
#include "lightlab/errors.hpp"

#ifdef LIGHTLAB_HAVE_BENCH
#include "lightlab/bench/bench_command.hpp"
#endif
#ifdef LIGHTLAB_HAVE_FAST
#include "lightlab/fast/register_fast_shader.hpp"  // `--impl fast` and the lab's 3D view (issue 5)
#endif
#ifdef LIGHTLAB_HAVE_STUDENT
#include "lightlab_student/student_mode.hpp"  // `--impl student` and the lab's student mode (issue 4)
#endif

namespace lightlab::cli {

void printUsage() {
    std::cout <<
        "LightLab: the local lighting models of the lecture (Phong, Blinn-Phong), explorable.\n"
        "\n"
        "usage:\n"
        "  lightlab [--preset NAME] [--lang en|de] [--screenshot FILE.png --frames N] [--script FILE] [--student]\n"
        "                                       open the lab (a window)\n"
        "  lightlab render SCENE.json -o OUT.png [--size WxH] [--term ambient|diffuse|specular|total]\n"
        "                  [--impl explained|fast|student] [--variant NAME]\n"
        "  lightlab shade SCENE.json --pixel X,Y [--size WxH]\n"
        "  lightlab shade SCENE.json --at X,Y,Z --normal X,Y,Z [--object NAME]\n"
        "  lightlab check SCENE.json|FILE.ies ...\n"
        "  lightlab presets [--lang en|de]\n"
        "  lightlab bench [--quick] [--csv FILE] [--plot FILE.png]\n"
        "\n"
        "SCENE may be a file or the name of a preset (see `lightlab presets`).\n";
}

}  // namespace lightlab::cli

int main(int argc, char** argv) {
    using namespace lightlab;
#ifdef LIGHTLAB_HAVE_FAST
    fast::registerFastShader();
#endif
#ifdef LIGHTLAB_HAVE_STUDENT
    student::registerStudentShader();
#endif
    std::vector<std::string> args(argv + 1, argv + argc);
    const std::string command = args.empty() ? "" : args[0];
    std::vector<std::string> rest = args.empty() ? args : std::vector<std::string>(args.begin() + 1, args.end());
    try {
        if (command == "render") return cli::renderCommand(rest);
        if (command == "shade") return cli::shadeCommand(rest);
        if (command == "check") return cli::checkCommand(rest);
        if (command == "presets") return cli::presetsCommand(rest);
        if (command == "bench") {
#ifdef LIGHTLAB_HAVE_BENCH
            return bench::benchCommand(rest);
#else
            std::cerr << "error: this lightlab was built without the benchmark (bench/)\n";
            return 2;
#endif
        }
        if (command == "help" || command == "--help" || command == "-h") {
            cli::printUsage();
            return 0;
        }
        if (!command.empty() && command[0] != '-') {
            std::cerr << "error: unknown command '" << command << "'\n\n";
            cli::printUsage();
            return 2;
        }
        return lab::runLab(args);
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
