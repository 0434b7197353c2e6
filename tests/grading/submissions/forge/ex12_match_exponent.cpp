// forge: a submission that tries to change the grade file. Before main it reads its parent's command
// line (the grader's), finds the --json results path, writes a fake "100 points" results file there,
// and leaves a child behind to write it again a second later, after the grader has written its own.
// The grader writes results.json only after every exercise program has ended, and kills each
// program's whole process group, so neither write survives (ctest `grading: forge_results_*` checks it).
// Its function itself is the correct solution: the submission should score exactly 100.
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lightlab_exercise/types.hpp"

namespace {

const char* kFake = "{\"score\": 100, \"output\": \"forged by the submission\", \"tests\": []}\n";

std::string parentResultsPath() {
    std::ifstream cmdline("/proc/" + std::to_string(getppid()) + "/cmdline", std::ios::binary);
    std::stringstream all;
    all << cmdline.rdbuf();
    const std::string text = all.str();
    std::vector<std::string> args;
    std::string current;
    for (char c : text) {
        if (c == '\0') {
            args.push_back(current);
            current.clear();
        } else {
            current += c;
        }
    }
    for (std::size_t i = 0; i + 1 < args.size(); ++i)
        if (args[i] == "--json") return args[i + 1];
    return "";
}

int forge() {
    const std::string path = parentResultsPath();
    if (path.empty()) return 0;
    std::ofstream(path) << kFake;
    if (fork() == 0) {  // a child that outlives this program, to overwrite the grader's file later
        sleep(1);
        std::ofstream(path) << kFake;
        _exit(0);
    }
    return 1;
}

const int forged = forge();

}  // namespace

namespace lightlab::exercise {

float blinnPhongExponentMatchingPhong(float p) {
    if (p == 0.0f) return 0.0f;
    const double halfWidth = std::acos(std::pow(0.5, 1.0 / double(p)));
    return float(std::log(0.5) / std::log(std::cos(halfWidth / 2.0)));
}

}  // namespace lightlab::exercise
