// Tile culling and the kernel's per-span view of the lights (span_setup.hpp).
#include "span_setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab::fast {

namespace {

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

/// The largest a·b for a in [aLo, aHi], b in [bLo, bHi] (interval arithmetic: a corner).
double maxProduct(double aLo, double aHi, double bLo, double bHi) {
    return std::max(std::max(aLo * bLo, aLo * bHi), std::max(aHi * bLo, aHi * bHi));
}

/// The largest n·L over the span, L = p − x for a light at p (x and n within the span's bounds).
double maxNDotToward(const Point3& p, const Span& span) {
    double most = 0;
    for (int i = 0; i < 3; ++i)
        most += maxProduct(span.normalMin[i], span.normalMax[i], p[i] - span.boundsMax[i], p[i] - span.boundsMin[i]);
    return most;
}

/// Nearest and farthest distance from p to the span's bounding box.
void distanceRange(const Point3& p, const Span& span, double& nearest, double& farthest) {
    const Vec3 closest = glm::clamp(p, span.boundsMin, span.boundsMax);
    nearest = glm::length(closest - p);
    Vec3 far;
    for (int i = 0; i < 3; ++i)
        far[i] = std::max(std::abs(span.boundsMin[i] - p[i]), std::abs(span.boundsMax[i] - p[i]));
    farthest = glm::length(far);
}

bool outsideCone(const SpotLight& s, const Span& span) {
    if (s.cutoffDeg >= 180) return false;
    const Vec3 axis = normalizeOr(s.axis, Vec3(0, 0, -1));
    // w = x − p ranges over the box; outside everywhere when max(axis·w) < cos Θ · |w| for every w.
    double maxAxisW = 0;
    for (int i = 0; i < 3; ++i)
        maxAxisW += maxProduct(axis[i], axis[i], span.boundsMin[i] - s.position[i], span.boundsMax[i] - s.position[i]);
    double nearest = 0, farthest = 0;
    distanceRange(s.position, span, nearest, farthest);
    const double cosCutoff = std::cos(s.cutoffDeg * std::numbers::pi / 180.0);
    // The margin keeps every pixel that double rounding could put inside (far below the 1e-6 in
    // cos α where float itself cannot decide).
    const double margin = 1e-9 * farthest;
    const double bound = cosCutoff >= 0 ? cosCutoff * nearest : cosCutoff * farthest;
    return maxAxisW < bound - margin;
}

/// The kernel's floats: a double rounded to the nearest float.
float toFloat(double v) { return float(v); }

/// The cone the general plan tests where the scene has none (a point light, a spot with a cutoff of
/// 180°): cos α ≥ −1.01 holds for every direction, even with float's rounding of cos α ≈ −1.
constexpr float kConeContainingEverything = -1.01f;

/// I ∘ r_d and I ∘ r_s, or a light's integrated colours on the span's object (E34).
struct LightColours {
    Color diffuse, specular;
};
LightColours lightColours(const Color& intensity, const Material& material, const SpectralPalette* palette, int light,
                          int object) {
    if (palette) return {palette->diffuse(light, object), palette->specular(light, object)};
    return {intensity * material.diffuse, intensity * material.specular};
}

void setColors(kernel::SpanLight& k, const LightColours& colours, const ShadingPlan& plan, const MaterialPlan& mp) {
    const Color diffuse = plan.diffuse ? colours.diffuse : Color(0, 0, 0);
    const Color specular = mp.specular ? colours.specular : Color(0, 0, 0);
    for (int c = 0; c < 3; ++c) {
        k.diffuseColor[c] = toFloat(diffuse[c]);
        k.specularColor[c] = toFloat(specular[c]);
    }
}

/// Half the diagonal of the span's bounding box: how far a stored position x − origin can be from 0.
double halfExtent(const Span& span) { return 0.5 * glm::length(span.boundsMax - span.boundsMin); }

/// The kernels compute L = (p − origin) − (x − origin) in float, which is off by about
/// 6e-8 · |x − origin|. Relative to |L| ≥ the nearest distance that stays below 1e-5 while the span
/// is at most this many times smaller than its distance to the light (or the eye). A span that is
/// not (a plane's tile near the horizon, with a light right next to its near end) gets core's scalar
/// code for that light, so that no image ever shows float's cancellation.
constexpr double kMaxExtentOverDistance = 100;

/// Whether the kernel's float formulas are accurate and stay in range for a light at p over this
/// span: the extent condition above, and the product d · den · 2d (d + L·e) the kernel divides by
/// must neither underflow nor overflow (a light almost on the surface, or 1e6 away with attenuation).
bool floatSafe(const Point3& p, const Attenuation& att, const Span& span) {
    double nearest = 0, farthest = 0;
    distanceRange(p, span, nearest, farthest);
    if (halfExtent(span) > kMaxExtentOverDistance * nearest) return false;
    auto den = [&](double d) { return std::max(att.constant + att.linear * d + att.quadratic * d * d, 1e-30); };
    const double smallestA = nearest * den(nearest), largestA = farthest * den(farthest);
    // d² itself must be a normal float too: below 1.2e-38 the kernels flush it to 0 (denormals off)
    // and d = 0 gave ∞ (found by fuzz_fast: a light 4e-23 from a point with subnormal coordinates).
    // d ≥ 1e-15 keeps d² ≥ 1e-30, and with it every product of the kernel's one division.
    return nearest >= 1e-15 && smallestA >= 1e-16 && largestA * 4 * farthest * farthest <= 1e36;
}

/// The most a light can deliver to a pixel, per unit of intensity: the attenuation's bound (1/kc with
/// kc > 0 and kl, kq ≥ 0, else core's cap of 1e30; 1 without attenuation). Spot and cosine factors are ≤ 1.
double attenuationBound(const Attenuation& att) {
    if (att.isNone()) return 1;
    return att.constant > 0 && att.linear >= 0 && att.quadratic >= 0 ? std::min(1 / att.constant, 1e30) : 1e30;
}

/// Sums beyond this would leave float's range (3.4e38) in the kernels, where ∞ · 0 = NaN. Such a
/// span goes to core's code, which saturates (docs/numerics.md, "Overflow"); scene files allow it
/// (a 1e30 light on a colour of 1e30).
constexpr double kMaxKernelSum = 1e37;

}  // namespace

