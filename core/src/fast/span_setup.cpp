// Tile culling and the kernel's per-span view of the lights (span_setup.hpp).
#include "span_setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

float f(double v) { return float(v); }

/// kernel::Light::cosCutoff values: no cone test at all, and a test that every direction passes
/// (cos α ≥ −1.01 holds even with float's rounding of cos α ≈ −1).
constexpr float kNoCone = -2.0f;
constexpr float kConeContainingEverything = -1.01f;

void setColors(kernel::Light& k, const Color& intensity, const ShadingPlan& plan, const MaterialPlan& mp,
               const Material& material) {
    const Color diffuse = plan.diffuse ? intensity * material.diffuse : Color(0, 0, 0);
    const Color specular = mp.specular ? intensity * material.specular : Color(0, 0, 0);
    for (int c = 0; c < 3; ++c) {
        k.diffuseColor[c] = f(diffuse[c]);
        k.specularColor[c] = f(specular[c]);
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

bool lightCannotReach(const Light& light, const Span& span) {
    return std::visit(Overloaded{
                          [&](const DirectionalLight& d) {
                              double most = 0;
                              for (int i = 0; i < 3; ++i)
                                  most += maxProduct(span.normalMin[i], span.normalMax[i], d.direction[i], d.direction[i]);
                              return most <= 0;  // behind every pixel: n·l ≤ 0
                          },
                          [&](const PointLight& p) { return maxNDotToward(p.position, span) <= 0; },
                          [&](const SpotLight& s) { return maxNDotToward(s.position, span) <= 0 || outsideCone(s, span); },
                          [&](const auto&) { return false; },
                      },
                      light.source);
}

kernel::Power kernelPower(const PowerPlan& plan, bool ofSquare) {
    kernel::Power k;
    const double p = plan.exponent;
    switch (plan.kind) {
        case PowerPlan::Kind::One:
            k.kind = kernel::PowerKind::One;
            break;
        case PowerPlan::Kind::Integer: {
            const auto n = std::uint32_t(p);
            if (!ofSquare) {
                k.kind = kernel::PowerKind::Integer;
                k.n = n;
            } else if (n % 2 == 0) {
                k.kind = kernel::PowerKind::Integer;  // (n·h)^q = ((n·h)²)^(q/2)
                k.n = n / 2;
            } else {
                k.kind = kernel::PowerKind::IntegerOfSqrt;
                k.n = n;
            }
            break;
        }
        case PowerPlan::Kind::General:
            k.kind = kernel::PowerKind::General;
            k.p = f(ofSquare ? p / 2 : p);
            break;
        case PowerPlan::Kind::Polynomial:
            k.kind = kernel::PowerKind::Polynomial;
            k.p = f(ofSquare ? p / 2 : p);
            break;
        case PowerPlan::Kind::Schlick:
            k.kind = kernel::PowerKind::Schlick;
            k.schlickN = f(p);
            k.sqrtBase = ofSquare ? 1 : 0;
            break;
    }
    return k;
}

void prepareFrameLights(const Scene& scene, const ShadingPlan& plan, FrameLights& frame) {
    frame.lights.clear();
    frame.scalarLights.clear();
    // The kernel reads the lights grouped by path, in this order.
    const LightPath order[] = {LightPath::DirectionalConstH, LightPath::Directional, LightPath::Point, LightPath::Spot};
    for (int group = 0; group < 4; ++group) {
        for (const LightPlan& lp : plan.lights) {
            if (lp.path != order[group]) continue;
            FrameLights::Entry e;
            e.group = group;
            e.lightIndex = lp.lightIndex;
            kernel::Light& kl = e.kernel;
            std::visit(Overloaded{
                           [&](const DirectionalLight& d) {
                               e.kind = FrameLights::Kind::Directional;
                               e.intensity = d.intensity;
                               e.direction = d.direction;
                               for (int c = 0; c < 3; ++c) {
                                   kl.position[c] = f(d.direction[c]);
                                   kl.h[c] = f(lp.constantH[c]);
                               }
                               kl.lDotE = f(glm::dot(d.direction, plan.fixedEye));
                           },
                           [&](const PointLight& p) {
                               e.kind = FrameLights::Kind::Point;
                               e.intensity = p.intensity;
                               e.position = p.position;
                               e.attenuation = p.attenuation;
                               kl.attenuated = lp.attenuated ? 1 : 0;
                               kl.kc = f(p.attenuation.constant);
                               kl.kl = f(p.attenuation.linear);
                               kl.kq = f(p.attenuation.quadratic);
                               kl.floorDenominator = p.attenuation.constant < 1e-30 ? 1 : 0;
                               // The general plan tests a cone even here: one that every direction is in.
                               if (plan.general) kl.cosCutoff = kConeContainingEverything;
                           },
                           [&](const SpotLight& s) {
                               e.kind = FrameLights::Kind::Spot;
                               e.intensity = s.intensity;
                               e.position = s.position;
                               e.attenuation = s.attenuation;
                               e.spot = s;
                               const Vec3 axis = normalizeOr(s.axis, Vec3(0, 0, -1));
                               for (int c = 0; c < 3; ++c) kl.axis[c] = f(axis[c]);
                               kl.attenuated = lp.attenuated ? 1 : 0;
                               kl.kc = f(s.attenuation.constant);
                               kl.kl = f(s.attenuation.linear);
                               kl.kq = f(s.attenuation.quadratic);
                               kl.floorDenominator = s.attenuation.constant < 1e-30 ? 1 : 0;
                               kl.cosCutoff = s.cutoffDeg < 180 ? f(std::cos(s.cutoffDeg * std::numbers::pi / 180.0))
                                              : plan.general ? kConeContainingEverything
                                                             : kNoCone;
                               kl.spotPower = kernelPower(lp.spotPower, false);
                           },
                           [&](const auto&) { e.kind = FrameLights::Kind::Scalar; },
                       },
                       scene.lights[std::size_t(lp.lightIndex)].source);
            frame.lights.push_back(e);
        }
    }
    for (const LightPlan& lp : plan.lights)
        if (lp.path == LightPath::Scalar) frame.scalarLights.push_back(lp.lightIndex);
}

void setupSpan(const Scene& scene, const ShadingPlan& plan, const FrameLights& frame, const Span& span, SpanWork& work) {
    work.lights.clear();
    work.scalarLights.clear();
    work.culled = 0;
    work.scalarOnly = false;
    work.kernel = kernel::Span{};
    const Material& material = scene.objects[std::size_t(span.object)].material;
    const MaterialPlan& mp = plan.materials[std::size_t(span.object)];
    if (mp.scalarOnly) {
        work.scalarOnly = true;
        return;
    }
    kernel::Span& k = work.kernel;
    k.eyeAtInfinity = plan.viewerAtInfinity ? 1 : 0;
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
    for (int c = 0; c < 3; ++c) {
        k.eye[c] = f(eye[c]);
        k.fallbackEye[c] = f(backward[c]);
        k.ambient[c] = plan.ambient ? f(material.diffuse[c] * scene.ambient[c]) : 0.0f;
    }
    k.specular = !mp.specular                                  ? kernel::SpecularModel::None
                 : plan.model == LightingModel::Phong ? kernel::SpecularModel::Phong
                                                      : kernel::SpecularModel::BlinnPhong;
    k.specularPowerOfCos = kernelPower(mp.specularPower, false);
    k.specularPowerOfSquare = kernelPower(mp.specularPower, true);
    k.rsqrtNewton = plan.approx.rsqrtNewton ? 1 : 0;

    // The largest value any pixel's sum could reach in float: ambient plus, per light, I · (r_d + r_s)
    // times its attenuation bound; and the largest light colour I ∘ r the kernels hold.
    double largestSum = 0, largestColours = 0;
    for (int c = 0; c < 3; ++c) largestSum = std::max(largestSum, plan.ambient ? material.diffuse[c] * scene.ambient[c] : 0.0);
    const double reflectance = std::max({material.diffuse.r + material.specular.r, material.diffuse.g + material.specular.g,
                                         material.diffuse.b + material.specular.b});

    std::int32_t* counts[] = {&k.directionalConstH, &k.directional, &k.point, &k.spot};
    for (const FrameLights::Entry& e : frame.lights) {
        if (e.kind == FrameLights::Kind::Scalar) {
            work.scalarLights.push_back(e.lightIndex);
            continue;
        }
        // Tile culling (lightCannotReach, with the frame's prepared light).
        if (plan.cullTiles) {
            bool cannot = false;
            if (e.kind == FrameLights::Kind::Directional) {
                double most = 0;
                for (int i = 0; i < 3; ++i)
                    most += maxProduct(span.normalMin[i], span.normalMax[i], e.direction[i], e.direction[i]);
                cannot = most <= 0;  // behind every pixel: n·l ≤ 0
            } else {
                cannot = maxNDotToward(e.position, span) <= 0 || (e.kind == FrameLights::Kind::Spot && outsideCone(e.spot, span));
            }
            if (cannot) {
                ++work.culled;
                continue;
            }
        }
        // The kernels hold I ∘ r_d and I ∘ r_s as floats before attenuating them: those must fit too.
        const double colours = maxChannel(e.intensity) * reflectance;
        largestColours = std::max(largestColours, colours);
        largestSum += colours * (e.kind == FrameLights::Kind::Directional ? 1.0 : attenuationBound(e.attenuation));
        kernel::Light& kl = work.lights.emplace_back(e.kernel);
        setColors(kl, e.intensity, plan, mp, material);
        if (e.kind != FrameLights::Kind::Directional) {
            for (int c = 0; c < 3; ++c) kl.position[c] = f(e.position[c] - span.origin[c]);
            if (!floatSafe(e.position, e.attenuation, span)) {
                work.lights.pop_back();
                work.scalarLights.push_back(e.lightIndex);
                continue;
            }
        }
        ++*counts[e.group];
    }
    if (!(largestSum <= kMaxKernelSum && largestColours <= kMaxKernelSum)) {  // float could overflow: core's code, which saturates
        work.lights.clear();
        work.scalarLights.clear();
        work.scalarOnly = true;
        return;
    }
    work.scalarLights.insert(work.scalarLights.end(), frame.scalarLights.begin(), frame.scalarLights.end());
    k.lights = work.lights.data();
}

}  // namespace lightlab::fast
