#include "lightlab/shade_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "lightlab/display.hpp"
#include "lightlab/shade_angles.hpp"

namespace lightlab {

namespace {
using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }
Json rgb(const Color& c) { return Json::array({c.r, c.g, c.b}); }
/// Infinite distance (directional light) is not JSON: write null.
Json number(double d) { return std::isfinite(d) ? Json(d) : Json(nullptr); }
Json reason(SkipReason r) { return r == SkipReason::None ? Json(nullptr) : Json(std::string(skipReasonId(r))); }
}  // namespace

std::string shadeResultToJson(const Scene& scene, const ShadeResult& result, const ShadeOrigin& origin) {
    Json j;
    if (origin.pixelX >= 0) j["pixel"] = Json::array({origin.pixelX, origin.pixelY});
    j["hit"] = true;
    if (origin.object >= 0 && std::size_t(origin.object) < scene.objects.size())
        j["object"] = scene.objects[std::size_t(origin.object)].name;
    j["model"] = std::string(toString(result.model));
    j["viewer"] = std::string(toString(scene.camera.viewer));
    j["display_mode"] = std::string(toString(result.displayMode));
    j["x"] = vec(result.x);
    j["n"] = vec(result.n);
    j["e"] = vec(result.e);
    j["n_dot_e"] = result.nDotE;
    j["ambient"] = rgb(result.ambient);
    Json lights = Json::array();
    for (const auto& t : result.lights) {
        const Light& light = scene.lights[std::size_t(t.lightIndex)];
        Json l;
        l["name"] = light.name;
        l["type"] = std::string(lightTypeName(light));
        l["l"] = vec(t.l);
        l["r"] = vec(t.r);
        l["h"] = vec(t.h);
        l["distance"] = number(t.distance);
        l["n_dot_l"] = t.nDotL;
        l["r_dot_e"] = t.rDotE;
        l["n_dot_h"] = t.nDotH;
        l["n_dot_l_clamped"] = t.lambert;
        l["specular_base"] = t.specularBase;
        l["specular_factor"] = t.specularFactor;
        l["phi_deg"] = incidenceAngleDeg(result, t);   // angle of incidence φ, cos φ = n·l (E11)
        l["theta_deg"] = specularAngleDeg(result, t);  // Θ of cos^p Θ (E13) or of (h·n)^q (E15)
        l["attenuation"] = t.attenuation;
        l["spot"] = t.spot;
        l["cos_alpha"] = t.cosAlpha;
        l["delivered"] = rgb(t.delivered);
        l["diffuse"] = rgb(t.diffuse);
        l["specular"] = rgb(t.specular);
        l["skipped"] = reason(t.skipped());
        l["skipped_diffuse"] = reason(t.skippedDiffuse);
        l["skipped_specular"] = reason(t.skippedSpecular);
        if (t.skipped() != SkipReason::None) l["why"] = std::string(skipReasonSentence(t.skipped()));
        if (t.samples > 1) l["samples"] = t.samples;
        lights.push_back(l);
    }
    j["lights"] = lights;
    j["diffuse"] = rgb(result.diffuseSum);
    j["specular"] = rgb(result.specularSum);
    j["total"] = rgb(result.total);
    j["display"] = rgb(result.displayed);
    j["display_8bit"] =
        Json::array({toLevel8(result.displayed.r), toLevel8(result.displayed.g), toLevel8(result.displayed.b)});
    j["over_range"] = Json::array({result.total.r > 1, result.total.g > 1, result.total.b > 1});
    return j.dump(2);
}

}  // namespace lightlab
