// `lightlab render` and `lightlab shade` on a scene with `global` (docs/global.md#headless).
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

using Catch::Matchers::Contains;

namespace {

struct Run {
    int exitCode;
    std::string output;
};

Run runLightlab(const std::string& args, bool withStderr = true) {
    const std::string command = std::string(LIGHTLAB_BIN) + " " + args + (withStderr ? " 2>&1" : " 2>/dev/null");
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe);
    std::string out;
    std::array<char, 4096> buf{};
    while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("lightlab-global-cli-" + name)).string();
}

/// A ball over a floor, seen from straight above (orthographic, 4 units wide, 32 pixels), lit from
/// l = (1, 1, 0) / √2: the ball's shadow centre lies at x = −1.2 (h / l_y · l_x), pixel column
/// (−1.2 + 2) / 4 · 32 = 6.4, row 16.
std::string shadowScene() {
    const std::string path = tempPath("shadow.json");
    std::ofstream(path) << R"({
      "camera": {"position": [0, 8, 0], "target": [0, 0, 0], "up": [0, 0, -1], "projection": "orthographic",
                 "ortho_height": 4},
      "image": {"width": 32, "height": 32},
      "lights": [{"type": "directional", "direction": [1, 1, 0]}],
      "objects": [{"shape": "plane", "name": "floor"}, {"shape": "sphere", "center": [0, 1.2, 0], "radius": 0.5}],
      "global": {"bounces": 1, "passes": 3, "samples": 2}
    })";
    return path;
}

}  // namespace

TEST_CASE("cli: render of a scene with global writes its image; --passes overrides") {
    const std::string scene = shadowScene(), out = tempPath("out.png");
    std::filesystem::remove(out);
    const Run r = runLightlab("render " + scene + " -o " + out);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("3 passes x 2 paths"));
    CHECK(std::filesystem::file_size(out) > 100);
    const Run more = runLightlab("render " + scene + " -o " + out + " --passes 5 --size 16x16");
    INFO(more.output);
    REQUIRE(more.exitCode == 0);
    CHECK_THAT(more.output, Contains("16x16") && Contains("5 passes"));
}

TEST_CASE("cli: render's --passes and a global scene's terms are checked") {
    const std::string scene = shadowScene(), out = tempPath("bad.png");
    const Run zero = runLightlab("render " + scene + " -o " + out + " --passes 0");
    CHECK(zero.exitCode == 2);
    CHECK_THAT(zero.output, Contains("--passes") && Contains("'0'"));
    CHECK(runLightlab("render " + scene + " -o " + out + " --passes abc").exitCode == 2);
    const Run term = runLightlab("render " + scene + " -o " + out + " --term diffuse");
    CHECK(term.exitCode == 2);
    CHECK_THAT(term.output, Contains("--term"));
    CHECK(runLightlab("render " + scene + " -o " + out + " --impl fast").exitCode == 2);
    const Run local = runLightlab("render " LIGHTLAB_SOURCE_DIR "/bench/S1.json -o " + out + " --passes 4");
    CHECK(local.exitCode == 1);  // bad input: the scene has nothing to pass
    CHECK_THAT(local.output, Contains("S1.json") && Contains("global"));
}

TEST_CASE("cli: shade --pixel adds visibility and the indirect light with its standard error") {
    const std::string scene = shadowScene();
    const Run inShadow = runLightlab("shade " + scene + " --pixel 6,16", false);
    REQUIRE(inShadow.exitCode == 0);
    const auto j = nlohmann::json::parse(inShadow.output);
    REQUIRE(j.contains("global"));
    const auto& g = j["global"];
    CHECK(g["samples"] == 6);
    REQUIRE(g["visibility"].size() == 1);
    CHECK(g["visibility"][0] == 0.0);
    CHECK(g["direct_shadowed"] == nlohmann::json::array({0.0, 0.0, 0.0}));
    CHECK(j["total"][0].get<double>() > 0.1);  // the local model lights it all the same
    CHECK(g["indirect_std_error"].size() == 3);
    const Run lit = runLightlab("shade " + scene + " --pixel 28,4", false);
    REQUIRE(lit.exitCode == 0);
    CHECK(nlohmann::json::parse(lit.output)["global"]["visibility"][0] == 1.0);
    // A scene without `global` prints no such key.
    const Run plain = runLightlab("shade " LIGHTLAB_SOURCE_DIR "/bench/S1.json --pixel 512,512", false);
    REQUIRE(plain.exitCode == 0);
    CHECK_FALSE(nlohmann::json::parse(plain.output).contains("global"));
}