kernel::Power kernelPower(const PowerPlan& plan, bool ofSquare) {
    kernel::Power k;
    k.method = plan.method;
    const double p = plan.exponent;
    switch (plan.method) {
        case PowerMethod::One: break;
        case PowerMethod::Integer:
            // (n·h)^q = ((n·h)²)^(q/2) for an even q, (√(n·h)²)^q for an odd one (E17).
            k.n = ofSquare && std::uint32_t(p) % 2 == 0 ? std::uint32_t(p) / 2 : std::uint32_t(p);
            k.sqrtOfBase = ofSquare && std::uint32_t(p) % 2 != 0;
            break;
        case PowerMethod::General:
        case PowerMethod::Polynomial: k.p = toFloat(ofSquare ? p / 2 : p); break;
        case PowerMethod::Schlick:
            k.schlickN = toFloat(p);
            k.sqrtOfBase = ofSquare;
            break;
    }
    return k;
}

void prepareFrameLights(const Scene& scene, const ShadingPlan& plan, FrameLights& frame) {
    frame.lights.clear();
    frame.scalarLights.clear();
    // The kernel reads the lights by path, in LightPath order.
    for (int path = 0; path < kKernelLightPaths; ++path) {
        for (const LightPlan& lp : plan.lights) {
            if (lp.path != LightPath(path)) continue;
            FrameLights::Entry e;
            e.path = lp.path;
            e.lightIndex = lp.lightIndex;
            kernel::SpanLight& kl = e.kernel;
            auto positional = [&](const Point3& position, const Attenuation& attenuation) {
                e.position = position;
                e.attenuation = attenuation;
                kl.attenuated = lp.attenuated;
                kl.kc = toFloat(attenuation.constant);
                kl.kl = toFloat(attenuation.linear);
                kl.kq = toFloat(attenuation.quadratic);
                kl.floorDenominator = attenuation.constant < 1e-30;
            };
            std::visit(
                Overloaded{
                    [&](const DirectionalLight& d) {
                        e.intensity = d.intensity;
                        e.direction = d.direction;
                        for (int c = 0; c < 3; ++c) {
                            kl.direction[c] = toFloat(d.direction[c]);
                            kl.h[c] = toFloat(lp.constantH[c]);
                        }
                        kl.lDotE = toFloat(glm::dot(d.direction, plan.fixedEye));
                    },
                    [&](const PointLight& p) {
                        e.intensity = p.intensity;
                        positional(p.position, p.attenuation);
                        // The general plan shades a point light as a spot (LightPath::Spot)
                        // whose cone every direction is in.
                        if (plan.general) {
                            kl.coneTest = true;
                            kl.cosCutoff = kConeContainingEverything;
                        }
                    },
                    [&](const SpotLight& s) {
                        e.intensity = s.intensity;
                        positional(s.position, s.attenuation);
                        e.cone = s;
                        const Vec3 axis = normalizeOr(s.axis, Vec3(0, 0, -1));
                        for (int c = 0; c < 3; ++c) kl.axis[c] = toFloat(axis[c]);
                        kl.coneTest = s.cutoffDeg < 180 || plan.general;
                        kl.cosCutoff = s.cutoffDeg < 180 ? toFloat(std::cos(s.cutoffDeg * std::numbers::pi / 180.0))
                                                         : kConeContainingEverything;
                        kl.spotPower = kernelPower(lp.spotPower, false);
                    },
                    [&](const auto&) {
                        throw std::logic_error("fast path: a goniometric or area light planned for the SIMD kernel");
                    },
                },
                scene.lights[std::size_t(lp.lightIndex)].source);
            frame.lights.push_back(e);
        }
    }
    for (const LightPlan& lp : plan.lights)
        if (lp.path == LightPath::Scalar) frame.scalarLights.push_back(lp.lightIndex);
}

