// `lightlab check SPECTRUM`: the real program on illuminant names, files and bad input.
#include <sys/wait.h>
#include <array>
#include <cstdio>

#include "spectral_test_helpers.hpp"

#ifdef LIGHTLAB_EXECUTABLE
namespace {

struct Run {
    int status = -1;
    std::string output;  // stdout and stderr together
};

/// Runs `lightlab ARGUMENTS`, with the environment assignments `env` (such as "NAME=value ") before it.
Run run(const std::string& arguments, const std::string& env = "") {
    Run r;
    INFO("the program " << LIGHTLAB_EXECUTABLE << " (built by the same build as this test)");
    REQUIRE(std::filesystem::exists(LIGHTLAB_EXECUTABLE));
    const std::string command = env + "\"" + LIGHTLAB_EXECUTABLE + "\" " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), int(buffer.size()), pipe)) r.output += buffer.data();
    const int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace

TEST_CASE("lightlab check F2 prints x y CCT Ra and R1-R14", "[cli][spectral]") {
    const Run r = run("check F2");
    INFO(r.output);
    CHECK(r.status == 0);
    CHECK(r.output.find("F2: ok:") == 0);
    // CIE 15:2004: F2 x 0.37208, y 0.37529 (5 nm), CCT about 4230 K, Ra 64.
    CHECK(r.output.find("x 0.372") != std::string::npos);
    CHECK(r.output.find("y 0.375") != std::string::npos);
    CHECK(r.output.find("Ra 64.") != std::string::npos);
    for (int i = 1; i <= 14; ++i) {
        std::string name = "R";
        name += std::to_string(i);
        name += ' ';
        CHECK(r.output.find(name) != std::string::npos);
    }
}

TEST_CASE("lightlab check reads a .sp file and blackbody:T", "[cli][spectral]") {
    const Run f = run("check \"" + (lightlab::test::colord().dir() / "illuminant/CIE-F11.sp").string() + "\"");
    INFO(f.output);
    CHECK(f.status == 0);
    CHECK(f.output.find("Ra 8") != std::string::npos);  // CIE 15:2004: F11 Ra 83
    const Run b = run("check blackbody:2856");
    INFO(b.output);
    CHECK(b.status == 0);
    CHECK(b.output.find("correlated colour temperature: 2856.0 K") != std::string::npos);
    CHECK(b.output.find("Ra 100.0") != std::string::npos);
}

TEST_CASE("lightlab check rejects a bad spectrum with exit 1 naming the file and line and field and value",
          "[cli][spectral]") {
    lightlab::test::ScratchDir dir("check");
    const auto path = dir / "bad.sp";
    lightlab::test::writeFile(
        path, "SPECT\nBEGIN_DATA_FORMAT\nSPEC_380 SPEC_580 SPEC_780\nEND_DATA_FORMAT\nBEGIN_DATA\n1 -3 1\nEND_DATA\n");
    const Run r = run("check \"" + path.string() + "\"");
    INFO(r.output);
    CHECK(r.status == 1);
    CHECK(r.output.find(path.string() + ": line 6, SPEC_580: spectral power -3 at 580 nm is negative") !=
          std::string::npos);
    const Run t = run("check blackbody:hot");
    CHECK(t.status == 1);
    CHECK(t.output.find("'hot' is not a temperature") != std::string::npos);
}

TEST_CASE("lightlab check says when the colord data are missing", "[cli][spectral]") {
    const Run r = run("check D65", "LIGHTLAB_COLORD_DIR=/nonexistent-colord ");
    INFO(r.output);
    CHECK(r.status == 1);
    CHECK(r.output.find("/nonexistent-colord: LIGHTLAB_COLORD_DIR: the colord data folder does not exist") !=
          std::string::npos);
}
#endif
