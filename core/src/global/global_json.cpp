#include "lightlab/global/global_json.hpp"

#include <nlohmann/json.hpp>

namespace lightlab::global {

namespace {
using Json = nlohmann::ordered_json;
Json rgb(const Color& c) { return Json::array({c.r, c.g, c.b}); }
}  // namespace

std::string shadeJsonWithGlobal(const Scene& scene, const ShadeResult& result, const ShadeOrigin& origin,
                                const GlobalSettings& settings, const GlobalPixel& pixel) {
    Json j = Json::parse(shadeResultToJson(scene, result, origin));
    Json g;
    g["samples"] = pixel.samples;
    g["shadows"] = settings.shadows;
    g["bounces"] = settings.bounces;
    g["visibility"] = pixel.visibility;
    g["direct"] = rgb(pixel.direct);
    g["direct_shadowed"] = rgb(pixel.directShadowed);
    g["indirect"] = rgb(pixel.indirect);
    g["indirect_std_error"] = rgb(pixel.indirectStdError);
    g["ambient_counted"] = settings.ambient;
    g["emission"] = rgb(pixel.emission);
    g["total"] = rgb(pixel.total);
    g["total_std_error"] = rgb(pixel.totalStdError);
    j["global"] = g;
    return j.dump(2);
}

}  // namespace lightlab::global
