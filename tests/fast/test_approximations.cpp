// Each approximation of the fast path within its stated bound (lightlab/fast/approximation_bounds.hpp),
// and each one actually in effect (an approximation that changes nothing would be a stub).
// The power functions are tested as the kernels compute them, on every SIMD target; the images are
// compared with the double reference using bounds computed here, from the reference's own terms.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "agreement.hpp"
#include "kernel_interface.hpp"
#include "lightlab/fast/approximation_bounds.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"
#include "random_scenes.hpp"

using namespace lightlab;
using namespace lightlab::fast;
using namespace lightlab::fast::testing;

namespace {

/// x in (0, 1]: a logarithmic sweep down to 1e-6 and a fine linear one near 1 (where the highlights are).
std::vector<float> sweep() {
    std::vector<float> xs;
    for (int k = 0; k < 600; ++k) xs.push_back(float(std::pow(10.0, -6.0 * k / 600.0)));
    for (int k = 0; k < 1000; ++k) xs.push_back(float(1.0 - k * 1e-4));
    while (xs.size() % 16) xs.push_back(1.0f);
    return xs;
}

std::vector<float> evaluate(const std::string& target, const kernel::Power& power, const std::vector<float>& xs) {
    std::vector<float> out(xs.size());
    kernel::evaluatePower(kernel::chooseTarget(target), power, xs.data(), std::uint32_t(xs.size()), out.data());
    return out;
}

/// Schlick's maximal deviation, computed here independently on a fine grid (remembered per n).
double schlickDeviation(double n) {
    static std::map<double, double> known;
    if (auto it = known.find(n); it != known.end()) return it->second;
    double worst = 0;
    for (int k = 0; k <= 100000; ++k) {
        const double x = k / 100000.0;
        worst = std::max(worst, std::abs(std::pow(x, n) - x / (n - n * x + x)));
    }
    return known[n] = worst;
}

/// |a^q − b^q| for a, b in [0, 1] is at most q |a − b| (q ≥ 1) or |a − b|^q (q < 1).
double powerChangeBound(double q, double delta) {
    if (!(q > 0)) return 0;
    return q >= 1 ? q * delta : std::pow(delta, q);
}

/// The most an approximation may move one linear channel of one pixel, from the reference's terms.
double allowedChange(const Scene& scene, const ShadeResult& ref, const Material& m, const Approximations& approx,
                     int channel) {
    const double q = m.shininess;
    double bound = 0;
    for (const LightTermsT<double>& t : ref.lights) {
        const Light& light = scene.lights[std::size_t(t.lightIndex)];
        const double maxSpecular = t.delivered[channel] * m.specular[channel];  // f_j r_s: the factor is ≤ 1
        double spotRelative = 0;
        if (const auto* s = std::get_if<SpotLight>(&light.source); s && approx.polynomialPow && s->exponent > 0)
            spotRelative = polynomialPowRelativeError(s->exponent);
        bound += std::abs(t.diffuse[channel]) * spotRelative;
        if (scene.model == LightingModel::Lambert || !(t.nDotL > 0)) continue;
        double factorChange = 0;
        if (approx.polynomialPow && q > 0) factorChange += t.specularFactor * polynomialPowRelativeError(q);
        if (approx.schlickSpecular && q > 0) factorChange += schlickDeviation(q);
        if (approx.constantEye && scene.camera.viewer == ViewerMode::Local) {
            const Vec3 eFixed = scene.camera.backward();
            double delta = glm::length(ref.e - eFixed);  // Phong: |r·e − r·e'| ≤ |e − e'|
            if (scene.model == LightingModel::BlinnPhong)
                delta = glm::length(halfVector(t.l, ref.e, ref.n) - halfVector(t.l, eFixed, ref.n));
            factorChange += powerChangeBound(q, delta);
        }
        bound += maxSpecular * (factorChange + t.specularFactor * spotRelative);
    }
    return bound;
}

struct BoundCheck {
    double worstExcess = -1;  ///< max over pixels of (|Δ| − allowed) / (1 + |ref|); ≤ tolerance passes
    double maxChange = 0;     ///< the largest |fast approx − reference| seen (the approximation's effect)
    std::string where;
};

BoundCheck checkBound(const Scene& scene, const Renders& r, const Approximations& approx) {
    BoundCheck b;
    for (std::size_t i = 0; i < r.hits.pixels.size(); ++i) {
        const PixelHit& px = r.hits.pixels[i];
        if (!px.hit() || nearSpotConeEdge(scene, px)) continue;
        double largest = 0;
        for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(r.fast[i][c] - r.reference[i][c]));
        b.maxChange = std::max(b.maxChange, largest);
        if (largest < 1e-7) continue;  // nothing to explain
        const Material& m = scene.objects[std::size_t(px.object)].material;
        const ShadeResult ref = shadeExplained(scene, SurfacePointT<double>{px.position, px.normal, m});
        for (int c = 0; c < 3; ++c) {
            const double change = std::abs(r.fast[i][c] - r.reference[i][c]);
            const double excess =
                (change - allowedChange(scene, ref, m, approx, c)) / (1 + std::abs(r.reference[i][c]));
            if (excess > b.worstExcess) {
                b.worstExcess = excess;
                b.where = "pixel " + std::to_string(i) + " channel " + std::to_string(c) + ": reference " +
                          std::to_string(r.reference[i][c]) + ", fast " + std::to_string(r.fast[i][c]);
            }
        }
    }
    return b;
}

