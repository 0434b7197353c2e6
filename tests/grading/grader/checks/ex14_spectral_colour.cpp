// ex14 A spectrum and a reflectance to XYZ (the perfect white at Y = 100) and XYZ to linear sRGB.
// Reference: core's colorimetry (lightlab/spectral/colorimetry.hpp) on the case's own samples: a
// SampledObserver made of its x̄, ȳ, z̄ at λ_i = 380 + i Δλ, its sums (E28) and surfaceXyz (the
// normalisation, docs/spectral.md#normalisation), and linearSrgbFromXyz (E29, the matrix made from the
// IEC 61966-2-1 primaries and D65). A case whose samples are not that grid (a single band) is summed
// here in double, term by term as E28 writes it.
#include <algorithm>
#include <array>
#include <cmath>

#include <glm/common.hpp>

#include "all_checks.hpp"
#include "lightlab/spectral/blackbody.hpp"
#include "lightlab/spectral/colorimetry.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    int n = 0;
    double bandNm = 1;
    std::vector<double> light, reflectance, xBar, yBar, zBar;
    dvec3 xyzIn;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        n = u.integer();
        bandNm = u.scalar();
        for (std::vector<double>* v : {&light, &reflectance, &xBar, &yBar, &zBar})
            for (int i = 0; i < n; ++i) v->push_back(u.scalar());
        xyzIn = u.vec3();
    }
    /// Whether the samples are core's grid 380, 380 + Δλ, … 780 nm at one of its band widths.
    bool onCoreGrid() const {
        const bool coreBand = bandNm == 1 || bandNm == 5 || bandNm == 10 || bandNm == 20;
        return coreBand && n == int(std::lround(400.0 / bandNm)) + 1;
    }
};

/// The seven outputs: lightY, X, Y, Z, then R, G, B of xyzToLinearSrgb(xyzIn).
using Outputs = std::array<double, 7>;

/// The sums of E28 without Δλ and without k: Σ S ȳ, Σ r S x̄, Σ r S ȳ, Σ r S z̄, Σ ȳ.
struct RawSums {
    double light = 0, x = 0, y = 0, z = 0, yBarAlone = 0;
};
RawSums rawSums(const Input& in) {
    RawSums s;
    for (int i = 0; i < in.n; ++i) {
        const std::size_t k = std::size_t(i);
        const double rs = in.reflectance[k] * in.light[k];
        s.light += in.light[k] * in.yBar[k];
        s.x += rs * in.xBar[k];
        s.y += rs * in.yBar[k];
        s.z += rs * in.zBar[k];
        s.yBarAlone += in.yBar[k];
    }
    return s;
}

dvec3 coreSrgb(const dvec3& xyz) {
    const LinearRgb c = linearSrgbFromXyz({xyz.x, xyz.y, xyz.z});
    return {c.r, c.g, c.b};
}

Outputs pack(double lightY, const dvec3& xyz, const dvec3& rgb) {
    return {lightY, xyz.x, xyz.y, xyz.z, rgb.x, rgb.y, rgb.z};
}

Outputs reference(const Input& in) {
    double lightY = 0;
    dvec3 xyz(0);
    if (in.onCoreGrid()) {
        std::vector<double> nm;
        for (int i = 0; i < in.n; ++i) nm.push_back(380.0 + i * in.bandNm);
        const Spectrum light(nm, in.light), reflectance(nm, in.reflectance);
        const ColourMatchingFunctions cmf{Spectrum(nm, in.xBar), Spectrum(nm, in.yBar), Spectrum(nm, in.zBar)};
        const SampledObserver observer(cmf, bandWidthFromNm(in.bandNm, "bandNm"));
        lightY = observer.sums(light).Y;
        if (lightY > 0) {
            const Xyz c = surfaceXyz(reflectance, light, observer);
            xyz = {c.X, c.Y, c.Z};
        }
    } else {
        const RawSums s = rawSums(in);
        lightY = s.light * in.bandNm;
        if (lightY > 0) xyz = dvec3(s.x, s.y, s.z) * (100.0 * in.bandNm / lightY);
    }
    return pack(lightY, xyz, coreSrgb(in.xyzIn));
}

