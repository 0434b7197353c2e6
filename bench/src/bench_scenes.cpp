// The benchmark's scenes (bench_scenes.hpp).
#include "bench_scenes.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "lightlab/errors.hpp"

namespace lightlab::bench {

std::string benchDirectory() {
    std::vector<std::string> tried;
    auto has = [&](const std::string& dir) {
        tried.push_back(dir);
        return !dir.empty() && std::filesystem::exists(std::filesystem::path(dir) / "S1.json");
    };
    if (const char* env = std::getenv("LIGHTLAB_BENCH_DIR"); env && has(env)) return env;
#ifdef LIGHTLAB_BENCH_DIR
    if (has(LIGHTLAB_BENCH_DIR)) return LIGHTLAB_BENCH_DIR;
#endif
    if (has("bench")) return "bench";
    std::string list;
    for (const auto& t : tried) {
        if (!list.empty()) list += ", ";
        list += t;
    }
    throw InputError("bench", "S1.json",
                     "the benchmark scenes were not found (looked in " + list +
                         "); set LIGHTLAB_BENCH_DIR to the repository's bench/ folder");
}

std::vector<BenchScene> benchmarkScenes() {
    const std::string dir = benchDirectory();
    auto at = [&](const std::string& stem) { return (std::filesystem::path(dir) / (stem + ".json")).string(); };
    return {
        {"S1", at("S1"),
         "the benchmark workload: 1 directional, 4 point, 2 spot lights, Blinn-Phong q = 32, local viewer"},
        {"S1-matte", at("S1-matte"), "r_s = 0: the plan skips the specular term"},
        {"S1-directional", at("S1-directional"), "only directional lights and an infinite viewer: h once per frame"},
        {"S1-fractional", at("S1-fractional"), "q = 32.5, spot n = 20.5: no repeated squaring, exp/log powers"},
        {"S1-spectral", at("S1-spectral"),
         "S1 with spectra (each light's I(lambda), r_d of TCS02, 1 nm): colours integrated once per frame (E34)"},
    };
}

Scene withLights(const Scene& s1, int count) {
    Scene s = s1;
    s.lights.clear();
    const Vec3 axis = s1.camera.backward();
    for (int i = 0; i < count; ++i) {
        Light light = s1.lights[std::size_t(i) % s1.lights.size()];
        const int copy = i / int(s1.lights.size());
        light.name.append("-").append(std::to_string(copy));
        // Rodrigues' rotation by a golden-angle step per copy: the copies spread around the view axis.
        const double angle = copy * std::numbers::pi * (3 - std::sqrt(5.0));
        auto turn = [&](const Vec3& v) {
            return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
                   axis * glm::dot(axis, v) * (1 - std::cos(angle));
        };
        if (auto* p = std::get_if<PointLight>(&light.source)) p->position = turn(p->position);
        if (auto* d = std::get_if<DirectionalLight>(&light.source)) d->direction = turn(d->direction);
        if (auto* sp = std::get_if<SpotLight>(&light.source)) {
            sp->position = turn(sp->position);
            sp->axis = turn(sp->axis);
        }
        s.lights.push_back(light);
    }
    return s;
}

}  // namespace lightlab::bench
