// The error measurement of docs/numerics.md ("Measured error"); see error_measurement.hpp.
//
// Every input is a float value (stored in double where core keeps double), so the float path and the
// double reference see exactly the same numbers and the difference is the float arithmetic alone.
#include "error_measurement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <random>
#include <sstream>

#include "lightlab/hit_buffer.hpp"
#include "lightlab/parallel.hpp"
#include "lightlab/render.hpp"
#include "lightlab/shade_explained.hpp"
#include "reference_long_double.hpp"

namespace stress {

using namespace lightlab;

const char* termName(Term t) {
    switch (t) {
        case Term::Diffuse: return "diffuse";
        case Term::Specular: return "specular";
        case Term::Spot: return "spot";
        case Term::Total: return "total";
    }
    return "?";
}

const char* exponentRangeName(ExponentRange r) {
    switch (r) {
        case ExponentRange::UpTo128: return "≤ 128";
        case ExponentRange::UpTo1e4: return "128 – 1e4";
        case ExponentRange::UpTo1e6: return "1e4 – 1e6";
    }
    return "?";
}

const char* boundaryName(Boundary b) {
    switch (b) {
        case Boundary::None: return "none";
        case Boundary::GrazingLight: return "|n·l| < 1e-6 (specular gate)";
        case Boundary::SpotConeEdge: return "|cos α − cos Θ| < 1e-6 (cone edge)";
        case Boundary::OppositeHalfVector: return "|l + e| < 1e-3 (h degenerate)";
        case Boundary::ZeroCosineTinyExponent: return "cosine < 1e-6 with exponent < 1";
    }
    return "?";
}

double ulpOfFloat(double reference) {
    const double a = std::abs(reference);
    if (!(a >= double(std::numeric_limits<float>::min()))) return std::ldexp(1.0, -149);
    return std::ldexp(1.0, std::ilogb(a) - 23);
}

double ulpOfDouble(double reference) {
    const double a = std::abs(reference);
    if (!(a >= std::numeric_limits<double>::min())) return std::ldexp(1.0, -1074);
    return std::ldexp(1.0, std::ilogb(a) - 52);
}

void ErrorStats::add(double got, double reference, double scale, double (*ulp)(double),
                     const std::function<std::string()>& describe) {
    ++values;
    const double absError = std::abs(got - reference);
    maxAbs = std::max(maxAbs, absError);
    auto note = [&](double extra) {
        char buf[160];
        std::snprintf(buf, sizeof buf, " [got %.9g, want %.17g, scale %.9g]", got, reference, extra);
        return describe() + buf;
    };
    if (std::abs(reference) >= kVisibleValue) {
        const double ulps = absError / ulp(reference);
        int bucket = 0;
        if (ulps >= 1) bucket = std::min(int(ulpHistogram.size()) - 1, 1 + std::ilogb(ulps));
        ++ulpHistogram[std::size_t(bucket)];
        if (ulps > maxUlp) {
            maxUlp = ulps;
            worstUlp = note(scale);
        }
        if (std::abs(reference) >= std::abs(scale) / 16) maxUlpWell = std::max(maxUlpWell, ulps);
    }
    const double scaleUlps = absError / ulp(std::max({std::abs(scale), std::abs(reference), kVisibleValue}));
    if (scaleUlps > maxScaleUlp) {
        maxScaleUlp = scaleUlps;
        worstScale = note(scale);
    }
}

void ErrorStats::merge(const ErrorStats& o) {
    values += o.values;
    maxAbs = std::max(maxAbs, o.maxAbs);
    maxUlpWell = std::max(maxUlpWell, o.maxUlpWell);
    if (o.maxUlp > maxUlp) {
        maxUlp = o.maxUlp;
        worstUlp = o.worstUlp;
    }
    if (o.maxScaleUlp > maxScaleUlp) {
        maxScaleUlp = o.maxScaleUlp;
        worstScale = o.worstScale;
    }
    for (std::size_t k = 0; k < ulpHistogram.size(); ++k) ulpHistogram[k] += o.ulpHistogram[k];
}

double ErrorStats::ulpQuantile(double q) const {
    std::uint64_t visible = 0;
    for (auto n : ulpHistogram) visible += n;
    if (visible == 0) return 0;
    const double target = q * double(visible);
    double seen = 0;
    for (std::size_t k = 0; k < ulpHistogram.size(); ++k) {
        seen += double(ulpHistogram[k]);
        if (seen >= target) return std::ldexp(1.0, int(k));  // the bucket's upper end
    }
    return maxUlp;
}

namespace {

/// One random input: a scene with one light, a surface point, an eye direction.
struct Sample {
    Vec3 x, n, e;
    Material material;
    double largestExponent = 0;
};

/// v rounded to the nearest float, kept as a double. Through a volatile float: GCC 12.2 at -O2 drops the
/// rounding of (double)(float)x when it vectorises two of them (docs/numerics.md, "A compiler bug"),
/// and then the float path and the double reference would not see the same inputs.
double floatValued(double v) {
    volatile float f = float(v);
    return f;
}
Vec3 floatValued(const Vec3& v) { return {floatValued(v.x), floatValued(v.y), floatValued(v.z)}; }

float uniform(std::mt19937_64& rng, float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }

/// A direction rounded to float (not exactly unit: that is part of the test).
Vec3 randomDirection(std::mt19937_64& rng) {
    std::normal_distribution<float> g;
    for (;;) {
        const glm::vec3 v(g(rng), g(rng), g(rng));
        const float len = glm::length(v);
        if (len > 1e-3f) return floatValued(Vec3(v / len));
    }
}

/// The unit direction d turned by `angle` radians in a random plane through it, rounded to float.
Vec3 perturbed(std::mt19937_64& rng, const Vec3& d, double angle) {
    const Vec3 u = glm::normalize(d);
    Vec3 side = glm::cross(u, randomDirection(rng));
    if (glm::length(side) < 1e-6) side = anyPerpendicular(u);
    side = glm::normalize(side);
    return floatValued(Vec3(std::cos(angle) * u + std::sin(angle) * side));
}

/// The exponents of the model: mostly what scenes use, then large ones, then the edge values.
double randomExponent(std::mt19937_64& rng) {
    const float pick = uniform(rng, 0, 1);
    if (pick < 0.6f) return uniform(rng, 0, 128);
    if (pick < 0.8f) return double(std::exp(uniform(rng, std::log(128.f), std::log(1e4f))));
    if (pick < 0.9f) return double(std::exp(uniform(rng, std::log(1e4f), std::log(1e6f))));
    static const float edges[] = {0.f, 1e-6f, 1.f, 1e4f, 1e6f};
    return double(edges[std::uniform_int_distribution<int>(0, 4)(rng)]);
}

Color randomColor(std::mt19937_64& rng, float hi) {
    return {uniform(rng, 0, hi), uniform(rng, 0, hi), uniform(rng, 0, hi)};
}

Attenuation randomAttenuation(std::mt19937_64& rng) {
    if (uniform(rng, 0, 1) < 0.5f) return {};
    // kc from 1/4 to 1: the values stay in the range scenes show (a light 0.1 away with kc = 1e-3 would
    // give 1000, whose ULPs say nothing new); the edge cases test kc = 0 apart.
    return {uniform(rng, 0, 1) < 0.5f ? 1.0 : double(uniform(rng, 0.25f, 1)), uniform(rng, 0, 1), uniform(rng, 0, 1)};
}

/// The angle from the peak at which a power cos^p θ has fallen to about e^(−k²/2): the "interesting" range.
double peakWidth(double exponent) { return exponent > 1 ? std::sqrt(1.0 / exponent) : 1.0; }

/// Draw a sample into `scene` (one light) and return the point. Half the samples aim the eye at the
/// specular peak and the spot at the point, so that large exponents are measured where they matter.
Sample drawSample(std::mt19937_64& rng, Scene& scene) {
    Sample s;
    s.x = floatValued(Vec3(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)));
    s.n = randomDirection(rng);
    if (uniform(rng, 0, 1) < 0.2f)
        s.n = floatValued(Vec3(s.n * double(std::exp(uniform(rng, -8, 8)))));  // unnormalised
    scene.model = uniform(rng, 0, 1) < 0.5f ? LightingModel::Phong : LightingModel::BlinnPhong;
    scene.ambient = randomColor(rng, 0.2f);
    s.material.diffuse = randomColor(rng, 1);
    s.material.specular = randomColor(rng, 1);
    s.material.shininess = randomExponent(rng);
    s.largestExponent = s.material.shininess;
    const Vec3 n = glm::normalize(s.n);
    // l: mostly in front of the surface
    Vec3 l = randomDirection(rng);
    if (glm::dot(l, n) < 0 && uniform(rng, 0, 1) < 0.8f) l = -l;
    const float distance = std::exp(uniform(rng, std::log(0.1f), std::log(100.f)));
    const Vec3 lightPosition = floatValued(Vec3(s.x + double(distance) * l));
    const bool aimed = uniform(rng, 0, 1) < 0.5f;
    const int type = std::uniform_int_distribution<int>(0, 2)(rng);
    // Each branch puts its light into the scene directly (a Light assembled field by field trips
    // GCC 12's -Wmaybe-uninitialized on the variant).
    if (type == 0) {
        DirectionalLight d;
        d.direction = floatValued(Vec3(l));
        d.intensity = randomColor(rng, 2);
        scene.lights.assign(1, Light{"measured", d, true, {}});
    } else if (type == 1) {
        PointLight p;
        p.position = lightPosition;
        p.intensity = randomColor(rng, 2);
        p.attenuation = randomAttenuation(rng);
        scene.lights.assign(1, Light{"measured", p, true, {}});
    } else {
        SpotLight sp;
        sp.position = lightPosition;
        sp.cutoffDeg = uniform(rng, 1, 180);
        sp.exponent = randomExponent(rng);
        s.largestExponent = std::max(s.largestExponent, sp.exponent);
        // The axis: near −l, within about the cone (or the falloff's width when that is narrower).
        const double cutoff = sp.cutoffDeg * 3.14159265358979323846 / 180;
        const double spread = aimed ? std::min(cutoff, 3 * peakWidth(sp.exponent)) : 1.3 * cutoff;
        sp.axis = glm::normalize(perturbed(rng, -l, std::min(3.14159, double(uniform(rng, 0, 1)) * spread)));
        sp.axis = floatValued(Vec3(sp.axis));
        sp.intensity = randomColor(rng, 2);
        sp.attenuation = randomAttenuation(rng);
        scene.lights.assign(1, Light{"measured", sp, true, {}});
    }
    // e: at the specular peak (aimed) or anywhere, mostly in front.
    const Vec3 mirror = 2 * glm::dot(n, glm::normalize(l)) * n - glm::normalize(l);
    if (aimed) {
        double width = peakWidth(s.material.shininess);
        if (scene.model == LightingModel::BlinnPhong) width *= 2;  // n·h = cos(θ/2) roughly
        s.e = perturbed(rng, mirror, std::min(3.0, double(uniform(rng, 0, 3)) * width));
    } else {
        s.e = randomDirection(rng);
        if (glm::dot(s.e, n) < 0 && uniform(rng, 0, 1) < 0.85f) s.e = -s.e;
    }
    return s;
}

ExponentRange rangeOf(double exponent) {
    if (exponent <= 128) return ExponentRange::UpTo128;
    if (exponent <= 1e4) return ExponentRange::UpTo1e4;
    return ExponentRange::UpTo1e6;
}

Boundary boundaryOf(const ReferenceTerms& ref, const Scene& scene, const Material& m) {
    if (std::abs(ref.nDotL) < 1e-6) return Boundary::GrazingLight;
    if (std::holds_alternative<SpotLight>(scene.lights[0].source) && std::abs(ref.cosAlphaMinusCosCutoff) < 1e-6)
        return Boundary::SpotConeEdge;
    if (scene.model == LightingModel::BlinnPhong && ref.lPlusELength < 1e-3) return Boundary::OppositeHalfVector;
    if (std::abs(ref.specularCosine) < 1e-6 && m.shininess < 1) return Boundary::ZeroCosineTinyExponent;
    if (const auto* spot = std::get_if<SpotLight>(&scene.lights[0].source))  // the same jump of x^n at cos α = 0
        if (spot->exponent < 1 && std::abs(ref.cosAlpha) < 1e-6) return Boundary::ZeroCosineTinyExponent;
    return Boundary::None;
}

std::string describeSample(const Scene& scene, const Sample& s) {
    std::ostringstream out;
    out.precision(9);
    auto v = [&](const Vec3& a) { out << "(" << a.x << ", " << a.y << ", " << a.z << ")"; };
    out << toString(scene.model) << "; ";
    const LightSource& kind = scene.lights[0].source;
    if (const auto* d = std::get_if<DirectionalLight>(&kind)) {
        out << "directional toward ";
        v(d->direction);
    } else if (const auto* p = std::get_if<PointLight>(&kind)) {
        out << "point at ";
        v(p->position);
        out << " attenuation [" << p->attenuation.constant << ", " << p->attenuation.linear << ", "
            << p->attenuation.quadratic << "]";
    } else if (const auto* sp = std::get_if<SpotLight>(&kind)) {
        out << "spot at ";
        v(sp->position);
        out << " axis ";
        v(sp->axis);
        out << " cutoff " << sp->cutoffDeg << " exponent " << sp->exponent;
    }
    out << "; x = ";
    v(s.x);
    out << ", n = ";
    v(s.n);
    out << ", e = ";
    v(s.e);
    out << ", shininess " << s.material.shininess;
    return out.str();
}

template <class Real> bool resultIsFinite(const ShadeResultT<Real>& r) {
    if (!isFinite(r.total) || !isFinite(r.ambient)) return false;
    for (const auto& t : r.lights)
        if (!isFinite(t.diffuse) || !isFinite(t.specular) || !isFinite(t.delivered) || !std::isfinite(t.spot))
            return false;
    return true;
}

/// The explained paths on one sample, into the table (thread-local part).
void measureExplained(const Scene& scene, const Sample& s, ErrorTable& table) {
    const SurfacePointT<float> pf{glm::vec3(s.x), glm::vec3(s.n), s.material};
    const SurfacePointT<double> pd{s.x, s.n, s.material};
    const ShadeResultF f = shadeExplainedWithEye(scene, pf, glm::vec3(s.e));
    const ShadeResult d = shadeExplainedWithEye(scene, pd, s.e);
    const ReferenceTerms ref = referenceShade(scene, s.x, s.n, s.e, s.material);
    ++table.samples;
    if (!resultIsFinite(f) || !resultIsFinite(d)) ++table.nonFiniteResults;
    const auto describe = [&] { return describeSample(scene, s); };
    const bool isSpot = std::holds_alternative<SpotLight>(scene.lights[0].source);
    const Boundary boundary = boundaryOf(ref, scene, s.material);
    const int range = int(rangeOf(s.largestExponent));
    // The scales of docs/numerics.md: each term with all its cosines 1.
    const LightTermsT<double>& t = d.lights[0];
    Color diffuseScale, specularScale, totalScale = d.ambient;
    for (int c = 0; c < 3; ++c) {
        diffuseScale[c] = t.delivered[c] * s.material.diffuse[c];
        specularScale[c] = t.delivered[c] * s.material.specular[c];
        totalScale[c] += diffuseScale[c] + specularScale[c];
    }
    if (boundary != Boundary::None) {
        ++table.boundarySamples[int(boundary)];
        for (int c = 0; c < 3; ++c) {
            table.floatAtBoundary[int(Term::Diffuse)].add(f.lights[0].diffuse[c], t.diffuse[c], diffuseScale[c],
                                                          ulpOfFloat, describe);
            table.floatAtBoundary[int(Term::Specular)].add(f.lights[0].specular[c], t.specular[c], specularScale[c],
                                                           ulpOfFloat, describe);
            table.floatAtBoundary[int(Term::Total)].add(f.total[c], d.total[c], totalScale[c], ulpOfFloat, describe);
        }
        if (isSpot) table.floatAtBoundary[int(Term::Spot)].add(f.lights[0].spot, t.spot, 1, ulpOfFloat, describe);
        return;
    }
    ++table.samplesPerRange[range];
    auto compare = [&](Term term, double got, double want, long double reference, double scale) {
        table.floatVsDouble[int(term)][range].add(got, want, scale, ulpOfFloat, describe);
        table.doubleVsLongDouble[int(term)][range].add(want, double(reference), scale, ulpOfDouble, describe);
    };
    for (int c = 0; c < 3; ++c) {
        compare(Term::Diffuse, f.lights[0].diffuse[c], t.diffuse[c], ref.diffuse.c[c], diffuseScale[c]);
        compare(Term::Specular, f.lights[0].specular[c], t.specular[c], ref.specular.c[c], specularScale[c]);
        compare(Term::Total, f.total[c], d.total[c], ref.total.c[c], totalScale[c]);
    }
    if (isSpot) compare(Term::Spot, f.lights[0].spot, t.spot, ref.spot, 1);
}

/// The fast path on a batch of pixels that share one light (it shades whole buffers): each pixel is a
/// random point with a random normal and its own material (one object per pixel).
void measureFastBatch(std::mt19937_64& rng, ErrorTable& table) {
    constexpr int kPixels = 256;
    Scene scene;
    Sample first = drawSample(rng, scene);
    scene.camera.position = floatValued(first.x + 6.0 * first.e);  // the eye of the first sample, 6 units away
    scene.camera.target = first.x;
    scene.camera.viewer = ViewerMode::Local;
    HitBuffer hits;
    hits.width = kPixels;
    hits.height = 1;
    hits.pixels.resize(kPixels);
    std::vector<Sample> samples(kPixels);
    scene.objects.resize(kPixels);
    const Light light = scene.lights[0];
    const LightingModel model = scene.model;
    for (int i = 0; i < kPixels; ++i) {
        Scene scratch;
        Sample s = drawSample(rng, scratch);     // its point, normal and material; the light stays the batch's
        s.n = floatValued(glm::normalize(s.n));  // the hit buffer holds unit normals
        if (uniform(rng, 0, 1) < 0.5f) {         // aim the normal at the specular peak for the camera
            const Vec3 l = tryNormalize(lightPositionOrDirection(light) - s.x).value_or(Vec3(0, 0, 1));
            const Vec3 lDir = isAtInfinity(light) ? glm::normalize(lightPositionOrDirection(light)) : l;
            const Vec3 e = glm::normalize(scene.camera.position - s.x);
            const Vec3 h = normalizeOr(lDir + e, s.n);
            s.n = floatValued(
                glm::normalize(perturbed(rng, h, double(uniform(rng, 0, 1)) * peakWidth(s.material.shininess))));
        }
        s.e = eyeDirection<double>(scene.camera, s.x);
        samples[std::size_t(i)] = s;
        scene.objects[std::size_t(i)].material = s.material;
        hits.pixels[std::size_t(i)] = {s.x, s.n, i};
    }
    scene.lights.assign(1, light);
    scene.model = model;
    double largest = 0;
    if (const auto* sp = std::get_if<SpotLight>(&light.source)) largest = sp->exponent;
    for (const lightlab::Term t : {lightlab::Term::Diffuse, lightlab::Term::Specular, lightlab::Term::Total}) {
        const RenderedImage image = renderImage(scene, hits, t, ShadingImpl::Fast);
        const Term ours = t == lightlab::Term::Diffuse    ? Term::Diffuse
                          : t == lightlab::Term::Specular ? Term::Specular
                                                          : Term::Total;
        for (int i = 0; i < kPixels; ++i) {
            const Sample& s = samples[std::size_t(i)];
            const ShadeResult d = shadeExplained(scene, SurfacePointT<double>{s.x, s.n, s.material});
            const ReferenceTerms ref = referenceShade(scene, s.x, s.n, d.e, s.material);
            const Color want = termOf(d, t), got = image.linear[std::size_t(i)];
            if (!isFinite(got)) ++table.nonFiniteResults;
            const auto describe = [&] { return describeSample(scene, s); };
            const Boundary boundary = boundaryOf(ref, scene, s.material);
            const int range = int(rangeOf(std::max(largest, s.material.shininess)));
            for (int c = 0; c < 3; ++c) {
                const double f = d.lights[0].delivered[c];
                const double scale = t == lightlab::Term::Diffuse ? f * s.material.diffuse[c]
                                     : t == lightlab::Term::Specular
                                         ? f * s.material.specular[c]
                                         : d.ambient[c] + f * (s.material.diffuse[c] + s.material.specular[c]);
                if (boundary != Boundary::None)
                    table.fastAtBoundary[int(ours)].add(got[c], want[c], scale, ulpOfFloat, describe);
                else
                    table.fastVsDouble[int(ours)][range].add(got[c], want[c], scale, ulpOfFloat, describe);
            }
        }
    }
}

/// The edge cases as explicit samples (docs/numerics.md, "Edge cases"), measured like the rest.
void measureEdgeCases(ErrorTable& table) {
    Scene scene;
    const double exponents[] = {0, 1e-6, 1, 1e4, 1e6};
    const Vec3 normals[] = {{0, 0, 1}, {0, 0, 1e-20}, {0, 0, 1e30}, {0, 0, 7}, {0, 0, 1e-40 * 1e10}, {1e-30, 0, 1e-30}};
    const double grazing[] = {1e-7, -1e-7, 1e-3, 0.5};
    for (double p : exponents) {
        for (const Vec3& n : normals) {
            for (double g : grazing) {
                for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
                    scene.model = model;
                    Sample s;
                    s.x = {0.25, -0.5, 0.125};
                    s.n = floatValued(Vec3(n));
                    s.material.diffuse = {0.75, 0.5, 0.25};
                    s.material.specular = {0.5, 0.5, 0.5};
                    s.material.shininess = p;
                    s.largestExponent = p;
                    const Vec3 nUnit = normalizeOr(s.n, Vec3(0, 0, 1));
                    DirectionalLight d;
                    d.direction = floatValued(Vec3(glm::normalize(Vec3(1, 0, 0) + g * nUnit)));
                    d.intensity = {1, 1, 1};
                    scene.lights.assign(1, Light{"edge", d, true, {}});
                    for (double eg : grazing) {
                        s.e = floatValued(
                            Vec3(glm::normalize(Vec3(-1, 0.0, 0) + eg * nUnit)));  // near the mirror direction
                        measureExplained(scene, s, table);
                        s.e = floatValued(Vec3(-d.direction + Vec3(0, 1e-7, 0)));  // l nearly opposite e
                        measureExplained(scene, s, table);
                    }
                }
            }
        }
    }
}

