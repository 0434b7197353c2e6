// The error of the float paths against the double reference, held to bounds derived from the table in
// docs/numerics.md ("Measured error"), which lightlab_error_table measured over 10^7 samples. The test
// runs the same measurement on the first LIGHTLAB_STRESS_SAMPLES samples (default 2^17): the samples are
// drawn per block from the block's index, so these are exactly the table's first samples and the
// table's maxima bound them; the bounds below are the table's figures with a margin of 2 (4 for the
// fast path, which is still being tuned). The 99.9% quantiles are checked from 2^17 samples up. An unstable formula coming back breaks them: pow of a dot
// product for cos^p (p·ε instead of √(2p)·ε: 60× the error at p = 1e6), 1 − cos for the cone, an
// unguarded normalize (NaN counted in nonFiniteResults).
#include <catch2/catch.hpp>

#include <cstdlib>

#include "error_measurement.hpp"
#include "fast_path_hook.hpp"

using namespace stress;

namespace {

/// Upper bounds of one cell: the largest error in ULPs of the term's scale, and the 99.9% quantile of
/// the ULP error of visible values.
struct Bound {
    double scaleUlp, ulpP999;
};

// [term][exponent range]: diffuse, specular, spot, total × (≤ 128, 128 – 1e4, 1e4 – 1e6), each
// {max error in ULPs of the scale, ULP p99.9} as docs/numerics.md gives them (10^7 samples, seed
// 20240601), times the margin.
constexpr Bound kFloatExplained[kTerms][kExponentRanges] = {
    {{2 * 207, 2 * 128}, {2 * 327, 2 * 128}, {2 * 3420, 2 * 2048}},     // diffuse
    {{2 * 502, 2 * 128}, {2 * 4080, 2 * 1024}, {2 * 84200, 2 * 8192}},  // specular
    {{2 * 10.8, 2 * 32}, {2 * 50.4, 2 * 256}, {2 * 533, 2 * 2048}},     // spot
    {{2 * 369, 2 * 32}, {2 * 2330, 2 * 128}, {2 * 84200, 2 * 2048}},    // total
};
// The double reference against the independent long double evaluation, in ULPs of double.
constexpr Bound kDoubleReference[kTerms][kExponentRanges] = {
    {{2 * 280, 2 * 128}, {2 * 334, 2 * 128}, {2 * 3080, 2 * 2048}},
    {{2 * 1180, 2 * 128}, {2 * 4820, 2 * 1024}, {2 * 321000, 2 * 8192}},
    {{2 * 9, 2 * 32}, {2 * 45, 2 * 256}, {2 * 942, 2 * 2048}},
    {{2 * 614, 2 * 32}, {2 * 3640, 2 * 128}, {2 * 321000, 2 * 2048}},
};
// The fast path (exact variant), times 4. Spot is not a separate output of the fast path.
constexpr Bound kFast[kTerms][kExponentRanges] = {
    {{4 * 336, 4 * 256}, {4 * 7810, 4 * 4096}, {4 * 3850, 4 * 1024}},
    {{4 * 1570, 4 * 512}, {4 * 26900, 4 * 16384}, {4 * 0.5, 4 * 1}},
    {{0, 0}, {0, 0}, {0, 0}},
    {{4 * 989, 4 * 256}, {4 * 14300, 4 * 4096}, {4 * 0.99, 4 * 1}},
};

std::uint64_t sampleCount() {
    if (const char* env = std::getenv("LIGHTLAB_STRESS_SAMPLES")) return std::strtoull(env, nullptr, 10);
    return 1u << 17;
}

/// The maxima of a subset are bounded by the table's; a quantile is not (with few random samples the
/// fixed edge cases weigh more), so the p99.9 bounds hold from the default sample count up.
constexpr std::uint64_t kQuantileSamples = 1u << 17;

void requireWithin(const ErrorStats (&cells)[kTerms][kExponentRanges], const Bound (&bounds)[kTerms][kExponentRanges],
                   const char* path, bool withSpot) {
    const bool quantiles = sampleCount() >= kQuantileSamples;
    for (int t = 0; t < kTerms; ++t) {
        if (!withSpot && Term(t) == Term::Spot) continue;
        for (int r = 0; r < kExponentRanges; ++r) {
            const ErrorStats& s = cells[t][r];
            INFO(path << " " << termName(Term(t)) << ", exponents " << exponentRangeName(ExponentRange(r)) << ": "
                      << s.values << " values; worst in ULPs of the scale: " << s.worstScale
                      << "; worst ULP: " << s.worstUlp);
            CHECK(s.values > 0);
            CHECK(s.maxScaleUlp <= bounds[t][r].scaleUlp);
            if (quantiles) CHECK(s.ulpQuantile(0.999) <= bounds[t][r].ulpP999);
        }
    }
}

}  // namespace

TEST_CASE("float explained path and double reference: error within the measured bounds", "[stress][accuracy]") {
    MeasureConfig config;
    config.samples = sampleCount();
    config.fastPath = false;
    const ErrorTable table = measureErrors(config);
    REQUIRE(table.nonFiniteResults == 0);
    requireWithin(table.floatVsDouble, kFloatExplained, "float", true);
    // The cross-check: if the double reference were wrong, an independent long double evaluation of the
    // same formulas would disagree far beyond double's rounding.
    requireWithin(table.doubleVsLongDouble, kDoubleReference, "double", true);
}

TEST_CASE("fast path: error within the measured bounds", "[stress][accuracy][fast]") {
    enableFastPathIfBuilt();
    if (!hasPixelShader(lightlab::ShadingImpl::Fast)) {
        WARN("the fast path is not built into this program: nothing to measure");
        return;
    }
    MeasureConfig config;
    config.samples = sampleCount();
    const ErrorTable table = measureErrors(config);
    REQUIRE(table.haveFast);
    REQUIRE(table.nonFiniteResults == 0);
    requireWithin(table.fastVsDouble, kFast, "fast", false);
}
