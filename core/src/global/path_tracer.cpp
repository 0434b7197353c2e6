// Diffuse interreflection by path tracing (docs/global.md): cosine-weighted bounces (E38), Russian
// roulette after a fixed depth (E38), direct light at every vertex with shadows (E35-E37).
#include "path_tracer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lightlab/global/visibility.hpp"
#include "lightlab/shade_explained.hpp"

namespace lightlab::global::detail {

namespace {

/// A path never gets longer than this, whatever roulette draws: with a survival probability of at
/// most 0.95 (E38) the chance of reaching it is below 0.95^10000 ≈ 1e-223, so the cut adds no
/// measurable bias and bounds the work of one path.
constexpr int kPathLengthCap = 10000;
/// The highest survival probability of Russian roulette (E38): also a white (r_d = 1) surface ends
/// its paths, so that every path terminates.
constexpr double kMaxSurvival = 0.95;

bool isSampledPerPath(const Light& light) { return light.enabled && std::holds_alternative<AreaLight>(light.source); }

/// A direction about the unit normal n with density cos θ / π (Malley's method: a uniform point of
/// the unit disk lifted onto the hemisphere), the importance sampling of E38.
Vec3 cosineWeightedDirection(const Vec3& n, SampleSequence& random) {
    const double u1 = random.next(), u2 = random.next();
    const double r = std::sqrt(u1), phi = 2 * std::numbers::pi * u2;
    const Vec3 t = anyPerpendicular(n), b = glm::cross(n, t);
    const double z = std::sqrt(std::max(0.0, 1 - u1));
    return normalizeOr(r * std::cos(phi) * t + r * std::sin(phi) * b + z * n, n);
}

/// Σ_j V_j diffuse_j and Σ_j V_j specular_j of the local terms (E37), summed like the local model's
/// diffuseSum and specularSum; V_j from `fixed` where it is ≥ 0, else sampled. Lights that add
/// nothing here are not tested unless `visibility` asks for every V_j.
struct ShadowedTerms {
    Color diffuse, specular;
};
ShadowedTerms shadowedDirect(const Scene& scene, const GlobalSettings& settings, int areaSamples,
                             const ShadeResult& local, const Point3& x, const Vec3& n, const std::vector<double>* fixed,
                             SampleSequence& random, std::vector<double>* visibility) {
    ShadowedTerms sum;
    if (visibility) visibility->assign(local.lights.size(), 1.0);
    for (std::size_t j = 0; j < local.lights.size(); ++j) {
        const LightTermsT<double>& terms = local.lights[j];
        double v = 1;
        if (settings.shadows) {
            if (fixed && (*fixed)[j] >= 0)
                v = (*fixed)[j];
            else if (!isBlack(terms.diffuse) || !isBlack(terms.specular) || visibility)
                v = lightVisibility(scene, int(j), x, n, areaSamples, random);
        }
        if (visibility) (*visibility)[j] = v;
        sum.diffuse = saturateOverflow(sum.diffuse + terms.diffuse * v);
        sum.specular = saturateOverflow(sum.specular + terms.specular * v);
    }
    return sum;
}

/// The radiance the surface at `hit` sends back along the ray without its own indirect part:
/// L_e + Σ_j V_j (diffuse_j + specular_j) with e = −direction (E37, E40).
Color emittedAndDirect(const Scene& scene, const GlobalSettings& settings, const PixelHit& s, const Vec3& direction,
                       SampleSequence& random) {
    const SurfacePointT<double> point{s.position, s.normal, scene.objects[std::size_t(s.object)].material};
    const ShadeResult local = shadeExplainedWithEye(scene, point, Vec3(-direction));
    // One point per area light: a single jittered point is already an unbiased estimate of E36's
    // fraction, and the path's other random numbers average it over the passes.
    const ShadowedTerms direct =
        shadowedDirect(scene, settings, 1, local, s.position, local.n, nullptr, random, nullptr);
    return settings.surfaceEmission + direct.diffuse + direct.specular;
}

/// r_d ∘ the light arriving at x from other surfaces (E38): a cosine-weighted path, each vertex adding
/// what it emits and reflects directly, weighted by the product of the reflectances before it.
Color indirectAt(const Scene& scene, const GlobalSettings& settings, const Point3& x, const Vec3& n,
                 const Material& material, SampleSequence& random) {
    Color result, throughput = material.diffuse;
    Point3 position = x;
    Vec3 normal = n;
    Color leaving = material.diffuse;  // r_d of the surface the next segment leaves
    const int limit = settings.bounces == kUnlimitedBounces ? kPathLengthCap : settings.bounces;
    for (int segment = 1; segment <= limit; ++segment) {
        if (segment > settings.rouletteAfter) {
            const double survival = std::min(kMaxSurvival, maxChannel(leaving));
            if (!(survival > 0) || random.next() >= survival) break;
            throughput = throughput / survival;
        }
        if (isBlack(throughput)) break;
        const Vec3 direction = cosineWeightedDirection(normal, random);
        const Ray ray{offsetOrigin(position, normal, direction), direction};
        const PixelHit s = traceRay(scene, ray);
        if (!s.hit()) break;  // nothing arrives from where no object is (docs/global.md#conventions)
        result += throughput * emittedAndDirect(scene, settings, s, direction, random);
        leaving = scene.objects[std::size_t(s.object)].material.diffuse;
        throughput = throughput * leaving;
        position = s.position;
        normal = s.normal;
    }
    return result;
}

}  // namespace

PixelContext preparePixel(const Scene& scene, const GlobalSettings& settings, const PixelHit& px) {
    PixelContext c;
    if (!px.hit()) return c;
    c.hit = true;
    c.x = px.position;
    c.material = &scene.objects[std::size_t(px.object)].material;
    c.local = shadeExplained(scene, SurfacePointT<double>{px.position, px.normal, *c.material});
    c.n = c.local.n;
    c.fixedVisibility.assign(scene.lights.size(), 1.0);
    SampleSequence unused(0);  // a shadow ray toward a point draws no random numbers
    for (std::size_t j = 0; j < scene.lights.size(); ++j) {
        if (!settings.shadows) continue;
        c.fixedVisibility[j] = isSampledPerPath(scene.lights[j])
                                   ? -1.0
                                   : lightVisibility(scene, int(j), c.x, c.n, settings.areaShadowSamples, unused);
    }
    return c;
}

PathSample samplePath(const Scene& scene, const GlobalSettings& settings, const PixelContext& c, SampleSequence& random,
                      std::vector<double>* visibility) {
    PathSample p;
    if (!c.hit) return p;
    const ShadowedTerms direct = shadowedDirect(scene, settings, settings.areaShadowSamples, c.local, c.x, c.n,
                                                &c.fixedVisibility, random, visibility);
    p.diffuseShadowed = direct.diffuse;
    p.specularShadowed = direct.specular;
    p.directShadowed = direct.diffuse + direct.specular;
    if (settings.hasBounces()) p.indirect = indirectAt(scene, settings, c.x, c.n, *c.material, random);
    return p;
}

Color pathValue(const GlobalSettings& settings, const PixelContext& c, const PathSample& p) {
    Color value = settings.ambient ? saturateOverflow(c.local.ambient + p.diffuseShadowed) : p.diffuseShadowed;
    value = saturateOverflow(value + p.specularShadowed);
    if (!isBlack(settings.surfaceEmission)) value += settings.surfaceEmission;
    if (!isBlack(p.indirect)) value += p.indirect;
    return value;
}

double standardErrorOfMean(double sum, double sumSquares, double n) {
    if (n < 2) return 0;
    const double m = sum / n;
    return std::sqrt(std::max(0.0, (sumSquares - n * m * m) / (n - 1)) / n);
}

std::uint64_t pixelPassSeed(std::uint64_t seed, int x, int y, int pass) {
    // Each coordinate scrambled into the next, so that neighbouring pixels and passes get unrelated
    // sequences.
    std::uint64_t h = splitMix64(seed + 0x9E3779B97F4A7C15ull);
    h = splitMix64(h ^ std::uint64_t(std::uint32_t(x)));
    h = splitMix64(h ^ (std::uint64_t(std::uint32_t(y)) << 1));
    h = splitMix64(h ^ (std::uint64_t(std::uint32_t(pass)) << 2));
    return h;
}

}  // namespace lightlab::global::detail
