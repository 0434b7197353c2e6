// The scalar fallback of the fast path (scalar_fallback.hpp).
#include "scalar_fallback.hpp"

#include <algorithm>
#include <limits>

#include "lightlab/shade_explained.hpp"
#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab::fast {

namespace {

/// Calls body(k, pixel) for the span's k-th pixel.
template <class Body>
void forEachPixel(const HitBuffer& hits, const FastGeometry& geometry, const Span& span, Body&& body) {
    std::uint32_t k = 0;
    for (std::uint32_t r = 0; r < span.runCount; ++r) {
        const PixelRun& run = geometry.runs[span.firstRun + r];
        for (std::uint32_t t = 0; t < run.length; ++t, ++k) body(k, hits.pixels[run.imageIndex + t]);
    }
}

/// double to float, saturated: core's values beyond float's range (a 1e30 light on a colour of 1e30)
/// become the largest float, as core's float path saturates them, never ∞ (docs/numerics.md, "Overflow").
float saturatedFloat(double v) {
    constexpr double top = std::numeric_limits<float>::max();
    return float(std::clamp(v, -top, top));
}

Vec3 eyeFor(const Scene& scene, const ShadingPlan& plan, const Point3& x) {
    return plan.viewerAtInfinity ? plan.fixedEye : eyeDirection<double>(scene.camera, x);
}

}  // namespace

std::size_t addScalarLights(const Scene& scene, const ShadingPlan& plan, const HitBuffer& hits,
                            const FastGeometry& geometry, const Span& span, const std::vector<int>& lights, float* r,
                            float* g, float* b, const SpectralPalette* palette) {
    if (lights.empty()) return 0;
    const Material& material = scene.objects[std::size_t(span.object)].material;
    const bool specular = plan.materials[std::size_t(span.object)].specular;
    forEachPixel(hits, geometry, span, [&](std::uint32_t k, const PixelHit& px) {
        const Vec3 n = normalizeOr(px.normal, Vec3(0, 0, 1));
        const Vec3 e = eyeFor(scene, plan, px.position);
        Color sum(0, 0, 0);
        for (int j : lights) {
            const LightTermsT<double> terms = shadeOneLight<double>(scene, j, px.position, n, e, material);
            if (palette) {  // the geometric weights times the integrated colours (E34)
                if (plan.diffuse) sum += palette->diffuse(j, span.object) * terms.diffuse.r;
                if (specular) sum += palette->specular(j, span.object) * terms.specular.r;
                continue;
            }
            if (plan.diffuse) sum += terms.diffuse;
            if (specular) sum += terms.specular;
        }
        r[k] = saturatedFloat(double(r[k]) + sum.r);
        g[k] = saturatedFloat(double(g[k]) + sum.g);
        b[k] = saturatedFloat(double(b[k]) + sum.b);
    });
    return std::size_t(span.count) * lights.size();
}

std::size_t shadeSpanScalar(const Scene& scene, const ShadingPlan& plan, const HitBuffer& hits,
                            const FastGeometry& geometry, const Span& span, float* r, float* g, float* b,
                            const SpectralPalette* palette) {
    const Material& material = scene.objects[std::size_t(span.object)].material;
    forEachPixel(hits, geometry, span, [&](std::uint32_t k, const PixelHit& px) {
        const SurfacePointT<double> point{px.position, px.normal, material};
        const ShadeResult result = shadeExplainedWithEye(scene, point, eyeFor(scene, plan, px.position));
        const Color c = palette ? paletteTerm(*palette, result, span.object, plan.term) : termOf(result, plan.term);
        r[k] = saturatedFloat(c.r);
        g[k] = saturatedFloat(c.g);
        b[k] = saturatedFloat(c.b);
    });
    return std::size_t(span.count) * scene.lights.size();
}

}  // namespace lightlab::fast