/// sRGB's transfer curve (IEC 61966-2-1), as a student applies it by mistake.
double srgbCurve(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

const char* const kNoNormalisation =
    "no normalisation by ∫ ȳ S dλ: multiply the sums by k = 100 / lightY, so that the perfect white under the "
    "light has Y = 100";
const char* const kWithoutBandWidth =
    "a sum without the band width: the integral ∫ ȳ S dλ is the sum Σ S(λ_i) ȳ(λ_i) Δλ, every term times Δλ = "
    "bandNm (in lightY, and in XYZ unless it cancels)";
const char* const kScaleOne =
    "XYZ on the scale white Y = 1: the perfect white under the light has Y = 100, k = 100 / ∫ ȳ S dλ";
const char* const kOwnY =
    "normalise by the light's ∫ ȳ S dλ, not by the surface's own Y: only a white surface has Y = 100";
const char* const kYBarAlone = "normalise by ∫ ȳ S dλ, the light's luminance, not by ∫ ȳ dλ alone";
const char* const kZeroLight =
    "a light without luminous power (lightY = 0) has no colour: return XYZ = (0, 0, 0) instead of dividing by 0";
const char* const kTransferCurve =
    "sRGB's transfer curve applied to linear values: xyzToLinearSrgb returns linear sRGB; the curve "
    "(1.055 v^(1/2.4) − 0.055, or a gamma v^(1/2.2)) belongs to the display step";
const char* const kTransposed =
    "the XYZ->RGB matrix transposed: R = 3.2406 X − 1.5372 Y − 0.4986 Z uses the matrix's first row, not its first "
    "column";
const char* const kNotDividedBy100 =
    "XYZ not divided by 100: the matrix takes XYZ on the scale white Y = 1, so D65's white (95.047, 100, 108.883) "
    "gives (1, 1, 1)";
const char* const kClamped =
    "linear sRGB is not clamped: colours outside the gamut have negative channels or channels above 1 (clamping "
    "belongs to the display step)";

std::vector<Misconception> misconceptions(const Input& in, const Outputs& ref) {
    const RawSums s = rawSums(in);
    const double d = in.bandNm;
    const dvec3 raw(s.x, s.y, s.z), rgb(ref[4], ref[5], ref[6]);
    const double lightY = ref[0];
    std::vector<Misconception> m;
    auto spectral = [&](const char* hint, double y, const dvec3& xyz) {
        const Outputs o = pack(y, xyz, rgb);
        m.push_back({hint, std::vector<double>(o.begin(), o.end())});
    };
    auto colour = [&](const char* hint, const dvec3& c) {
        const Outputs o = pack(lightY, {ref[1], ref[2], ref[3]}, c);
        m.push_back({hint, std::vector<double>(o.begin(), o.end())});
    };
    if (s.light > 0) {
        const dvec3 xyz = raw * (100.0 / s.light);
        spectral(kNoNormalisation, lightY, raw * d);
        spectral(kWithoutBandWidth, s.light, xyz);      // both sums without Δλ: only lightY shows it
        spectral(kWithoutBandWidth, lightY, xyz / d);   // Δλ in the normalising sum only
        spectral(kWithoutBandWidth, s.light, xyz * d);  // Δλ in the colour sums only
        spectral(kScaleOne, lightY, raw / s.light);
        if (s.y > 0) spectral(kOwnY, lightY, raw * (100.0 / s.y));
        if (s.yBarAlone > 0) spectral(kYBarAlone, lightY, raw * (100.0 / s.yBarAlone));
    } else {
        spectral(kZeroLight, 0, dvec3(std::nan("")));
    }
    const dvec3 c = in.xyzIn / 100.0;
    // The curve's slope (12.92 near 0, larger just above 0.0031308) magnifies the 4e-4 between the two
    // accepted matrices beyond the tolerance: the curve on either matrix's values.
    const dvec3 printed(3.2406 * c.x - 1.5372 * c.y - 0.4986 * c.z, -0.9689 * c.x + 1.8758 * c.y + 0.0415 * c.z,
                        0.0557 * c.x - 0.2040 * c.y + 1.0570 * c.z);
    for (const dvec3& v : {rgb, printed}) {
        colour(kTransferCurve, {srgbCurve(v.x), srgbCurve(v.y), srgbCurve(v.z)});
        colour(kTransferCurve, {std::pow(v.x, 1 / 2.2), std::pow(v.y, 1 / 2.2), std::pow(v.z, 1 / 2.2)});
    }
    // The transpose of E29's matrix, the matrix itself taken from core (the reference's own numbers).
    const Mat3 mat = xyzToLinearSrgbMatrix();
    dvec3 transposed;
    for (int i = 0; i < 3; ++i) transposed[i] = mat.m[0][i] * c.x + mat.m[1][i] * c.y + mat.m[2][i] * c.z;
    colour(kTransposed, transposed);
    colour(kNotDividedBy100, rgb * 100.0);
    colour(kClamped, glm::clamp(rgb, dvec3(0), dvec3(1)));
    return m;
}

std::string formatList(const std::vector<double>& v) {
    std::string s = "[";
    const std::size_t shown = std::min<std::size_t>(v.size(), 6);
    for (std::size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + formatScalar(v[i]);
    if (v.size() > shown) s += ", ... (" + std::to_string(v.size()) + " values)";
    return s + "]";
}

double blackbody(double nm, double kelvin) { return planckRelative(nm, kelvin); }
double gauss(double nm, double mu, double sigma) {
    const double t = (nm - mu) / sigma;
    return std::exp(-0.5 * t * t);
}
/// A reflectance rising from `low` to `high` around `edgeNm` (width in nm), like an orange or a red paint.
double edge(double nm, double low, double high, double edgeNm, double width) {
    return low + (high - low) / (1 + std::exp(-(nm - edgeNm) / width));
}

const dvec3 kD65White(95.047, 100, 108.883);

class SpectralColourChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex14"; }
    std::string generalHint() const override {
        return "lightY = Σ S ȳ Δλ; XYZ = 100 / lightY · Σ r S (x̄, ȳ, z̄) Δλ (0 when lightY = 0); "
               "sRGB = M · XYZ / 100 with M's rows (3.2406, −1.5372, −0.4986), (−0.9689, 1.8758, 0.0415), "
               "(0.0557, −0.2040, 1.0570), no transfer curve";
    }

    std::vector<Case> edgeCases() const override {
        const auto one = [](double) { return 1.0; };
        const auto orange = [](double nm) { return edge(nm, 0.08, 0.85, 580, 12); };
        const auto a = [](double nm) { return blackbody(nm, 2856); };
        const char* bandNote =
            "lightY is ∫ ȳ S dλ: summed at a band width Δλ, every term is S(λ_i) ȳ(λ_i) Δλ; XYZ is normalised by it";
        return {
            cases::spectralColour("equal-energy light on the perfect white, 5 nm", 5, one, one, kD65White,
                                  "the perfect white under any light has Y = 100; D65's white gives sRGB (1, 1, 1)"),
            cases::spectralColour(
                "no light", 10, [](double) { return 0.0; }, [](double) { return 0.5; }, {0, 0, 0},
                "a light without luminous power has no colour: lightY = 0 and XYZ = (0, 0, 0), never a NaN"),
            cases::spectralColourSamples("a single band", 10, {2}, {0.5}, {{0.5, 0.8, 0.1}}, {41.24, 21.26, 1.93},
                                         "one band: lightY = S ȳ Δλ, XYZ = 100 r (x̄, ȳ, z̄) / ȳ"),
            cases::spectralColour("light like A on an orange, 1 nm", 1, a, orange, {50, 40, 30}, bandNote),
            cases::spectralColour("light like A on an orange, 5 nm", 5, a, orange, {20, 30, 60}, bandNote),
            cases::spectralColour("light like A on an orange, 10 nm", 10, a, orange, {70, 50, 10}, bandNote),
            cases::spectralColour("light like A on an orange, 20 nm", 20, a, orange, {30, 20, 90}, bandNote),
            cases::spectralColour(
                "a black surface under daylight", 5, [](double nm) { return blackbody(nm, 6504); },
                [](double) { return 0.0; }, {0, 100, 0},
                "a black surface has XYZ (0, 0, 0); XYZ = (0, 100, 0) lies outside the sRGB gamut: negative channels"),
            cases::spectralColour(
                "a narrow-band light (530-570 nm only)", 5,
                [](double nm) { return nm >= 530 && nm <= 570 ? 1.0 : 0.0; }, orange, {200, 210, 230},
                "linear sRGB above 1 stays: no clamping, no transfer curve"),
            cases::spectralColour(
                "a very bright light (1000 times A)", 10, [](double nm) { return 1000 * blackbody(nm, 2856); },
                [](double nm) { return 0.2 + 0.6 * gauss(nm, 450, 30); }, {18, 19, 20},
                "XYZ does not depend on the light's scale: k = 100 / ∫ ȳ S dλ takes it out"),
            cases::spectralColour(
                "a line spectrum (fluorescent-like), 20 nm", 20,
                [](double nm) { return 0.3 + 4 * gauss(nm, 545, 3) + 3 * gauss(nm, 610, 3) + 2 * gauss(nm, 435, 3); },
                [](double nm) { return 0.1 + 0.8 * gauss(nm, 520, 40); }, {5, 10, 15}),
        };
    }

    Case randomCase(Random& random) const override {
        static constexpr double kBands[] = {1, 5, 10, 20};
        const double band = kBands[random.integer(0, 3)];
        std::function<double(double)> light;
        const double scale = random.uniform(0.2, 5);
        switch (random.integer(0, 2)) {
            case 0: {
                const double kelvin = random.uniform(2000, 10000);
                light = [=](double nm) { return scale * blackbody(nm, kelvin); };
                break;
            }
            case 1: {
                const double mu1 = random.uniform(420, 700), s1 = random.uniform(15, 80), base = random.uniform(0, 0.3);
                const double mu2 = random.uniform(420, 700), s2 = random.uniform(15, 80), w2 = random.uniform(0, 1);
                light = [=](double nm) { return scale * (base + gauss(nm, mu1, s1) + w2 * gauss(nm, mu2, s2)); };
                break;
            }
            default: {
                const double mu1 = random.uniform(420, 680), mu2 = random.uniform(420, 680),
                             base = random.uniform(0.05, 0.5);
                light = [=](double nm) { return scale * (base + 3 * gauss(nm, mu1, 3) + 2 * gauss(nm, mu2, 3)); };
            }
        }
        std::function<double(double)> reflectance;
        if (random.chance(0.5)) {
            const double low = random.uniform(0, 0.5), high = random.uniform(0.3, 1), at = random.uniform(420, 680),
                         width = random.uniform(5, 40) * (random.chance(0.5) ? 1 : -1);
            reflectance = [=](double nm) { return edge(nm, low, high, at, width); };
        } else {
            const double base = random.uniform(0, 0.3), mu = random.uniform(400, 700), sigma = random.uniform(20, 90),
                         height = random.uniform(0.1, 0.7);
            reflectance = [=](double nm) { return base + height * gauss(nm, mu, sigma); };
        }
        return cases::spectralColour("random", band, light, reflectance, random.color(0, 110));
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        const Outputs ref = reference(in);
        // Tolerances: every term of the sums is >= 0, so float's error is relative to the value
        // (n <= 401 terms: at most 401 · 6e-8 ≈ 2.4e-5 relative, 1e-4 allowed); the sRGB part allows IEC
        // 61966-2-1's printed four-decimal matrix, at most 4e-4 from the one made from the primaries.
        std::vector<double> tol;
        tol.push_back(1e-4 * std::abs(ref[0]) + 1e-30);
        for (int i = 1; i < 4; ++i) tol.push_back(1e-4 * std::abs(ref[std::size_t(i)]) + 1e-4);
        const double size = (std::abs(in.xyzIn.x) + std::abs(in.xyzIn.y) + std::abs(in.xyzIn.z)) / 100;
        for (int i = 4; i < 7; ++i) tol.push_back(5e-4 * size + floatTolerance(ref[std::size_t(i)], 1));
        return compareOutputs(
            std::vector<double>(ref.begin(), ref.end()), tol, got, [&] { return misconceptions(in, ref); },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        return "n = " + std::to_string(in.n) + " bands of " + formatScalar(in.bandNm) + " nm" +
               (in.onCoreGrid() ? " (380 to 780 nm)" : "") + ", light = " + formatList(in.light) +
               ", reflectance = " + formatList(in.reflectance) + ", xBar = " + formatList(in.xBar) +
               ", yBar = " + formatList(in.yBar) + ", zBar = " + formatList(in.zBar) + "; xyzToLinearSrgb of " +
               formatVec(in.xyzIn);
    }

    std::string describeOutput(const std::vector<double>& v) const override {
        if (v.size() != 7) return formatValues(v);
        return "lightY = " + formatScalar(v[0]) + ", XYZ = " + formatVec({v[1], v[2], v[3]}) +
               ", linear sRGB = " + formatVec({v[4], v[5], v[6]});
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeSpectralColourChecks() { return std::make_unique<SpectralColourChecks>(); }

}  // namespace lightlab::grading
