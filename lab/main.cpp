// lightlab: one program. With a subcommand it works headless (render, shade, check, presets, bench);
// without one it opens the lab (README.md, "The `lightlab` command"). Every command keeps one exit-code
// contract (commands/usage.hpp): 0 success, 1 bad input, 2 wrong usage; `--help` on stdout, exit 0.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/lab_app.hpp"
#include "commands/command_line.hpp"
#include "commands/commands.hpp"
#include "commands/usage.hpp"
#include "lightlab/errors.hpp"

#ifdef LIGHTLAB_HAVE_BENCH
#include "lightlab/bench/bench_command.hpp"
#endif
#ifdef LIGHTLAB_HAVE_FAST
#include "lightlab/fast/register_fast_shader.hpp"  // `--impl fast` and the lab's 3D view
#endif
#ifdef LIGHTLAB_HAVE_STUDENT
#include "lightlab_student/student_mode.hpp"  // `--impl student` and the lab's student mode
#endif

namespace {

using Command = int (*)(const std::vector<std::string>&);

Command findCommand(const std::string& name) {
    using namespace lightlab::cli;
    if (name == "render") return renderCommand;
    if (name == "shade") return shadeCommand;
    if (name == "check") return checkCommand;
    if (name == "presets") return presetsCommand;
    return nullptr;
}

int runBench(const std::vector<std::string>& args) {
#ifdef LIGHTLAB_HAVE_BENCH
    return lightlab::bench::benchCommand(args);  // its own --help and usage errors
#else
    (void)args;
    std::cerr << "error: this lightlab was built without the benchmark (bench/)\n";
    return lightlab::cli::kExitUsage;
#endif
}

}  // namespace

int main(int argc, char** argv) {
    using namespace lightlab;
#ifdef LIGHTLAB_HAVE_FAST
    fast::registerFastShader();
#endif
#ifdef LIGHTLAB_HAVE_STUDENT
    student::registerStudentShader();
#endif
    const std::vector<std::string> args(argv + 1, argv + argc);
    const std::string command = args.empty() ? "" : args[0];
    const bool isSubcommand = !command.empty() && command[0] != '-';
    const std::vector<std::string> rest = isSubcommand ? std::vector<std::string>(args.begin() + 1, args.end()) : args;
    const Command run = findCommand(command);
    try {
        if (command == "bench") return runBench(rest);
        if (command == "help" || (!run && !isSubcommand && cli::asksForHelp(args))) {
            cli::printUsage(std::cout);
            return cli::kExitOk;
        }
        if (command == "--version" || command == "version") {
            cli::printVersion(std::cout);
            return cli::kExitOk;
        }
        if (isSubcommand && !run) {
            std::cerr << "error: unknown command '" << command << "'\n\n";
            cli::printUsage(std::cerr);
            return cli::kExitUsage;
        }
        if (run && cli::asksForHelp(rest)) {
            cli::printCommandUsage(std::cout, command);
            return cli::kExitOk;
        }
        return run ? run(rest) : lab::runLab(args);
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        if (!cli::isUsageError(e)) return cli::kExitBadInput;
        std::cerr << "\n";
        cli::printCommandUsage(std::cerr, run ? command : "");
        return cli::kExitUsage;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return cli::kExitBadInput;
    }
}
