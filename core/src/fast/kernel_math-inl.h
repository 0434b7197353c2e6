// Per-target math of the fast path's kernels: powers, reciprocals, dot products (Google Highway).
// Included by shade_kernel.cpp (through the kernel_*-inl.h headers) once per instruction set; the guard toggles with HWY_TARGET_TOGGLE
// as Highway's -inl.h convention requires.
#if defined(LIGHTLAB_FAST_KERNEL_MATH_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_FAST_KERNEL_MATH_INL_H_
#undef LIGHTLAB_FAST_KERNEL_MATH_INL_H_
#else
#define LIGHTLAB_FAST_KERNEL_MATH_INL_H_
#endif

#include <cstdint>
#include <utility>

#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"
#include "kernel_interface.hpp"
#include "pow_polynomials.hpp"

HWY_BEFORE_NAMESPACE();
namespace lightlab::fast::kernel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// At most kMaxLanes floats per step (SVE may have more; spans are padded to 16).
using DF = hn::CappedTag<float, 16>;
using VF = hn::Vec<DF>;
using MF = hn::Mask<DF>;

HWY_INLINE VF Dot3(VF ax, VF ay, VF az, VF bx, VF by, VF bz) {
    return hn::MulAdd(az, bz, hn::MulAdd(ay, by, hn::Mul(ax, bx)));
}

/// Dot product with a vector that is the same for every lane (a light's l, h or axis).
HWY_INLINE VF Dot3(VF ax, VF ay, VF az, const float* b) {
    const DF d;
    return hn::MulAdd(az, hn::Set(d, b[2]), hn::MulAdd(ay, hn::Set(d, b[1]), hn::Mul(ax, hn::Set(d, b[0]))));
}

/// A cosine clamped to [0, 1]: max(0, ·) (E2), and the upper clamp undoes rounding (1 + 6e-8)
/// that a large exponent would amplify (core's clampedCosine).
HWY_INLINE VF ClampCosine(VF c) {
    const DF d;
    return hn::Min(hn::Max(c, hn::Zero(d)), hn::Set(d, 1.0f));
}

/// 1/√x: exact (sqrt then div, which run beside the FMA units) or the hardware estimate refined by
/// Newton steps y ← y (3 − x y²) / 2 (Approximations::rsqrtNewton). x86's estimates have 12 or 14
/// bits, one step gives ~23; ARM's have 8, two steps give ~23.
template <bool kApproximate> HWY_INLINE VF ReciprocalSqrt(VF x) {
    const DF d;
    if constexpr (!kApproximate) {
        return hn::Div(hn::Set(d, 1.0f), hn::Sqrt(x));
    } else {
        VF y = hn::ApproximateReciprocalSqrt(x);
        const VF half = hn::Set(d, 0.5f), threeHalves = hn::Set(d, 1.5f);
        const VF halfX = hn::Mul(half, x);
        y = hn::Mul(y, hn::NegMulAdd(halfX, hn::Mul(y, y), threeHalves));
#if HWY_ARCH_ARM
        y = hn::Mul(y, hn::NegMulAdd(halfX, hn::Mul(y, y), threeHalves));
#endif
        return y;
    }
}

/// 1/x: exact, or the estimate refined by Newton steps y ← y (2 − x y).
template <bool kApproximate> HWY_INLINE VF Reciprocal(VF x) {
    const DF d;
    if constexpr (!kApproximate) {
        return hn::Div(hn::Set(d, 1.0f), x);
    } else {
        const VF two = hn::Set(d, 2.0f);
        VF y = hn::ApproximateReciprocal(x);
        y = hn::Mul(y, hn::NegMulAdd(x, y, two));
#if HWY_ARCH_ARM
        y = hn::Mul(y, hn::NegMulAdd(x, y, two));
#endif
        return y;
    }
}

/// √x: exact, or x · (1/√x) from the refined estimate (0 stays 0).
template <bool kApproximate> HWY_INLINE VF SquareRoot(VF x) {
    if constexpr (!kApproximate) {
        return hn::Sqrt(x);
    } else {
        const DF d;
        return hn::IfThenElseZero(hn::Gt(x, hn::Zero(d)), hn::Mul(x, ReciprocalSqrt<true>(x)));
    }
}

/// base^N by repeated squaring, unrolled at compile time.
template <std::uint32_t N> HWY_INLINE VF PowConst(VF base) {
    if constexpr (N == 1) {
        return base;
    } else if constexpr (N % 2 == 0) {
        const VF half = PowConst<N / 2>(base);
        return hn::Mul(half, half);
    } else {
        return hn::Mul(PowConst<N - 1>(base), base);
    }
}