void mergeInto(ErrorTable& into, const ErrorTable& part) {
    into.samples += part.samples;
    into.nonFiniteResults += part.nonFiniteResults;
    for (int r = 0; r < kExponentRanges; ++r) into.samplesPerRange[r] += part.samplesPerRange[r];
    for (int b = 0; b < kBoundaries; ++b) into.boundarySamples[b] += part.boundarySamples[b];
    for (int t = 0; t < kTerms; ++t) {
        into.floatAtBoundary[t].merge(part.floatAtBoundary[t]);
        into.fastAtBoundary[t].merge(part.fastAtBoundary[t]);
        for (int r = 0; r < kExponentRanges; ++r) {
            into.floatVsDouble[t][r].merge(part.floatVsDouble[t][r]);
            into.doubleVsLongDouble[t][r].merge(part.doubleVsLongDouble[t][r]);
            into.fastVsDouble[t][r].merge(part.fastVsDouble[t][r]);
        }
    }
}

}  // namespace

ErrorTable measureErrors(const MeasureConfig& config) {
    const auto start = std::chrono::steady_clock::now();
    ErrorTable table;
    table.haveFast = config.fastPath && hasPixelShader(ShadingImpl::Fast);
    constexpr std::uint64_t kBlock = 4096;
    const std::uint64_t blocks = (config.samples + kBlock - 1) / kBlock;
    std::mutex mutex;
    parallelFor(
        std::size_t(blocks), 1,
        [&](std::size_t b0, std::size_t b1) {
            for (std::size_t b = b0; b < b1; ++b) {
                ErrorTable part;
                // One generator per block, seeded by its index: the same samples for any thread count.
                std::mt19937_64 rng(config.seed * 0x9E3779B97F4A7C15ull + b);
                Scene scene;
                const std::uint64_t n = std::min<std::uint64_t>(kBlock, config.samples - b * kBlock);
                for (std::uint64_t i = 0; i < n; ++i) {
                    const Sample s = drawSample(rng, scene);
                    measureExplained(scene, s, part);
                }
                if (table.haveFast) measureFastBatch(rng, part);  // 256 pixels per 4096 samples
                std::lock_guard lock(mutex);
                mergeInto(table, part);
            }
        },
        config.threads);
    ErrorTable edges;
    measureEdgeCases(edges);
    mergeInto(table, edges);
    table.haveFast = config.fastPath && hasPixelShader(ShadingImpl::Fast);
    table.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return table;
}

