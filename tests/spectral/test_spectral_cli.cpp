// `lightlab shade` and `lightlab render` on a scene with spectra (docs/spectral.md#scenes).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "spectral_test_helpers.hpp"

#ifdef LIGHTLAB_EXECUTABLE
namespace {

std::string run(const std::string& arguments, int& status) {
    REQUIRE(std::filesystem::exists(LIGHTLAB_EXECUTABLE));
    const std::string command = std::string("\"") + LIGHTLAB_EXECUTABLE + "\" " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::string output;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), int(buffer.size()), pipe)) output += buffer.data();
    const int s = pclose(pipe);
    status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
    return output;
}

}  // namespace

TEST_CASE("lightlab shade reports the spectral result: E head-on on grey 0.5 has Y = 0.5", "[cli]") {
    lightlab::test::ScratchDir dir("cli");
    lightlab::test::writeFile(dir / "e.json", R"({"model": "lambert", "camera": {"position": [0, 0, 8]},
      "lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": "E"}],
      "objects": [{"shape": "sphere", "material": {"diffuse": [0.5, 0.5, 0.5], "specular": [0, 0, 0]}}]})");
    int status = -1;
    const std::string out = run("shade \"" + (dir / "e.json").string() + "\" --at 0,0,1 --normal 0,0,1", status);
    INFO(out);
    REQUIRE(status == 0);
    const nlohmann::json j = nlohmann::json::parse(out);
    REQUIRE(j.contains("spectral"));
    const auto& s = j["spectral"];
    CHECK(s["band_nm"] == 1);
    CHECK(s["lights"][0]["diffuse_weight"].get<double>() == Approx(1.0).epsilon(1e-12));
    CHECK(s["xyz"][1].get<double>() == Approx(0.5).epsilon(1e-12));
    // E's white point through IEC 61966-2-1's matrix: 0.5 (1.2048, 0.9484, 0.9087), clamped to 1 for display.
    CHECK(s["total"][0].get<double>() == Approx(0.6024).margin(2e-3));
    CHECK(s["total"][1].get<double>() == Approx(0.4742).margin(2e-3));
    CHECK(s["total"][2].get<double>() == Approx(0.4544).margin(2e-3));
    const int red = s["display_8bit"][0].get<int>();  // round(255 · (0.6024 ± 0.002)): 153 or 154
    CHECK((red == 153 || red == 154));
}

TEST_CASE("lightlab render of a scene with a bad spectrum names file, field and value", "[cli]") {
    lightlab::test::ScratchDir dir("cli-bad");
    lightlab::test::writeFile(dir / "bad.json", R"({"lights": [{"type": "directional", "direction": [0, 0, 1],
      "spectrum": "F13"}], "objects": [{"shape": "sphere"}]})");
    int status = -1;
    const std::string out =
        run("render \"" + (dir / "bad.json").string() + "\" -o \"" + (dir / "x.png").string() + "\"", status);
    CHECK(status != 0);
    CHECK(out.find("bad.json") != std::string::npos);
    CHECK(out.find("lights[0].spectrum") != std::string::npos);
    CHECK(out.find("\"F13\"") != std::string::npos);
}
#endif
