// The terms of the local model (E2–E17) as the SIMD kernels compute them, one definition each, over a block of lanes
// (docs/equations.md gives each equation, docs/performance.md "The algebra of the kernel" the
// rewrites). Every rewrite is exact in real arithmetic; where two callers round differently the
// function says so. Included by shade_kernel.cpp once per instruction set; the guard toggles with
// HWY_TARGET_TOGGLE as Highway's -inl.h convention requires.
#if defined(LIGHTLAB_FAST_KERNEL_TERMS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_FAST_KERNEL_TERMS_INL_H_
#undef LIGHTLAB_FAST_KERNEL_TERMS_INL_H_
#else
#define LIGHTLAB_FAST_KERNEL_TERMS_INL_H_
#endif

#include <cmath>

#include "hwy/highway.h"
#include "kernel_interface.hpp"
#include "kernel_math-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::fast::kernel {
namespace HWY_NAMESPACE {

/// The lanes a light reaches from the front: n·l > 0 (E2). The same mask gates the diffuse and
/// the specular term ([n·l > 0] in E13 and E15), so no specular highlight appears from behind.
/// n·L = d (n·l) with d > 0 has the sign of n·l, so positional lights test n·L.
HWY_INLINE MF FacesLight(VF nl) {
    const DF d;
    return hn::Gt(nl, hn::Zero(d));
}

/// How ReflectedDotEye rounds: Fused takes 2 (n·l)(n·e) − l·e in one multiply-add (one rounding;
/// the constant-h loops, where l·e is the light's constant), Separate rounds the product first (the
/// loops with a per-pixel e). Both give r·e to within an ulp, but not the same bits, so each loop's
/// choice is part of its output.
enum class Rounding { Fused, Separate };

/// r·e = 2 (n·l)(n·e) − l·e (E12 in E13), before the clamp: with r = 2 (n·l) n − l (E12) for a unit
/// n, r·e = 2 (n·l)(n·e) − l·e, so no reflection vector is formed. The form is linear in l, so the
/// positional lights pass L = d l and divide the result by d afterwards.
template <Rounding kRounding> HWY_INLINE VF ReflectedDotEye(VF nl, VF ne, VF le) {
    if constexpr (kRounding == Rounding::Fused) {
        return hn::MulSub(hn::Add(nl, nl), ne, le);
    } else {
        return hn::Sub(hn::Mul(hn::Add(nl, nl), ne), le);
    }
}

/// (n·h)² for Blinn-Phong's factor (E14, E15), from s = l + e before it is normalised:
/// h = s / |s| (E14), so (n·h)² = (n·s)² / |s|². The positional lights pass n·s and 1/|s|² scaled
/// by d (n·(L + d e) = d (n·l + n·e), |L + d e|² = d² |s|²), which cancels in the quotient.
/// n·s ≤ 0 (n·h ≤ 0) makes the base 0, not the factor: with exponent 0 the factor is 1 (E17). The
/// caller floors |s|², which keeps l = −e (0/0) finite; the clamp to 1 then gives that limit's value
/// (n·h → 1 as n·l → 0), as core's halfVector does, and undoes rounding above 1.
HWY_INLINE VF HalfwayCosineSquared(VF nDotSum, VF invSumLengthSquared) {
    const DF d;
    const VF t = hn::Max(nDotSum, hn::Zero(d));
    return hn::Min(hn::Mul(hn::Mul(t, t), invSumLengthSquared), hn::Set(d, 1.0f));
}

/// The attenuation's denominator den = kc + kl d + kq d² (E6), att = 1/den. With kc = 0 it is floored
/// at 1e-30, as core caps the factor at 1e30 (kc > 0 bounds it from below already).
HWY_INLINE VF AttenuationDenominator(const SpanLight& light, VF dist, VF d2) {
    const DF d;
    VF den = hn::MulAdd(hn::Set(d, light.kq), d2, hn::MulAdd(hn::Set(d, light.kl), dist, hn::Set(d, light.kc)));
    if (light.floorDenominator) den = hn::Max(den, hn::Set(d, 1e-30f));
    return den;
}

/// The spot's cone test cos α ≥ cos Θ (E7) without d: cos α = −axis·L / d, so with m = −axis·L the
/// test is m ≥ cos Θ · d, and since x|x| is increasing, m |m| ≥ cos Θ |cos Θ| d², which needs no
/// square root: the lit mask is known before d is.
HWY_INLINE MF InsideCone(const SpanLight& light, VF minusAxisL, VF d2) {
    const DF d;
    const VF coneSquared = hn::Set(d, light.cosCutoff * std::abs(light.cosCutoff));
    return hn::Ge(hn::Mul(minusAxisL, hn::Abs(minusAxisL)), hn::Mul(coneSquared, d2));
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::fast::kernel
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_FAST_KERNEL_TERMS_INL_H_
