#pragma once
/// \file fast_options.hpp
/// What the fast path may do: the approximations it may make (each one off means exact), whether
/// the shading plan may skip work, and which SIMD unit and how many threads it uses.
/// Named variants ("exact", "rsqrt", ...) are what `lightlab bench` and `$LIGHTLAB_FAST_VARIANT` use.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::fast {

/// The approximations of the fast path, each selectable and each measured by `lightlab bench`
/// (docs/performance.md gives their errors).
struct Approximations {
    /// 1/√x and 1/x from the hardware estimate refined by Newton steps, instead of exact sqrt and div.
    bool rsqrtNewton = false;
    /// x^p = exp2(p · log2 x) with short polynomials, for every exponent (specular and spot),
    /// instead of repeated squaring (integer p) or an accurate exp/log (other p).
    bool polynomialPow = false;
    /// Schlick's rational substitute for the specular power, x^n ≈ x / (n − n x + x).
    /// A different lobe, not an approximation that converges: its error is shown, not bounded.
    bool schlickSpecular = false;
    /// A local viewer treated as if it were infinitely far: e = the camera's backward axis everywhere,
    /// so h is constant for every directional light (E25, applied where it is not true).
    bool constantEye = false;

    bool any() const { return rsqrtNewton || polynomialPow || schlickSpecular || constantEye; }
    bool operator==(const Approximations&) const = default;
};

struct FastOptions {
    Approximations approx;
    /// The shading plan's skips (no specular when r_s = 0, constant h, no cone test without spots,
    /// integer powers by squaring, ...). false computes every term of the general model everywhere:
    /// the same image, slower; it exists to measure what the skips are worth.
    bool planSkips = true;
    /// Skip, per tile, the lights that provably deliver nothing there (behind every surface point,
    /// or outside a spot's cone). Exact: the test is conservative, in double.
    bool cullTiles = true;
    /// The SIMD instruction set: "" = the widest this CPU has (or $LIGHTLAB_SIMD when set);
    /// otherwise a name from availableSimdTargets() ("avx2", "sse4", "emu128", ...), used as a cap.
    std::string simdTarget;
    /// Worker threads; 0 = workerThreadCount() (all cores, or $LIGHTLAB_THREADS).
    unsigned threads = 0;
};

/// The named variants, in the order the benchmark lists them: "exact", "rsqrt", "fast-pow",
/// "schlick", "constant-h", "rsqrt+fast-pow".
std::vector<std::string> variantNames();
/// The approximations of a named variant; nothing for an unknown name.
std::optional<Approximations> parseVariant(std::string_view name);
/// The name of a set of approximations ("exact" when none; otherwise the parts joined by '+').
std::string variantName(const Approximations&);

/// The options the registered fast shader (`lightlab render --impl fast`) uses: defaults, with
/// $LIGHTLAB_FAST_VARIANT (a variant name) and $LIGHTLAB_SIMD applied. Throws InputError naming the
/// variable and its value when either is not valid.
FastOptions optionsFromEnvironment();

}  // namespace lightlab::fast
