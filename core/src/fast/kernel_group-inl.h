// A group of pixels the SIMD kernel shades light by light (docs/performance.md, "How a frame is
// shaded"): its pixel pointers, the values that do not depend on the light, and its colour sums.
// Included by shade_kernel.cpp once per instruction set; the guard toggles with HWY_TARGET_TOGGLE as
// Highway's -inl.h convention requires.
#if defined(LIGHTLAB_FAST_KERNEL_GROUP_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_FAST_KERNEL_GROUP_INL_H_
#undef LIGHTLAB_FAST_KERNEL_GROUP_INL_H_
#else
#define LIGHTLAB_FAST_KERNEL_GROUP_INL_H_
#endif

#include <cstddef>

#include "hwy/highway.h"
#include "kernel_interface.hpp"
#include "kernel_math-inl.h"
#include "kernel_terms-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::fast::kernel {
namespace HWY_NAMESPACE {

/// Pixels shaded light by light together: enough SIMD blocks that one light's square roots and
/// divisions overlap each other, few enough that the group's arrays (17 KiB) stay in the L1 cache.
/// Measured on S1 against 128 pixels: 1 % faster, S1-matte 4.5 % (AVX-512); 64 and 512 were slower.
constexpr std::size_t kGroupPixels = 256;
static_assert(kGroupPixels % 16 == 0, "a group is whole SIMD blocks of every target (spans are padded to 16)");

/// A group's per-pixel values that do not depend on the light, and its colour sums
/// (plain floats: SVE vectors cannot be members).
struct Group {
    HWY_ALIGN float r[kGroupPixels], g[kGroupPixels], b[kGroupPixels];
    HWY_ALIGN float ex[kGroupPixels], ey[kGroupPixels], ez[kGroupPixels];  // e, unit, toward the eye
    HWY_ALIGN float ne[kGroupPixels];                                      // n·e
};

/// The group's pixel pointers (the span's arrays from the group's first pixel).
struct Pixels {
    const float* HWY_RESTRICT x;
    const float* HWY_RESTRICT y;
    const float* HWY_RESTRICT z;
    const float* HWY_RESTRICT nx;
    const float* HWY_RESTRICT ny;
    const float* HWY_RESTRICT nz;
    std::size_t count;  // a multiple of the lanes
};

/// e at the pixels j … j + N − 1 (E5): the fixed direction of an infinite viewer, else
/// e = (eye − x) / |eye − x|; a pixel at the eye itself takes the camera's backward axis, as core does.
template <bool kApproximate>
HWY_INLINE void EyeAt(const SpanJob& span, const Pixels& px, std::size_t j, VF& ex, VF& ey, VF& ez) {
    const DF d;
    if (span.eyeAtInfinity) {
        ex = hn::Set(d, span.eye[0]);
        ey = hn::Set(d, span.eye[1]);
        ez = hn::Set(d, span.eye[2]);
        return;
    }
    const VF Ex = hn::Sub(hn::Set(d, span.eye[0]), hn::Load(d, px.x + j));
    const VF Ey = hn::Sub(hn::Set(d, span.eye[1]), hn::Load(d, px.y + j));
    const VF Ez = hn::Sub(hn::Set(d, span.eye[2]), hn::Load(d, px.z + j));
    const VF len = SquareRoot<kApproximate>(Dot3(Ex, Ey, Ez, Ex, Ey, Ez));
    const MF valid = hn::Gt(len, hn::Zero(d));
    const VF inv = Reciprocal<kApproximate>(len);
    ex = hn::IfThenElse(valid, hn::Mul(Ex, inv), hn::Set(d, span.fallbackEye[0]));
    ey = hn::IfThenElse(valid, hn::Mul(Ey, inv), hn::Set(d, span.fallbackEye[1]));
    ez = hn::IfThenElse(valid, hn::Mul(Ez, inv), hn::Set(d, span.fallbackEye[2]));
}

/// One light's share of the sum (E1, E16) for the block at j: colours += (I ∘ r_d) w_d + (I ∘ r_s) w_s,
/// with w_d = att · max(0, n·l) (E11) and w_s = att · S (E13 or E15), both 0 where the light does not
/// reach (E2).
template <bool kSpecular> HWY_INLINE void AddLight(Group& grp, std::size_t j, const SpanLight& light, VF wd, VF ws) {
    const DF d;
    VF r = hn::MulAdd(hn::Set(d, light.diffuseColor[0]), wd, hn::Load(d, grp.r + j));
    VF g = hn::MulAdd(hn::Set(d, light.diffuseColor[1]), wd, hn::Load(d, grp.g + j));
    VF b = hn::MulAdd(hn::Set(d, light.diffuseColor[2]), wd, hn::Load(d, grp.b + j));
    if constexpr (kSpecular) {
        r = hn::MulAdd(hn::Set(d, light.specularColor[0]), ws, r);
        g = hn::MulAdd(hn::Set(d, light.specularColor[1]), ws, g);
        b = hn::MulAdd(hn::Set(d, light.specularColor[2]), ws, b);
    }
    hn::Store(r, d, grp.r + j);
    hn::Store(g, d, grp.g + j);
    hn::Store(b, d, grp.b + j);
}

/// e and n·e for the group (they do not depend on the light).
template <bool kApproximate> HWY_INLINE void EyeVectors(const SpanJob& span, const Pixels& px, Group& grp) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    for (std::size_t j = 0; j < px.count; j += N) {
        VF ex, ey, ez;
        EyeAt<kApproximate>(span, px, j, ex, ey, ez);
        hn::Store(ex, d, grp.ex + j);
        hn::Store(ey, d, grp.ey + j);
        hn::Store(ez, d, grp.ez + j);
        hn::Store(Dot3(hn::Load(d, px.nx + j), hn::Load(d, px.ny + j), hn::Load(d, px.nz + j), ex, ey, ez), d,
                  grp.ne + j);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::fast::kernel
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_FAST_KERNEL_GROUP_INL_H_
