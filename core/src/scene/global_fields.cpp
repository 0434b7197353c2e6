#include "global_fields.hpp"

#include <cmath>
#include <limits>

namespace lightlab::detail {

namespace {
std::uint64_t readSeed(FieldReader& g, const std::string& key) {
    if (!g.has(key)) return 0;
    const Json& v = g.raw(key);
    if (v.is_number_unsigned()) return v.get<std::uint64_t>();
    if (v.is_number_integer() && v.get<std::int64_t>() >= 0) return std::uint64_t(v.get<std::int64_t>());
    g.fail(key, describeValue(v) + " is not allowed, expected a whole number from 0 to " +
                    std::to_string(std::numeric_limits<std::uint64_t>::max()));
}
}  // namespace

std::optional<global::GlobalSettings> readGlobalSettings(FieldReader& r) {
    if (!r.has("global")) return std::nullopt;
    FieldReader g(r.raw("global"), r.file(), r.pathOf("global"));
    global::GlobalSettings s;
    s.shadows = g.boolean("shadows", s.shadows);
    s.bounces = g.integer("bounces", s.bounces, global::kUnlimitedBounces, global::kMaxBounces);
    s.rouletteAfter = g.integer("roulette_after", s.rouletteAfter, 0, global::kMaxBounces);
    s.samples = g.integer("samples", s.samples, 1, global::kMaxSamples);
    s.passes = g.integer("passes", s.passes, 1, global::kMaxPasses);
    s.areaShadowSamples = g.integer("area_shadow_samples", s.areaShadowSamples, 1, global::kMaxAreaShadowSamples);
    s.seed = readSeed(g, "seed");
    // The ambient term stands in for interreflection (docs/global.md#ambient): kept by default only
    // where no bounce replaces it.
    s.ambient = g.boolean("ambient", s.bounces == 0);
    s.surfaceEmission = g.color("surface_emission", s.surfaceEmission);
    g.finish("shadows, bounces, roulette_after, samples, passes, area_shadow_samples, seed, ambient, surface_emission");
    return s;
}

nlohmann::ordered_json globalSettingsJson(const global::GlobalSettings& s) {
    nlohmann::ordered_json j;
    j["shadows"] = s.shadows;
    j["bounces"] = s.bounces;
    j["roulette_after"] = s.rouletteAfter;
    j["samples"] = s.samples;
    j["passes"] = s.passes;
    j["area_shadow_samples"] = s.areaShadowSamples;
    j["seed"] = s.seed;
    j["ambient"] = s.ambient;
    if (!isBlack(s.surfaceEmission))
        j["surface_emission"] = {s.surfaceEmission.r, s.surfaceEmission.g, s.surfaceEmission.b};
    return j;
}

}  // namespace lightlab::detail
