// `lightlab check FILE.ies` (docs/design.md#command-line): exit 0 with the integrated flux next to the declared
// lamp lumens for a good file, exit 1 with a clear message for a bad one.
#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>

#include "photometry_test_helpers.hpp"

#ifdef LIGHTLAB_EXECUTABLE
namespace {

struct Run {
    int status = -1;
    std::string output;  // stdout and stderr together
};

Run run(const std::string& arguments) {
    Run r;
    INFO("the program " << LIGHTLAB_EXECUTABLE << " (built by the same build as this test)");
    REQUIRE(std::filesystem::exists(LIGHTLAB_EXECUTABLE));
    const std::string command = std::string("\"") + LIGHTLAB_EXECUTABLE + "\" " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), int(buffer.size()), pipe)) r.output += buffer.data();
    const int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace

TEST_CASE("lightlab check prints the integrated flux and the declared lamp lumens of each real file", "[cli][ies]") {
    for (const auto& entry : std::filesystem::directory_iterator(lightlab::test::iesDir())) {
        if (entry.path().extension() != ".ies" ||
            entry.path().filename().string().find("format_error") != std::string::npos)
            continue;
        INFO(entry.path().filename().string());
        const Run r = run("check \"" + entry.path().string() + "\"");
        INFO(r.output);
        CHECK(r.status == 0);
        CHECK(r.output.find(": ok: IES LM-63-") != std::string::npos);
        CHECK(r.output.find("lm integrated") != std::string::npos);
        CHECK(r.output.find("lamps:") != std::string::npos);
    }
    const Run road = run("check \"" + lightlab::test::iesPath("ael_asa_roadway_ASA_15M_R2.ies") + "\"");
    CHECK(road.output.find("luminous flux:    9560.8 lm integrated (bilinear table, exact), 73.5 % of the 13000 lamp "
                           "lumens declared") != std::string::npos);
    const Run rim = run("check \"" + lightlab::test::iesPath("mdl_rimlight_example_modules.ies") + "\"");
    CHECK(rim.output.find("absolute photometry") != std::string::npos);
}

TEST_CASE("lightlab check rejects the malformed file with exit 1, naming it and the line", "[cli][ies]") {
    const std::string path = lightlab::test::iesPath("mdl_typeB_test_file_format_error.ies");
    const Run r = run("check \"" + path + "\"");
    INFO(r.output);
    CHECK(r.status == 1);
    CHECK(r.output.find("error: " + path + ": line 3: 'file' is not a number; expected the number of lamps") !=
          std::string::npos);
    // A good and a bad file together: every file is checked, the status is the worst one.
    const Run both = run("check \"" + lightlab::test::iesPath("hew_bollard.ies") + "\" \"" + path + "\"");
    CHECK(both.status == 1);
    CHECK(both.output.find("hew_bollard.ies: ok") != std::string::npos);
}
#endif
