// The `lightlab` command as scripts use it (docs/design.md): exit codes, messages, shade's JSON.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "independent_model.hpp"

using Catch::Matchers::Contains;

namespace {

struct Run {
    int exitCode;
    std::string output;
};

/// Run lightlab with arguments; stdout and stderr together.
Run runLightlab(const std::string& args) {
    const std::string command = std::string(LIGHTLAB_BIN) + " " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe);
    std::string out;
    std::array<char, 4096> buf{};
    while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string tempFile(const std::string& name, const std::string& content) {
    const auto path = std::filesystem::temp_directory_path() / ("lightlab-cli-test-" + name);
    std::ofstream(path) << content;
    return path.string();
}

const std::string kS1 = LIGHTLAB_SOURCE_DIR "/bench/S1.json";

}  // namespace

TEST_CASE("render writes the S1 image", "[cli][render]") {
    const std::string out = (std::filesystem::temp_directory_path() / "lightlab-cli-s1.png").string();
    std::filesystem::remove(out);
    const Run r = runLightlab("render " + kS1 + " -o " + out + " --size 256x256");
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK(std::filesystem::file_size(out) > 1000);
}

TEST_CASE("render --term and bad --term", "[cli][render]") {
    const std::string out = (std::filesystem::temp_directory_path() / "lightlab-cli-term.png").string();
    for (const char* term : {"ambient", "diffuse", "specular", "total"})
        CHECK(runLightlab("render " + kS1 + " -o " + out + " --size 32x32 --term " + term).exitCode == 0);
    const Run bad = runLightlab("render " + kS1 + " -o " + out + " --term glossy");
    CHECK(bad.exitCode == 2);  // a value the command line gets wrong is wrong usage
    CHECK_THAT(bad.output, Contains("--term") && Contains("glossy"));
}

TEST_CASE("shade --at/--normal prints every term, matching an independent implementation", "[cli][shade]") {
    const Run r = runLightlab("shade " + kS1 + " --at 0.3,0.4,0.866025 --normal 0.3,0.4,0.866025");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    const auto j = nlohmann::json::parse(r.output);
    for (const char* key : {"x", "n", "e", "ambient", "total", "display", "lights"}) CHECK(j.contains(key));
    REQUIRE(j["lights"].size() == 7);
    for (const auto& l : j["lights"])
        for (const char* key : {"name", "l", "r", "h", "n_dot_l", "r_dot_e", "n_dot_h", "attenuation", "spot",
                                "diffuse", "specular", "skipped"})
            CHECK(l.contains(key));
    CHECK(j["lights"][0]["name"] == "sun");
    CHECK(j["lights"][0]["skipped"].is_null());
    // The same point through the independent model (S1's values typed in from bench/S1.json).
    using namespace independent;
    Input in;
    in.x = {0.3, 0.4, 0.866025};
    in.n = unit(in.x);
    in.eye = {0, 0, 8};
    in.infinite = false;
    in.rd = {0.70, 0.55, 0.45};
    in.rs = {0.5, 0.5, 0.5};
    in.shininess = 32;
    in.ambient = {0.05, 0.05, 0.06};
    in.model = BlinnPhong;
    in.preserveHue = false;
    auto point = [](V p, V I) {
        Light L{Point};
        L.position = p;
        L.intensity = I;
        L.kc = 1;
        L.kl = 0.2;
        L.kq = 0.1;
        return L;
    };
    auto spot = [&](V p, V axis, V I) {
        Light L = point(p, I);
        L.kind = Spot;
        L.direction = axis;
        L.cutoffDeg = 30;
        L.exponent = 20;
        return L;
    };
    Light sun{Directional};
    sun.direction = {0.3, 0.5, 0.8};
    sun.intensity = {0.35, 0.35, 0.30};
    in.lights = {sun,
                 point({2, 1.5, 2}, {0.6, 0.2, 0.2}),
                 point({-2, 1, 1.5}, {0.2, 0.6, 0.2}),
                 point({0, -2, 2}, {0.2, 0.2, 0.6}),
                 point({1.5, -1, -1}, {0.4, 0.4, 0.1}),
                 spot({-1.5, 2, 3}, {0.6, -0.8, -3}, {0.9, 0.9, 0.8}),
                 spot({2.5, -1, 2.5}, {-1.25, 0.5, -2.5}, {0.8, 0.6, 0.9})};
    const Output want = shade(in);
    CHECK(j["total"][0].get<double>() == Approx(want.total.x).epsilon(2e-4));
    CHECK(j["total"][1].get<double>() == Approx(want.total.y).epsilon(2e-4));
    CHECK(j["total"][2].get<double>() == Approx(want.total.z).epsilon(2e-4));
    for (std::size_t k = 0; k < 7; ++k)
        CHECK(j["lights"][k]["diffuse"][1].get<double>() == Approx(want.diffuse[k].y).epsilon(2e-4).margin(1e-12));
}