namespace {
std::string fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}
std::string sci(double v) { return v == 0 ? "0" : fmt("%.1e", v); }
std::string ulps(double v) { return v < 10 ? fmt("%.2g", v) : fmt("%.3g", v); }
}  // namespace

std::string toMarkdown(const ErrorTable& t, const MeasureConfig& config) {
    std::ostringstream out;
    out << "Measured by `lightlab_error_table --samples " << config.samples << " --seed " << config.seed
        << "`: " << t.samples << " samples (random plus edge cases) in " << fmt("%.0f", t.seconds) << " s; "
        << t.nonFiniteResults << " results with NaN or Inf.\n\n";
    auto section = [&](const char* title, const ErrorStats(&cells)[kTerms][kExponentRanges], bool withSpot) {
        out << "**" << title << "**\n\n"
            << "| term | exponents | values | max abs error | max ULP | ULP p99.9 | max ULP, cosines ≥ 1/16 | max "
               "error in ULPs of the scale |\n"
            << "|---|---|---:|---:|---:|---:|---:|---:|\n";
        for (int term = 0; term < kTerms; ++term) {
            if (!withSpot && Term(term) == Term::Spot) continue;
            for (int r = 0; r < kExponentRanges; ++r) {
                const ErrorStats& s = cells[term][r];
                if (s.values == 0) continue;
                out << "| " << termName(Term(term)) << " | " << exponentRangeName(ExponentRange(r)) << " | " << s.values
                    << " | " << sci(s.maxAbs) << " | " << ulps(s.maxUlp) << " | " << ulps(s.ulpQuantile(0.999)) << " | "
                    << ulps(s.maxUlpWell) << " | " << ulps(s.maxScaleUlp) << " |\n";
            }
        }
        out << "\n";
    };
    section("Float explained path against the double reference (ULPs of float)", t.floatVsDouble, true);
    if (t.haveFast) section("Fast path against the double reference (ULPs of float)", t.fastVsDouble, false);
    section("Cross-check: double reference against the independent long double evaluation (ULPs of double)",
            t.doubleVsLongDouble, true);
    out << "**Decision boundaries** (excluded above; float may take the other branch, so the error is up to the "
           "term itself)\n\n| boundary | samples |\n|---|---:|\n";
    for (int b = 1; b < kBoundaries; ++b) {
        std::string name = boundaryName(Boundary(b));  // its |x| bars would end the Markdown cell
        for (std::size_t at = name.find('|'); at != std::string::npos; at = name.find('|', at + 2))
            name.replace(at, 1, "\\|");
        out << "| " << name << " | " << t.boundarySamples[b] << " |\n";
    }
    out << "\n| term | float explained: max abs error | max ULP of the scale |"
        << (t.haveFast ? " fast: max abs error | max ULP of the scale |" : "") << "\n|---|---:|---:|"
        << (t.haveFast ? "---:|---:|" : "") << "\n";
    for (int term = 0; term < kTerms; ++term) {
        out << "| " << termName(Term(term)) << " | " << sci(t.floatAtBoundary[term].maxAbs) << " | "
            << ulps(t.floatAtBoundary[term].maxScaleUlp) << " |";
        if (t.haveFast) {
            if (Term(term) == Term::Spot)
                out << " – | – |";
            else
                out << " " << sci(t.fastAtBoundary[term].maxAbs) << " | " << ulps(t.fastAtBoundary[term].maxScaleUlp)
                    << " |";
        }
        out << "\n";
    }
    return out.str();
}

}  // namespace stress
