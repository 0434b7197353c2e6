#pragma once
// The error measurement of docs/numerics.md ("Measured error"): random inputs plus edge cases, the
// float explained path (and the fast path, where built) against the double reference, per term, in
// ULPs and absolute; and the double reference against an independent long double evaluation.
// One implementation for both users: the program lightlab_error_table (10^7 samples, the table in
// docs/numerics.md) and the ctest accuracy tests (fewer samples, bounds derived from the table).
#include <array>
#include <cstdint>
#include <functional>
#include <string>

namespace stress {

/// The terms of the model that are compared (E16 and its terms, docs/equations.md).
enum class Term { Diffuse, Specular, Spot, Total };
inline constexpr int kTerms = 4;
const char* termName(Term);

/// The largest exponent a sample uses (shininess p or q, spot exponent n): float's error in a power
/// grows with the exponent, so the table has one row per range.
enum class ExponentRange { UpTo128, UpTo1e4, UpTo1e6 };
inline constexpr int kExponentRanges = 3;
const char* exponentRangeName(ExponentRange);

/// Values below this (a quarter of one 8-bit level) are measured by absolute error only: their ULP
/// error says nothing about what is shown (a spot's tail e^-100 carries a large relative error).
inline constexpr double kVisibleValue = 1.0 / 1024;

/// Error statistics of one (path, term, exponent range) cell. Each term is a product that ends in a
/// cosine (n·l, r·e, n·h): where that cosine is small its absolute rounding (≈ ε) is a large relative
/// error, however good the formula. So besides ULPs of the value the table gives the error in ULPs of
/// the term's scale -- what the term would be with its cosine 1 (diffuse: f ∘ r_d; specular: f ∘ r_s;
/// spot: 1; total: ambient + Σ f ∘ (r_d + r_s)), at least kVisibleValue (docs/numerics.md).
struct ErrorStats {
    std::uint64_t values = 0;  ///< compared values (colour channels count separately)
    double maxAbs = 0;         ///< largest |got − reference|
    double maxUlp = 0;         ///< largest error in ULPs of the value, over values ≥ kVisibleValue
    double maxUlpWell = 0;     ///< the same over values that are also ≥ scale / 16 (cosine ≥ 1/16, angle ≤ 86°)
    double maxScaleUlp = 0;    ///< largest |got − reference| / ulp(max(scale, kVisibleValue)), over all values
    std::array<std::uint64_t, 48> ulpHistogram{};  ///< values ≥ kVisibleValue; bucket 0: < 1 ULP, k: [2^(k−1), 2^k)
    std::string worstUlp;                          ///< the inputs with the largest maxUlp
    std::string worstScale;                        ///< the inputs with the largest maxScaleUlp

    /// `ulp`: the spacing function of the compared type (ulpOfFloat / ulpOfDouble).
    void add(double got, double reference, double scale, double (*ulp)(double),
             const std::function<std::string()>& describe);
    void merge(const ErrorStats&);
    /// An upper bound of the q-quantile of the ULP errors of visible values (from the histogram).
    double ulpQuantile(double q) const;
};

double ulpOfFloat(double reference);
double ulpOfDouble(double reference);

/// Where float cannot decide the model's branch, the result jumps by the size of the term; those
/// samples are counted apart (docs/numerics.md, "Decision boundaries").
enum class Boundary { None, GrazingLight, SpotConeEdge, OppositeHalfVector, ZeroCosineTinyExponent };
inline constexpr int kBoundaries = 5;
const char* boundaryName(Boundary);

struct ErrorTable {
    std::uint64_t samples = 0;
    std::uint64_t samplesPerRange[kExponentRanges] = {};
    std::uint64_t boundarySamples[kBoundaries] = {};
    ErrorStats floatVsDouble[kTerms][kExponentRanges];
    ErrorStats doubleVsLongDouble[kTerms][kExponentRanges];
    ErrorStats floatAtBoundary[kTerms];  ///< float vs double on the decision-boundary samples
    bool haveFast = false;
    ErrorStats fastVsDouble[kTerms][kExponentRanges];  ///< Spot is not available from the fast path
    ErrorStats fastAtBoundary[kTerms];
    std::uint64_t nonFiniteResults = 0;  ///< NaN or Inf anywhere in a result (must be 0)
    double seconds = 0;
};

struct MeasureConfig {
    std::uint64_t samples = 1'000'000;
    std::uint64_t seed = 20240601;
    bool fastPath = true;  ///< also measure the fast path when it is built
    unsigned threads = 0;  ///< 0: all cores
};

/// Run the measurement: random samples (docs/numerics.md gives the distribution) plus the edge cases.
ErrorTable measureErrors(const MeasureConfig&);

/// The table as Markdown (the block pasted into docs/numerics.md).
std::string toMarkdown(const ErrorTable&, const MeasureConfig&);

}  // namespace stress