TEST_CASE("shade --pixel explains the pixel the render shows", "[cli][shade]") {
    const Run r = runLightlab("shade " + kS1 + " --pixel 512,512");
    REQUIRE(r.exitCode == 0);
    const auto j = nlohmann::json::parse(r.output);
    CHECK(j["hit"] == true);
    CHECK(j["object"] == "ball");
    CHECK(j["n"][2].get<double>() == Approx(1.0).epsilon(1e-3));  // the centre of the ball faces the camera
    const Run background = runLightlab("shade " + kS1 + " --pixel 0,0");
    REQUIRE(background.exitCode == 0);
    CHECK(nlohmann::json::parse(background.output)["hit"] == false);
    CHECK(runLightlab("shade " + kS1 + " --pixel 5000,1").exitCode == 1);
}

TEST_CASE("check: valid scenes pass, bad ones exit 1 naming file, field and value", "[cli][check]") {
    CHECK(runLightlab("check " + kS1).exitCode == 0);
    const std::string bad =
        tempFile("bad-cutoff.json", R"({"lights": [{"type": "spot", "position": [0,0,0], "axis": [0,0,-1],
        "cutoff_deg": 190}]})");
    const Run r = runLightlab("check " + bad);
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.output, Contains("bad-cutoff.json") && Contains("lights[0].cutoff_deg") && Contains("190"));
    const Run missing = runLightlab("check /no/such/scene.json");
    CHECK(missing.exitCode == 1);
    CHECK_THAT(missing.output, Contains("/no/such/scene.json") && Contains("no such file"));
    const Run syntax =
        runLightlab("check " + tempFile("syntax.json", "{\n  \"model\": \"phong\"\n  \"display\": \"clamp\"\n}"));
    CHECK(syntax.exitCode == 1);
    CHECK_THAT(syntax.output, Contains("line 3"));
}

TEST_CASE("presets lists every preset with a description, in English and German", "[cli][presets]") {
    const Run en = runLightlab("presets");
    CHECK(en.exitCode == 0);
    CHECK_THAT(en.output, Contains("phong-table") && Contains("point-vs-directional"));
    const Run de = runLightlab("presets --lang de");
    CHECK_THAT(de.output, Contains("Phong-Tabelle"));
}

TEST_CASE("every preset renders through the command", "[cli][presets]") {
    for (const auto& entry : std::filesystem::directory_iterator(LIGHTLAB_SOURCE_DIR "/scenes")) {
        if (entry.path().extension() != ".json") continue;
        const std::string out =
            (std::filesystem::temp_directory_path() / (entry.path().stem().string() + ".png")).string();
        const Run r = runLightlab("render " + entry.path().string() + " -o " + out + " --size 160x120");
        INFO(entry.path() << ": " << r.output);
        CHECK(r.exitCode == 0);
    }
}

TEST_CASE("unknown commands and options are usage errors", "[cli]") {
    CHECK(runLightlab("frobnicate").exitCode == 2);
    CHECK(runLightlab("render " + kS1 + " -o /tmp/x.png --colour red").exitCode == 2);
}
