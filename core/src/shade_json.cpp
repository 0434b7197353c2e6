#include "lightlab/shade_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "lightlab/display.hpp"
#include "lightlab/shade_angles.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab {

namespace {
using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }
Json rgb(const Color& c) { return Json::array({c.r, c.g, c.b}); }
/// Infinite distance (directional light) is not JSON: write null.
Json number(double d) { return std::isfinite(d) ? Json(d) : Json(nullptr); }
Json reason(SkipReason r) { return r == SkipReason::None ? Json(nullptr) : Json(std::string(skipReasonId(r))); }
Json xyz(const Xyz& c) { return Json::array({c.X, c.Y, c.Z}); }
Json levels(const Color& c) { return Json::array({toLevel8(c.r), toLevel8(c.g), toLevel8(c.b)}); }

/// The point shaded per wavelength (E34): the geometric weights of each light, each term's XYZ and
/// linear sRGB, the total after the display step. The fields above it are the RGB model's.
Json spectralJson(const Scene& scene, const ShadeResult& result, int object) {
    const SpectralFrame frame(scene);
    const Scene geometric = geometricScene(scene);
    const SurfacePointT<double> point{result.x, result.n, geometric.objects[std::size_t(object)].material};
    const ShadeResult weights = shadeExplainedWithEye(geometric, point, result.e);
    const SpectralShade s = shadeSpectral(frame, weights, object);
    Json j;
    j["band_nm"] = static_cast<int>(frame.band());
    const WhiteBalance wb = scene.spectral->whiteBalance;
    j["white_balance"] = wb == WhiteBalance::None ? "none" : wb == WhiteBalance::VonKries ? "von-kries" : "bradford";
    Json lights = Json::array();
    for (const auto& t : weights.lights) {
        Json l;
        l["name"] = scene.lights[std::size_t(t.lightIndex)].name;
        l["diffuse_weight"] = t.diffuse.r;    // w_dj = attenuation · spot · max(0, n·l)
        l["specular_weight"] = t.specular.r;  // w_sj = attenuation · spot · the specular factor
        lights.push_back(l);
    }
    j["lights"] = lights;
    j["ambient_weight"] = weights.ambient.r;
    j["xyz_ambient"] = xyz(s.xyzAmbient);
    j["xyz_diffuse"] = xyz(s.xyzDiffuse);
    j["xyz_specular"] = xyz(s.xyzSpecular);
    j["xyz"] = xyz(s.xyzTotal);
    j["ambient"] = rgb(s.rgbAmbient);
    j["diffuse"] = rgb(s.rgbDiffuse);
    j["specular"] = rgb(s.rgbSpecular);
    j["total"] = rgb(s.rgbTotal);
    const Color shown = applyDisplay(scene.display, s.rgbTotal);
    j["display"] = rgb(shown);
    j["display_8bit"] = levels(shown);
    return j;
}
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
    if (isSpectral(scene) && origin.object >= 0 && std::size_t(origin.object) < scene.objects.size())
        j["spectral"] = spectralJson(scene, result, origin.object);
    return j.dump(2);
}

}  // namespace lightlab
