#include "app/views/spectrum_view.hpp"

#include <map>
#include <memory>
#include <mutex>

#include "app/views/inspection.hpp"
#include "lightlab/display.hpp"
#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab::lab {

namespace {

/// The spectrum a light shines with: its own, else D65 (a grey light in a scene with spectra, E34).
SceneSpectrumPtr emissionOf(const Light& light) {
    if (light.spectrum) return light.spectrum;
    static const SceneSpectrumPtr d65 = [] {
        auto s = std::make_shared<SceneSpectrum>();
        s->source.name = "D65";
        s->spectrum = sharedColordData().illuminant("D65");
        return SceneSpectrumPtr(s);
    }();
    return d65;
}

std::vector<double> productOf(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> p(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) p[i] = a[i] * b[i];
    return p;
}

std::vector<double> divided(std::vector<double> v, double by) {
    for (double& x : v) x /= by;
    return v;
}

}  // namespace

LightColour lightColour(const Scene& scene, int light) {
    const Light& l = scene.lights[std::size_t(light)];
    const SceneSpectrumPtr emission = emissionOf(l);
    // Keyed by the spectrum object, which the cache keeps alive so that its address stays its own.
    static std::mutex mutex;
    static std::map<const SceneSpectrum*, std::pair<SceneSpectrumPtr, LightColour>> cache;
    LightColour c;
    {
        const std::lock_guard<std::mutex> lock(mutex);
        if (auto it = cache.find(emission.get()); it != cache.end()) c = it->second.second;
    }
    if (c.light < 0) {
        try {
            c.summary = summarizeSpectrum(emission->spectrum, sharedColordData());
            c.known = true;
        } catch (const std::exception& e) {
            c.error = e.what();
        }
        c.light = light;
        const std::lock_guard<std::mutex> lock(mutex);
        cache[emission.get()] = {emission, c};
    }
    c.light = light;
    c.name = l.name;
    return c;
}

std::optional<ShadeResult> spectralShadeResult(const Scene& scene, const SurfacePointT<double>& point, int object) {
    if (!isSpectral(scene) || object < 0 || std::size_t(object) >= scene.objects.size()) return std::nullopt;
    const SpectralFrame frame(scene);
    const Scene twin = geometricScene(scene);
    const SurfacePointT<double> twinPoint{point.x, point.n, twin.objects[std::size_t(object)].material};
    // E34, term by term: the twin's red channel is the geometric factor (a, w_dj, w_sj, f_j).
    ShadeResult r = withSpectralColours(shadeExplained(twin, twinPoint), SpectralPalette(frame), object, scene.display);
    for (LightTermsT<double>& t : r.lights)
        t.delivered = frame.rgbOf(frame.xyzOf(frame.light(t.lightIndex))) * t.delivered.r;
    return r;
}

SpectrumView spectrumView(const Scene& scene, const Pin* pin) {
    SpectrumView v;
    v.spectral = isSpectral(scene);
    if (!v.spectral) return v;
    const SpectralFrame frame(scene);
    v.bandNm = stepNm(frame.band());
    v.nm = frame.wavelengthsNm();
    for (int j = 0; j < int(scene.lights.size()); ++j) v.lights.push_back(lightColour(scene, j));
    // The colour-matching functions x̄, ȳ, z̄ themselves (the frame holds them times Δλ).
    v.curves.push_back({SpectrumCurve::Kind::ColourMatching, -1, "x_bar", divided(frame.xBar(), v.bandNm)});
    v.curves.push_back({SpectrumCurve::Kind::ColourMatching, -1, "y_bar", divided(frame.yBar(), v.bandNm)});
    v.curves.push_back({SpectrumCurve::Kind::ColourMatching, -1, "z_bar", divided(frame.zBar(), v.bandNm)});
    for (int j = 0; j < int(scene.lights.size()); ++j)
        v.curves.push_back({SpectrumCurve::Kind::Light, j, "light[" + std::to_string(j) + "]", frame.light(j)});
    const auto point = pin ? surfacePointOf(scene, *pin) : std::nullopt;
    if (!point) return v;
    v.hasPoint = true;
    v.object = pin->hit.object;
    v.objectName = scene.objects[std::size_t(v.object)].name;
    const std::vector<double>& rd = frame.diffuse(v.object);
    const std::vector<double>& rs = frame.specular(v.object);
    v.curves.push_back({SpectrumCurve::Kind::Diffuse, -1, "r_d", rd});
    v.curves.push_back({SpectrumCurve::Kind::Specular, -1, "r_s", rs});
    for (int j = 0; j < int(scene.lights.size()); ++j) {
        const std::string l = "light[" + std::to_string(j) + "]";
        v.curves.push_back({SpectrumCurve::Kind::DiffuseProduct, j, "r_d*" + l, productOf(rd, frame.light(j))});
        v.curves.push_back({SpectrumCurve::Kind::SpecularProduct, j, "r_s*" + l, productOf(rs, frame.light(j))});
    }
    // The pixel: E34 summed per wavelength (core's reference), and E16 in RGB beside it.
    const Scene twin = geometricScene(scene);
    const SurfacePointT<double> twinPoint{point->x, point->n, twin.objects[std::size_t(v.object)].material};
    const SpectralShade s = shadeSpectral(frame, shadeExplained(twin, twinPoint), v.object);
    v.xyz = s.xyzTotal;
    v.rgbSpectral = s.rgbTotal;
    v.shownSpectral = applyDisplay(scene.display, s.rgbTotal);
    v.rgbModel = shadeExplained(scene, *point).total;
    return v;
}

}  // namespace lightlab::lab

namespace lightlab::lab {

nlohmann::ordered_json spectrumJson(const SpectrumView& v, const SpectrumPanelUi& ui) {
    using Json = nlohmann::ordered_json;
    auto rgb = [](const Color& c) { return Json::array({c.r, c.g, c.b}); };
    Json j;
    j["spectral"] = v.spectral;
    if (!v.spectral) return j;
    j["band_nm"] = v.bandNm;
    j["samples"] = v.nm.size();
    j["tab_drawn"] = ui.drawn;
    j["plots_drawn"] = ui.plots;
    j["curves_drawn"] = ui.curvesDrawn;
    j["rect"] = Json::array({ui.rect[0], ui.rect[1], ui.rect[2], ui.rect[3]});
    Json curves = Json::array();
    for (const SpectrumCurve& c : v.curves) curves.push_back(c.key);
    j["curves"] = curves;
    j["pixel"] = v.hasPoint ? Json({{"object", v.objectName},
                                    {"xyz", Json::array({v.xyz.X, v.xyz.Y, v.xyz.Z})},
                                    {"rgb_spectral", rgb(v.rgbSpectral)},
                                    {"rgb_model", rgb(v.rgbModel)},
                                    {"display_spectral", rgb(v.shownSpectral)}})
                            : Json(nullptr);
    Json lights = Json::array();
    for (const LightColour& l : v.lights) {
        Json lj = {{"light", l.light}, {"name", l.name}, {"known", l.known}};
        if (l.known) {
            lj["x"] = l.summary.xy5.x;
            lj["y"] = l.summary.xy5.y;
            lj["cct_k"] = l.summary.cct1.kelvin;
            lj["ra"] = l.summary.rendering.ra;
            lj["r"] = l.summary.rendering.special;
        } else {
            lj["error"] = l.error;
        }
        lights.push_back(lj);
    }
    j["lights"] = lights;
    return j;
}

}  // namespace lightlab::lab