/// base^n for n ≥ 1 by repeated squaring (the plan's "integer exponents"): x^32 is five
/// multiplications, x^20 five, and exact to float rounding. The exponents of typical scenes run
/// straight-line code (a loop's branches on n cost more than its multiplications); others loop over
/// n's bits.
HWY_INLINE VF PowUint(VF base, std::uint32_t n) {
    switch (n) {
        case 1: return base;
        case 2: return PowConst<2>(base);
        case 3: return PowConst<3>(base);
        case 4: return PowConst<4>(base);
        case 5: return PowConst<5>(base);
        case 6: return PowConst<6>(base);
        case 7: return PowConst<7>(base);
        case 8: return PowConst<8>(base);
        case 10: return PowConst<10>(base);
        case 12: return PowConst<12>(base);
        case 16: return PowConst<16>(base);
        case 20: return PowConst<20>(base);
        case 24: return PowConst<24>(base);
        case 25: return PowConst<25>(base);
        case 32: return PowConst<32>(base);
        case 50: return PowConst<50>(base);
        case 64: return PowConst<64>(base);
        case 100: return PowConst<100>(base);
        case 128: return PowConst<128>(base);
        default: break;
    }
    while ((n & 1u) == 0) {
        base = hn::Mul(base, base);
        n >>= 1;
    }
    VF result = base;
    for (n >>= 1; n != 0; n >>= 1) {
        base = hn::Mul(base, base);
        if (n & 1u) result = hn::Mul(result, base);
    }
    return result;
}

/// log2 x for x > 0 (normal): x = 2^k m with m in [0.75, 1.5), log2 m by a degree-5 polynomial in
/// m − 1 (pow_polynomials.hpp gives its error). log2 1 = 0 exactly, so 1^p = 1 stays exact.
HWY_INLINE VF Log2Polynomial(VF x) {
    const DF d;
    const hn::RebindToSigned<DF> di;
    const auto bits = hn::BitCast(di, x);
    const auto k = hn::ShiftRight<23>(hn::Sub(bits, hn::Set(di, 0x3f400000)));  // 0x3f400000 = 0.75f
    const VF m = hn::BitCast(d, hn::Sub(bits, hn::ShiftLeft<23>(k)));
    const VF u = hn::Sub(m, hn::Set(d, 1.0f));
    using namespace polynomials;
    VF p = hn::MulAdd(hn::Set(d, kLog2C5), u, hn::Set(d, kLog2C4));
    p = hn::MulAdd(p, u, hn::Set(d, kLog2C3));
    p = hn::MulAdd(p, u, hn::Set(d, kLog2C2));
    p = hn::MulAdd(p, u, hn::Set(d, kLog2C1));
    return hn::MulAdd(p, u, hn::ConvertTo(d, k));
}

/// 2^y: y = k + f with k = round(y), f in [−0.5, 0.5]; 2^f by a degree-4 polynomial, 2^k by building
/// the exponent bits. Below 2^−126 the result is 0 (it could not change an 8-bit image).
HWY_INLINE VF Exp2Polynomial(VF y) {
    const DF d;
    const hn::RebindToSigned<DF> di;
    const VF clamped = hn::Min(hn::Max(y, hn::Set(d, -126.0f)), hn::Set(d, 126.0f));
    const auto k = hn::NearestInt(clamped);
    const VF f = hn::Sub(clamped, hn::ConvertTo(d, k));
    using namespace polynomials;
    VF p = hn::MulAdd(hn::Set(d, kExp2C4), f, hn::Set(d, kExp2C3));
    p = hn::MulAdd(p, f, hn::Set(d, kExp2C2));
    p = hn::MulAdd(p, f, hn::Set(d, kExp2C1));
    p = hn::MulAdd(p, f, hn::Set(d, 1.0f));
    const VF scale = hn::BitCast(d, hn::ShiftLeft<23>(hn::Add(k, hn::Set(di, 127))));
    return hn::IfThenZeroElse(hn::Lt(y, hn::Set(d, -126.0f)), hn::Mul(p, scale));
}