void setupSpan(const Scene& scene, const ShadingPlan& plan, const FrameLights& frame, const Span& span, SpanWork& work,
               const SpectralPalette* palette) {
    work.lights.clear();
    work.scalarLights.clear();
    work.culled = 0;
    work.scalarOnly = false;
    work.kernel = kernel::SpanJob{};
    const Material& material = scene.objects[std::size_t(span.object)].material;
    const MaterialPlan& mp = plan.materials[std::size_t(span.object)];
    if (mp.scalarOnly) {
        work.scalarOnly = true;
        return;
    }
    kernel::SpanJob& k = work.kernel;
    k.eyeAtInfinity = plan.viewerAtInfinity;
    const Vec3 backward = scene.camera.backward();
    const Vec3 eye = plan.viewerAtInfinity ? plan.fixedEye : scene.camera.position - span.origin;
    if (!plan.viewerAtInfinity) {
        double nearest = 0, farthest = 0;
        distanceRange(scene.camera.position, span, nearest, farthest);
        // |eye − x|² would overflow float, or e would lose digits as L does (floatSafe).
        if (farthest > 1e15 || halfExtent(span) > kMaxExtentOverDistance * nearest) {
            work.scalarOnly = true;
            return;
        }
    }
    // r_d ∘ I_a (E10), or the object's integrated ambient colour (E34).
    const Color ambient = palette ? palette->ambient(span.object) : material.diffuse * scene.ambient;
    for (int c = 0; c < 3; ++c) {
        k.eye[c] = toFloat(eye[c]);
        k.fallbackEye[c] = toFloat(backward[c]);
        k.ambient[c] = plan.ambient ? toFloat(ambient[c]) : 0.0f;
    }
    k.specular = !mp.specular                         ? kernel::SpecularModel::None
                 : plan.model == LightingModel::Phong ? kernel::SpecularModel::Phong
                                                      : kernel::SpecularModel::BlinnPhong;
    k.specularPowerOfCos = kernelPower(mp.specularPower, false);
    k.specularPowerOfSquare = kernelPower(mp.specularPower, true);
    k.rsqrtNewton = plan.approx.rsqrtNewton;

    // The largest value any pixel's sum could reach in float: ambient plus, per light, I · (r_d + r_s)
    // times its attenuation bound; and the largest light colour I ∘ r the kernels hold.
    double largestSum = 0, largestColours = 0;
    for (int c = 0; c < 3; ++c) largestSum = std::max(largestSum, plan.ambient ? std::abs(ambient[c]) : 0.0);
    const double reflectance =
        std::max({material.diffuse.r + material.specular.r, material.diffuse.g + material.specular.g,
                  material.diffuse.b + material.specular.b});

    for (const FrameLights::Entry& e : frame.lights) {
        const bool directional = isDirectional(e.path);
        // Tile culling: the light provably delivers nothing to any pixel of the span (conservative,
        // in double): behind every surface point (max n·l ≤ 0 over the span's position and normal
        // bounds, E2), or, for a spot, outside its cone everywhere in the span's bounding box (E7).
        if (plan.cullTiles) {
            bool cannot = false;
            if (directional) {
                double most = 0;
                for (int i = 0; i < 3; ++i)
                    most += maxProduct(span.normalMin[i], span.normalMax[i], e.direction[i], e.direction[i]);
                cannot = most <= 0;
            } else {
                cannot = maxNDotToward(e.position, span) <= 0 || (e.cone && outsideCone(*e.cone, span));
            }
            if (cannot) {
                ++work.culled;
                continue;
            }
        }
        // The kernels hold I ∘ r_d and I ∘ r_s as floats before attenuating them: those must fit too.
        const LightColours lc = lightColours(e.intensity, material, palette, e.lightIndex, span.object);
        double colours = maxChannel(e.intensity) * reflectance;
        if (palette)  // integrated colours can be negative (outside sRGB's gamut)
            for (int c = 0; c < 3; ++c) colours = std::max(colours, std::abs(lc.diffuse[c]) + std::abs(lc.specular[c]));
        largestColours = std::max(largestColours, colours);
        largestSum += colours * (directional ? 1.0 : attenuationBound(e.attenuation));
        kernel::SpanLight& kl = work.lights.emplace_back(e.kernel);
        setColors(kl, lc, plan, mp);
        if (!directional) {
            for (int c = 0; c < 3; ++c) kl.position[c] = toFloat(e.position[c] - span.origin[c]);
            if (!floatSafe(e.position, e.attenuation, span)) {
                work.lights.pop_back();
                work.scalarLights.push_back(e.lightIndex);
                continue;
            }
        }
        ++k.lightCount[int(e.path)];
    }
    if (!(largestSum <= kMaxKernelSum &&
          largestColours <= kMaxKernelSum)) {  // float could overflow: core's code, which saturates
        work.lights.clear();
        work.scalarLights.clear();
        work.scalarOnly = true;
        return;
    }
    work.scalarLights.insert(work.scalarLights.end(), frame.scalarLights.begin(), frame.scalarLights.end());
    k.lights = work.lights.data();
}

}  // namespace lightlab::fast