/// Float's own share, as for the exact variant (test_agreement.cpp).
constexpr double kFloatTolerance = 2e-4;

std::vector<std::pair<std::string, Scene>> testScenes() {
    std::vector<std::pair<std::string, Scene>> scenes;
    scenes.emplace_back("S1", loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json"));
    scenes.emplace_back("S1-fractional", loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1-fractional.json"));
    for (const auto& p : listPresets()) scenes.emplace_back(p.name, loadScene(p.path));
    SceneDice dice(99);
    for (int k = 0; k < 15; ++k) scenes.emplace_back("random " + std::to_string(k), dice.scene());
    return scenes;
}

}  // namespace

TEST_CASE("the kernels' integer powers are repeated squaring, accurate to float rounding", "[fast][approx][pow]") {
    const auto xs = sweep();
    for (const std::string& target : targetsToTest()) {
        for (std::uint32_t n : {1u, 2u, 3u, 7u, 16u, 20u, 32u, 187u, 1000u, 4096u}) {
            kernel::Power p;
            p.method = PowerMethod::Integer;
            p.n = n;
            const auto out = evaluate(target, p, xs);
            for (std::size_t i = 0; i < xs.size(); ++i) {
                const double exact = std::pow(double(xs[i]), double(n));
                if (exact < 1e-30) continue;
                INFO(target << ": " << xs[i] << "^" << n);
                // each squaring doubles the relative error of the base's rounding: ≤ 2 n ulps
                CHECK(std::abs(out[i] / exact - 1) <= 2.0 * n * 6e-8 + 1.2e-7);
            }
        }
    }
}

TEST_CASE("exp/log powers (fractional exponents, exact variant) are accurate to a few ulps times p ln x",
          "[fast][approx][pow]") {
    const auto xs = sweep();
    for (const std::string& target : targetsToTest()) {
        for (float p : {0.3f, 1.0f, 2.5f, 16.25f, 32.5f, 117.7f}) {
            kernel::Power power;
            power.method = PowerMethod::General;
            power.p = p;
            const auto out = evaluate(target, power, xs);
            for (std::size_t i = 0; i < xs.size(); ++i) {
                const double exact = std::pow(double(xs[i]), double(p));
                if (exact < 1e-30) continue;
                INFO(target << ": " << xs[i] << "^" << p);
                CHECK(std::abs(out[i] / exact - 1) <= 4e-7 * (1 + std::abs(p * std::log(double(xs[i])))));
            }
        }
    }
}

TEST_CASE("fast-pow: exp2/log2 polynomials within the stated relative error", "[fast][approx][pow]") {
    const auto xs = sweep();
    for (const std::string& target : targetsToTest()) {
        for (float p : {0.3f, 1.0f, 2.5f, 16.0f, 32.0f, 32.5f, 117.7f, 1000.0f}) {
            kernel::Power power;
            power.method = PowerMethod::Polynomial;
            power.p = p;
            const auto out = evaluate(target, power, xs);
            double worst = 0;
            for (std::size_t i = 0; i < xs.size(); ++i) {
                const double exact = std::pow(double(xs[i]), double(p));
                if (exact < 1e-30) continue;
                worst = std::max(worst, std::abs(out[i] / exact - 1));
            }
            INFO(target << ": p = " << p << ", worst relative error " << worst);
            CHECK(worst <= polynomialPowRelativeError(p));
            CHECK(worst > 1e-7);  // it is an approximation, not exp/log in disguise
        }
    }
}

TEST_CASE("Schlick's substitute is x / (n - n x + x), and its lobe differs from x^n by the stated amount",
          "[fast][approx][schlick]") {
    const auto xs = sweep();
    for (const std::string& target : targetsToTest()) {
        for (float n : {1.0f, 8.0f, 32.0f, 200.0f}) {
            kernel::Power power;
            power.method = PowerMethod::Schlick;
            power.schlickN = n;
            const auto out = evaluate(target, power, xs);
            for (std::size_t i = 0; i < xs.size(); ++i) {
                const double x = xs[i], expected = x / (n - n * x + x);
                INFO(target << ": n = " << n << ", x = " << x);
                // float's n − n x + x is off by about one ulp of n (it cancels near x = 1)
                CHECK(std::abs(out[i] - expected) <= 1.2e-7 * (n + 2) * expected + 1e-37);
            }
        }
    }
    // The stated deviation (a sampled maximum) matches this test's finer one, and is not small:
    // for n = 32 the two lobes differ by about a tenth at their worst.
    for (double n : {1.0, 8.0, 32.0, 200.0}) CHECK(schlickMaxDeviation(n) == Approx(schlickDeviation(n)).epsilon(1e-3));
    CHECK(schlickDeviation(1) < 1e-12);  // n = 1: the same function
    CHECK(schlickDeviation(32) > 0.05);
}

TEST_CASE("every approximation stays within its bound on S1, the presets and random scenes", "[fast][approx][images]") {
    const auto scenes = testScenes();
    for (const std::string& name : variantNames()) {
        if (name == "exact") continue;
        const Approximations approx = *parseVariant(name);
        double largestEffect = 0;
        for (const auto& [sceneName, scene] : scenes) {
            FastOptions options;
            options.approx = approx;
            const Renders r = render(scene, 64, 48, options);
            const BoundCheck b = checkBound(scene, r, approx);
            INFO(name << " on " << sceneName << ": worst " << b.where);
            CHECK(b.worstExcess <= kFloatTolerance);
            largestEffect = std::max(largestEffect, b.maxChange);
            if (approx.rsqrtNewton && !approx.polynomialPow) {
                // The estimate and its Newton steps keep the exact variant's promise.
                CHECK(compare(scene, r.hits, r.reference, r.fast).maxLevelDiff <= 1);
            }
        }
        INFO(name << ": largest change against the reference " << largestEffect);
        if (approx.schlickSpecular || approx.constantEye) CHECK(largestEffect > 1e-2);  // visibly a different image
        if (approx.polynomialPow) CHECK(largestEffect > 1e-6);
    }
}

TEST_CASE("rsqrt+Newton changes the arithmetic (not a renamed exact variant) on SIMD targets",
          "[fast][approx][rsqrt]") {
    const Scene s1 = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json");
    const HitBuffer hits = traceHitBuffer(s1, 128, 128);
    for (const std::string& target : targetsToTest()) {
        if (target == "emu128" || target == "scalar") continue;  // its "estimate" may be exact
        FastOptions exact, rsqrt;
        exact.simdTarget = rsqrt.simdTarget = target;
        rsqrt.approx.rsqrtNewton = true;
        FastRenderer a(exact), b(rsqrt);
        a.setGeometry(hits);
        b.setGeometry(hits);
        std::vector<Color> ca, cb;
        a.shadeLinear(s1, Term::Total, ca);
        b.shadeLinear(s1, Term::Total, cb);
        double differs = 0;
        for (std::size_t i = 0; i < ca.size(); ++i)
            for (int c = 0; c < 3; ++c) differs = std::max(differs, std::abs(ca[i][c] - cb[i][c]));
        INFO(target);
        CHECK(differs > 0);
        CHECK(differs < 1e-4);
    }
}