/// base^(power) for base in [0, 1] as the plan asks (PowerMethod; exponent 0 gives 1, E17).
template <bool kApproximate> HWY_INLINE VF RaisePower(VF base, const Power& power) {
    const DF d;
    switch (power.method) {
        case PowerMethod::One: return hn::Set(d, 1.0f);
        case PowerMethod::Integer:
            if (power.sqrtOfBase) return PowUint(SquareRoot<kApproximate>(base), power.n);
            return PowUint(base, power.n);
        case PowerMethod::General: {
            // exp(p · log x); x = 0 gives 0 (p > 0 here); the argument is kept above −104, where exp
            // is already below float's smallest normal.
            const VF arg = hn::Max(hn::Mul(hn::Set(d, power.p), hn::Log(d, base)), hn::Set(d, -104.0f));
            return hn::IfThenElseZero(hn::Gt(base, hn::Zero(d)), hn::Exp(d, arg));
        }
        case PowerMethod::Polynomial: {
            const VF arg = hn::Mul(hn::Set(d, power.p), Log2Polynomial(base));
            return hn::IfThenElseZero(hn::Gt(base, hn::Zero(d)), Exp2Polynomial(arg));
        }
        case PowerMethod::Schlick: {
            // Schlick (1994): x^n ≈ x / (n − n x + x), one division instead of a power.
            const VF x = power.sqrtOfBase ? SquareRoot<kApproximate>(base) : base;
            const VF n = hn::Set(d, power.schlickN);
            const VF denominator = hn::MulAdd(x, hn::Set(d, 1.0f - power.schlickN), n);
            return hn::Mul(x, Reciprocal<kApproximate>(denominator));
        }
    }
    return hn::Set(d, 1.0f);
}

/// A power as a function object: base^K with straight-line squaring, or RaisePower for the rest.
template <std::uint32_t K> struct PowConstOp {
    HWY_INLINE VF operator()(VF x) const { return PowConst<K>(x); }
};
template <bool kApproximate> struct RaisePowerOp {
    Power power;
    HWY_INLINE VF operator()(VF x) const { return RaisePower<kApproximate>(x, power); }
};

/// Calls f(op) with the power as a function object. The choice among the ways to raise (and among
/// the exponents with straight-line squaring) is made here, once for a loop, not once per SIMD block:
/// the loop in f then has no branch but its own.
template <bool kApproximate, class F> HWY_INLINE void WithPower(const Power& power, const F& f) {
#define LIGHTLAB_POW_CASE(K) \
    case K: return f(PowConstOp<K>());
    if (power.method == PowerMethod::Integer && !power.sqrtOfBase) {
        // clang-format cannot lay out a run of macro calls the same way twice.
        // clang-format off
        switch (power.n) {
            LIGHTLAB_POW_CASE(1) LIGHTLAB_POW_CASE(2) LIGHTLAB_POW_CASE(3) LIGHTLAB_POW_CASE(4)
            LIGHTLAB_POW_CASE(5) LIGHTLAB_POW_CASE(6) LIGHTLAB_POW_CASE(7) LIGHTLAB_POW_CASE(8)
            LIGHTLAB_POW_CASE(10) LIGHTLAB_POW_CASE(12) LIGHTLAB_POW_CASE(16) LIGHTLAB_POW_CASE(20)
            LIGHTLAB_POW_CASE(24) LIGHTLAB_POW_CASE(25) LIGHTLAB_POW_CASE(32) LIGHTLAB_POW_CASE(50)
            LIGHTLAB_POW_CASE(64) LIGHTLAB_POW_CASE(100) LIGHTLAB_POW_CASE(128)
            default: break;
        }
        // clang-format on
    }
#undef LIGHTLAB_POW_CASE
    f(RaisePowerOp<kApproximate>{power});
}

/// v[j] = op(v[j]) for every active block (active[block], a block is Lanes() floats).
template <class Op>
HWY_INLINE void RaiseEach(float* HWY_RESTRICT v, const bool* HWY_RESTRICT active, std::size_t count, const Op& op) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    for (std::size_t j = 0, block = 0; j < count; j += N, ++block)
        if (active[block]) hn::Store(op(hn::Load(d, v + j)), d, v + j);
}

/// v[j] = power(v[j]) for every active block.
template <bool kApproximate>
HWY_NOINLINE void RaiseAll(const Power& power, float* HWY_RESTRICT v, const bool* HWY_RESTRICT active,
                           std::size_t count) {
    WithPower<kApproximate>(power, [v, active, count](const auto& op) { RaiseEach(v, active, count, op); });
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::fast::kernel
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_FAST_KERNEL_MATH_INL_H_
