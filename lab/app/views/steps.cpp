#include "app/views/steps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/views/inspection.hpp"
#include "lightlab/display.hpp"

namespace lightlab::lab {

std::string rgbText(const Color& c) { return vec3Text(c.r, c.g, c.b); }
std::string vecText(const Vec3& v) { return vec3Text(v.x, v.y, v.z); }

std::string skipText(SkipReason reason, const Translator& tr) {
    return tr(std::string("reason.") + std::string(skipReasonId(reason)));
}

namespace {

std::string level8Text(const Color& displayed) {
    return std::string("(") + std::to_string(toLevel8(displayed.r)) + ", " + std::to_string(toLevel8(displayed.g)) +
           ", " + std::to_string(toLevel8(displayed.b)) + ")";
}

/// The steps of light j (l, attenuation, spot, n·l, diffuse, r/h, power, specular).
void lightSteps(const Scene& scene, const ShadeResult& result, const LightTerms& t, const Material& material,
                const Translator& tr, std::vector<Step>& steps) {
    const int j = t.lightIndex;
    const Light& light = scene.lights[std::size_t(j)];
    const std::string number = std::to_string(j + 1);
    auto add = [&](std::string id, VectorTag v, std::vector<TermTag> terms, std::string sentence) {
        steps.push_back({std::move(id), j, v, std::move(terms), std::move(sentence)});
    };

    // l: from x toward the light.
    if (t.skipped() == SkipReason::LightDisabled) {
        add("light", VectorTag::None, {TermTag::Intensity}, format(tr("step.light.disabled"), {number, light.name}));
        return;
    }
    const std::string type(lightTypeName(light));
    const std::string where = vecText(lightPositionOrDirection(light));
    std::string lightSentence;
    if (std::holds_alternative<DirectionalLight>(light.source))
        lightSentence = format(tr("step.light.directional"), {number, light.name, vecText(t.l)});
    else if (std::holds_alternative<AreaLight>(light.source))
        lightSentence = format(tr("step.light.area"),
                               {number, light.name, std::to_string(t.samples), vecText(t.l), num(t.distance)});
    else
        lightSentence = format(tr("step.light." + type), {number, light.name, where, vecText(t.l), num(t.distance)});
    if (t.skipped() == SkipReason::LightAtSurfacePoint || t.skipped() == SkipReason::AreaLightFacingAway) {
        add("light", VectorTag::L, {TermTag::Intensity}, lightSentence + " " + skipText(t.skipped(), tr));
        return;
    }
    add("light", VectorTag::L, {TermTag::Intensity}, lightSentence);

    // Attenuation.
    if (auto* area = std::get_if<AreaLight>(&light.source)) {
        add("attenuation", VectorTag::None, {TermTag::Attenuation},
            format(tr("step.att.area"), {rgbText(t.delivered)}));
        // The terms are sums over the light's samples (or, for diffuse, the closed form), so the
        // centre's n·l, r and h only show the way; the sentences say what was summed.
        add("n_dot_l", VectorTag::L, {TermTag::NDotL},
            format(tr("step.ndotl.area"), {num(t.nDotL), numDegrees(phiDegrees(result, t))}));
        const bool closed = area->diffuseEstimator == AreaEstimator::ClosedForm;
        add("diffuse", VectorTag::None, {TermTag::Diffuse, TermTag::NDotL},
            t.skippedDiffuse != SkipReason::None ? format(tr("step.diffuse.skipped"), {skipText(t.skippedDiffuse, tr)})
            : closed                             ? format(tr("step.diffuse.area_closed"),
                                                          {rgbText(material.diffuse), rgbText(area->radiance), rgbText(t.diffuse)})
                     : format(tr("step.diffuse.area_sampled"), {std::to_string(t.samples), rgbText(t.diffuse)}));
        add("specular", VectorTag::None, {TermTag::Specular, TermTag::SpecularPower},
            t.skippedSpecular != SkipReason::None
                ? format(tr("step.specular.skipped"), {skipText(t.skippedSpecular, tr)})
                : format(tr("step.specular.area"), {std::to_string(t.samples), rgbText(t.specular)}));
        return;
    } else if (const Attenuation* a = attenuationOf(light); a && !a->isNone()) {
        add("attenuation", VectorTag::None, {TermTag::Attenuation},
            format(tr("step.att"), {numShort(a->constant), numShort(a->linear), numShort(a->quadratic), num(t.distance),
                                    num(t.attenuation)}));
    } else {
        add("attenuation", VectorTag::None, {TermTag::Attenuation}, tr("step.att.none"));
    }

    // Spot factor (or the goniometric table value).
    if (auto* spot = std::get_if<SpotLight>(&light.source)) {
        const double cosCutoff = std::cos(spot->cutoffDeg * std::numbers::pi / 180.0);
        if (t.skipped() == SkipReason::OutsideSpotCone) {
            add("spot", VectorTag::L, {TermTag::Spot},
                format(tr("step.spot.outside"), {num(t.cosAlpha), num(cosCutoff)}));
            return;
        }
        add("spot", VectorTag::L, {TermTag::Spot, TermTag::Intensity},
            format(tr("step.spot.inside"),
                   {num(t.cosAlpha), num(cosCutoff), numShort(spot->exponent), num(t.spot), rgbText(t.delivered)}));
    } else if (std::holds_alternative<GoniometricLight>(light.source)) {
        // A goniometric light has no spot factor: its step is the table look-up I(θ, φ) (E8), in the
        // place of the spot factor and with its term tag (the formula's factor is the same slot).
        if (t.skipped() == SkipReason::OutsideGoniometricTable) {
            add("table", VectorTag::L, {TermTag::Spot},
                format(tr("step.spot.gonio.outside"), {numDegrees(degreesFromCosine(t.cosAlpha))}));
            return;
        }
        add("table", VectorTag::L, {TermTag::Spot, TermTag::Intensity},
            format(tr("step.spot.gonio"),
                   {num(t.spot), numDegrees(degreesFromCosine(t.cosAlpha)), rgbText(t.delivered)}));
    } else {
        add("spot", VectorTag::None, {TermTag::Spot, TermTag::Intensity},
            format(tr("step.spot.none"), {rgbText(t.delivered)}));
    }

    // n·l and its clamp (E2, E11).
    if (!(t.nDotL > 0)) {
        add("n_dot_l", VectorTag::L, {TermTag::NDotL},
            format(tr("step.ndotl.behind"), {num(t.nDotL), numDegrees(phiDegrees(result, t))}));
        return;
    }
    add("n_dot_l", VectorTag::L, {TermTag::NDotL},
        format(tr("step.ndotl.front"), {num(t.nDotL), numDegrees(phiDegrees(result, t)), num(t.lambert)}));

    // Diffuse (Lambert).
    if (t.skippedDiffuse != SkipReason::None) {
        add("diffuse", VectorTag::None, {TermTag::Diffuse},
            format(tr("step.diffuse.skipped"), {skipText(t.skippedDiffuse, tr)}));
    } else {
        add("diffuse", VectorTag::None, {TermTag::Diffuse, TermTag::NDotL},
            format(tr("step.diffuse"),
                   {rgbText(t.delivered), rgbText(material.diffuse), num(t.lambert), rgbText(t.diffuse)}));
    }

    // Specular: r or h, the power, the term.
    if (t.skippedSpecular != SkipReason::None) {
        add("specular", VectorTag::None, {TermTag::Specular},
            format(tr("step.specular.skipped"), {skipText(t.skippedSpecular, tr)}));
        return;
    }
    if (result.model == LightingModel::Phong) {
        add("reflect", VectorTag::R, {TermTag::SpecularBase}, format(tr("step.reflect"), {vecText(t.r)}));
        add("specular_power", VectorTag::R, {TermTag::SpecularPower, TermTag::SpecularBase},
            format(tr("step.power.phong"), {num(t.rDotE), numDegrees(thetaDegrees(result, t)), num(t.specularBase),
                                            numShort(material.shininess), num(t.specularFactor)}));
    } else {
        add("half", VectorTag::H, {TermTag::SpecularBase}, format(tr("step.half"), {vecText(t.h)}));
        add("specular_power", VectorTag::H, {TermTag::SpecularPower, TermTag::SpecularBase},
            format(tr("step.power.blinn"), {num(t.nDotH), numDegrees(thetaDegrees(result, t)), num(t.specularBase),
                                            numShort(material.shininess), num(t.specularFactor)}));
    }
    add("specular", VectorTag::None, {TermTag::Specular, TermTag::SpecularPower},
        format(tr("step.specular"),
               {num(t.specularFactor), rgbText(t.delivered), rgbText(material.specular), rgbText(t.specular)}));
}

}  // namespace

std::vector<Step> buildSteps(const Scene& scene, const Pin& pin, const ShadeResult* result, const Translator& tr) {
    std::vector<Step> steps;
    if (!result) {
        steps.push_back({"hit",
                         -1,
                         VectorTag::None,
                         {},
                         format(tr("step.background"),
                                {std::to_string(pin.px), std::to_string(pin.py), rgbText(scene.background)})});
        return steps;
    }
    const std::string objectName = pin.hit.object >= 0 && std::size_t(pin.hit.object) < scene.objects.size()
                                       ? scene.objects[std::size_t(pin.hit.object)].name
                                       : "?";
    steps.push_back({"hit",
                     -1,
                     VectorTag::N,
                     {TermTag::Point},
                     format(tr("step.hit"), {std::to_string(pin.px), std::to_string(pin.py), objectName,
                                             vecText(result->x), vecText(result->n)})});
    const std::string back = result->nDotE < 0 ? std::string(tr("step.eye.back")) : std::string();
    steps.push_back({"eye",
                     -1,
                     VectorTag::E,
                     {TermTag::Eye},
                     format(tr(scene.camera.viewer == ViewerMode::Infinite ? "step.eye.infinite" : "step.eye.local"),
                            {vecText(result->e), num(result->nDotE), back})});
    const Material& material = scene.objects[std::size_t(pin.hit.object)].material;
    steps.push_back(
        {"ambient",
         -1,
         VectorTag::None,
         {TermTag::Ambient},
         format(tr("step.ambient"), {rgbText(material.diffuse), rgbText(scene.ambient), rgbText(result->ambient)})});
    for (const auto& terms : result->lights) lightSteps(scene, *result, terms, material, tr, steps);
    const bool over = result->total.r > 1 || result->total.g > 1 || result->total.b > 1;
    steps.push_back(
        {"sum",
         -1,
         VectorTag::None,
         {TermTag::Sum},
         format(tr("step.sum"), {rgbText(result->ambient), rgbText(result->diffuseSum), rgbText(result->specularSum),
                                 rgbText(result->total), over ? std::string(tr("step.sum.over")) : std::string()})});
    if (result->displayMode == DisplayMode::Clamp)
        steps.push_back({"display",
                         -1,
                         VectorTag::None,
                         {TermTag::Display},
                         format(tr("step.display.clamp"),
                                {rgbText(result->total), rgbText(result->displayed), level8Text(result->displayed)})});
    else
        steps.push_back({"display",
                         -1,
                         VectorTag::None,
                         {TermTag::Display},
                         format(tr("step.display.hue"), {num(maxChannel(result->total)), rgbText(result->total),
                                                         rgbText(result->displayed), level8Text(result->displayed)})});
    return steps;
}

std::vector<std::string> wrapAtSpaces(const std::string& text, float width,
                                      const std::function<float(std::string_view)>& measure) {
    std::vector<std::string> lines;
    std::size_t paragraph = 0;
    while (paragraph <= text.size()) {
        const std::size_t end = std::min(text.find('\n', paragraph), text.size());
        const std::string_view para(text.data() + paragraph, end - paragraph);
        std::string line;
        std::size_t word = 0;
        while (word <= para.size()) {
            const std::size_t space = std::min(para.find(' ', word), para.size());
            const std::string_view w = para.substr(word, space - word);
            const std::string candidate = line.empty() ? std::string(w) : line + " " + std::string(w);
            if (!line.empty() && measure(candidate) > width) {
                lines.push_back(line);
                line = std::string(w);
            } else {
                line = candidate;
            }
            word = space + 1;
        }
        lines.push_back(line);
        paragraph = end + 1;
    }
    return lines;
}

}  // namespace lightlab::lab
