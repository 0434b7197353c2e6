// What leaves the SIMD kernel: the display step and the 8-bit level, packed as RGBA, or the linear
// colours. Included by shade_kernel.cpp once per instruction set; the guard toggles with
// HWY_TARGET_TOGGLE as Highway's -inl.h convention requires.
#if defined(LIGHTLAB_FAST_KERNEL_OUTPUT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_FAST_KERNEL_OUTPUT_INL_H_
#undef LIGHTLAB_FAST_KERNEL_OUTPUT_INL_H_
#else
#define LIGHTLAB_FAST_KERNEL_OUTPUT_INL_H_
#endif

#include <cmath>
#include <cstddef>

#include "hwy/highway.h"
#include "kernel_group-inl.h"
#include "kernel_interface.hpp"
#include "kernel_math-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::fast::kernel {
namespace HWY_NAMESPACE {

/// The display step (core's applyDisplay: E18 clamp, E19 keep hue and saturation) and the 8-bit
/// level round(255 v) (E20, core's toLevel8, as ⌊255 v + 0.5⌋ of v in [0, 1]), packed as RGBA
/// (R in the lowest byte, A = 255).
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> PackRgba8(VF cr, VF cg, VF cb, DisplayMode display) {
    const DF d;
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    // Negatives and NaN to 0 (!(c > 0)).
    cr = hn::IfThenElseZero(hn::Gt(cr, zero), cr);
    cg = hn::IfThenElseZero(hn::Gt(cg, zero), cg);
    cb = hn::IfThenElseZero(hn::Gt(cb, zero), cb);
    if (display == DisplayMode::PreserveHue) {
        // E19: divide by the largest channel when it exceeds 1; an infinite channel becomes 1 and the
        // others 0.
        const VF largest = hn::Max(cr, hn::Max(cg, cb));
        const MF over = hn::Gt(largest, one);
        const VF inf = hn::Set(d, HUGE_VALF);
        const MF infinite = hn::Eq(largest, inf);
        const VF scale = hn::IfThenElse(over, hn::Div(one, largest), one);
        cr = hn::IfThenElse(infinite, hn::IfThenElseZero(hn::Eq(cr, inf), one), hn::Mul(cr, scale));
        cg = hn::IfThenElse(infinite, hn::IfThenElseZero(hn::Eq(cg, inf), one), hn::Mul(cg, scale));
        cb = hn::IfThenElse(infinite, hn::IfThenElseZero(hn::Eq(cb, inf), one), hn::Mul(cb, scale));
    }
    // E18 (after E19 the upper clamp only removes rounding above 1), then E20.
    const VF scale255 = hn::Set(d, 255.0f), half = hn::Set(d, 0.5f);
    const auto lr = hn::BitCast(du, hn::ConvertTo(di, hn::MulAdd(hn::Min(cr, one), scale255, half)));
    const auto lg = hn::BitCast(du, hn::ConvertTo(di, hn::MulAdd(hn::Min(cg, one), scale255, half)));
    const auto lb = hn::BitCast(du, hn::ConvertTo(di, hn::MulAdd(hn::Min(cb, one), scale255, half)));
    return hn::Or(hn::Or(lr, hn::ShiftLeft<8>(lg)), hn::Or(hn::ShiftLeft<16>(lb), hn::Set(du, 0xFF000000u)));
}

/// The group's colour sums out of the kernel (g0 is the group's first entry in the span): packed
/// 8-bit RGBA after the display step, or linear RGB. The span's fields are read into locals first:
/// a packed pixel is a uint32 like packedStride, so the compiler would load them again per block.
HWY_INLINE void StoreGroup(const SpanJob& span, const Pixels& px, const Group& grp, std::size_t g0) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    if (std::uint32_t* const packed = span.packed) {
        const std::size_t stride = span.packedStride, shift = span.packedRowShift;
        const std::size_t rowMask = (std::size_t(1) << shift) - 1;
        const DisplayMode display = span.display;
        for (std::size_t j = 0; j < px.count; j += N) {
            // A block never straddles two rows: a row is at least kMaxLanes pixels, a power of two.
            const std::size_t i = g0 + j;
            const std::size_t at = stride == 0 ? i : (i >> shift) * stride + (i & rowMask);
            hn::StoreU(PackRgba8(hn::Load(d, grp.r + j), hn::Load(d, grp.g + j), hn::Load(d, grp.b + j), display),
                       hn::RebindToUnsigned<DF>(), packed + at);
        }
    } else {
        float* const outR = span.outR + g0;
        float* const outG = span.outG + g0;
        float* const outB = span.outB + g0;
        for (std::size_t j = 0; j < px.count; j += N) {
            hn::StoreU(hn::Load(d, grp.r + j), d, outR + j);
            hn::StoreU(hn::Load(d, grp.g + j), d, outG + j);
            hn::StoreU(hn::Load(d, grp.b + j), d, outB + j);
        }
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::fast::kernel
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_FAST_KERNEL_OUTPUT_INL_H_
