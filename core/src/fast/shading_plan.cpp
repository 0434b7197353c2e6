// The shading plan (shading_plan.hpp): once per frame, what every pixel needs.
#include "lightlab/fast/shading_plan.hpp"

#include <cmath>
#include <sstream>

#include "lightlab/lighting_terms.hpp"

namespace lightlab::fast {

namespace {

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

bool isInteger(double p) { return std::floor(p) == p; }

/// How to evaluate x^p. Exponent 0 is always "One" (0^0 = 1, and exp(0 · log 0) would be NaN).
PowerPlan powerFor(double p, const FastOptions& options, bool specular) {
    PowerPlan plan;
    plan.exponent = p;
    if (!(p > 0)) return plan;  // One
    if (specular && options.approx.schlickSpecular)
        plan.method = PowerMethod::Schlick;
    else if (options.approx.polynomialPow)
        plan.method = PowerMethod::Polynomial;
    else if (options.planSkips && isInteger(p))
        plan.method = PowerMethod::Integer;  // repeated squaring
    else
        plan.method = PowerMethod::General;
    return plan;
}

}  // namespace

std::string_view toString(LightPath path) {
    switch (path) {
        case LightPath::Skipped: return "skipped";
        case LightPath::DirectionalConstH: return "directional, h constant";
        case LightPath::Directional: return "directional";
        case LightPath::Point: return "point";
        case LightPath::Spot: return "spot";
        case LightPath::Scalar: return "scalar (core's explained code)";
    }
    return "?";
}

int ShadingPlan::count(LightPath path) const {
    int n = 0;
    for (const LightPlan& l : lights) n += l.path == path ? 1 : 0;
    return n;
}

ShadingPlan makeShadingPlan(const Scene& scene, Term term, const FastOptions& options) {
    const bool skips = options.planSkips;
    ShadingPlan plan;
    plan.term = term;
    plan.model = scene.model;
    plan.approx = options.approx;
    plan.cullTiles = options.cullTiles && skips;
    plan.general = !skips;
    const bool termHasAmbient = term == Term::Ambient || term == Term::Total;
    const bool termHasSpecular = term == Term::Specular || term == Term::Total;
    plan.diffuse = term == Term::Diffuse || term == Term::Total;
    plan.ambient = termHasAmbient && (!skips || !isBlack(scene.ambient));  // I_a = 0: no ambient
    plan.viewerAtInfinity = scene.camera.viewer == ViewerMode::Infinite || options.approx.constantEye;
    plan.fixedEye = scene.camera.backward();

    // Materials: specular only where the model has one and r_s ≠ 0.
    for (const SceneObject& object : scene.objects) {
        MaterialPlan m;
        const bool modelHasSpecular = scene.model != LightingModel::Lambert;
        m.specular = termHasSpecular && modelHasSpecular && (!skips || !isBlack(object.material.specular));
        m.specularPower = powerFor(object.material.shininess, options, true);
        if (m.specular && object.material.shininess > kMaxFloatExponent) m.scalarOnly = true;
        plan.anySpecular = plan.anySpecular || m.specular;
        plan.materials.push_back(m);
    }

    // Lights: which path each one takes.
    const bool lightsMatter = plan.diffuse || plan.anySpecular;
    for (int j = 0; j < int(scene.lights.size()); ++j) {
        const Light& light = scene.lights[std::size_t(j)];
        LightPlan lp;
        lp.lightIndex = j;
        std::visit(Overloaded{
                       [&](const DirectionalLight& d) {
                           if (skips && isBlack(d.intensity)) return;
                           lp.path = LightPath::Directional;
                           // Light and eye both at infinity: h = (l + e)/|l + e| is the same everywhere
                           // (E25). |l + e| ≈ 0 (l = −e) has no such h: per pixel then.
                           const Vec3 sum = d.direction + plan.fixedEye;
                           if (skips && plan.viewerAtInfinity && glm::dot(sum, sum) > 1e-12) {
                               lp.path = LightPath::DirectionalConstH;
                               lp.constantH = halfVector(d.direction, plan.fixedEye, plan.fixedEye);
                           }
                       },
                       [&](const PointLight& p) {
                           if (skips && isBlack(p.intensity)) return;
                           // Without the plan every positional light is a spot with a cone test.
                           lp.path = skips ? LightPath::Point : LightPath::Spot;
                           lp.attenuated = !skips || !p.attenuation.isNone();
                       },
                       [&](const SpotLight& s) {
                           if (skips && isBlack(s.intensity)) return;
                           lp.path = LightPath::Spot;
                           lp.attenuated = !skips || !s.attenuation.isNone();
                           lp.spotPower = powerFor(s.exponent, options, false);
                           if (s.cutoffDeg < kMinFloatCutoffDeg || s.exponent > kMaxFloatExponent)
                               lp.path = LightPath::Scalar;
                       },
                       [&](const GoniometricLight&) { lp.path = LightPath::Scalar; },
                       [&](const AreaLight&) { lp.path = LightPath::Scalar; },
                   },
                   light.source);
        if (!light.enabled || !lightsMatter) lp.path = LightPath::Skipped;
        plan.lights.push_back(lp);
    }
    return plan;
}

std::vector<std::string> ShadingPlan::describe(const Scene& scene) const {
    std::vector<std::string> lines;
    auto say = [&](const std::string& s) { lines.push_back(s); };
    say(std::string("term: ") + std::string(toString(term)) + ", model: " + std::string(toString(model)) +
        ", approximations: " + variantName(approx));
    if (!ambient)
        say("ambient skipped: " + std::string(term == Term::Diffuse || term == Term::Specular
                                                  ? "the image shows no ambient term"
                                                  : "I_a = 0"));
    if (viewerAtInfinity)
        say(std::string("e fixed for every pixel: ") + (approx.constantEye && scene.camera.viewer == ViewerMode::Local
                                                            ? "local viewer treated as infinite (approximation)"
                                                            : "infinite viewer"));
    for (std::size_t i = 0; i < materials.size() && i < scene.objects.size(); ++i) {
        const MaterialPlan& m = materials[i];
        const std::string name = "'" + scene.objects[i].name + "'";
        if (!m.specular) {
            say("specular skipped for " + name + ": " +
                (model == LightingModel::Lambert                  ? std::string("the model is Lambert")
                 : term == Term::Ambient || term == Term::Diffuse ? std::string("the image shows no specular term")
                                                                  : std::string("r_s = 0")));
        } else if (m.scalarOnly) {
            say("object " + name + " shaded by core's scalar code: exponent above " +
                std::to_string(int(kMaxFloatExponent)));
        } else if (m.specularPower.method == PowerMethod::Integer) {
            std::ostringstream os;
            os << "specular power of " << name << ": integer exponent " << m.specularPower.exponent
               << ", repeated squaring";
            say(os.str());
        }
    }
    bool anySpot = false;
    for (const LightPlan& l : lights) {
        const Light& light = scene.lights[std::size_t(l.lightIndex)];
        std::string line = "light '" + light.name + "': " + std::string(toString(l.path));
        if (l.path == LightPath::Skipped) line += light.enabled ? " (delivers nothing)" : " (switched off)";
        if ((l.path == LightPath::Point || l.path == LightPath::Spot) && !l.attenuated) line += ", no attenuation";
        if (l.path == LightPath::Spot) anySpot = true;
        say(line);
    }
    if (!anySpot) say("no cone test: the scene has no spot light");
    if (cullTiles) say("lights that cannot reach a tile are skipped there");
    return lines;
}

}  // namespace lightlab::fast
